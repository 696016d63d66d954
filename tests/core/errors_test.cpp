#include "lib/core/errors.hpp"

#include <gtest/gtest.h>

#include "lib/core/logging.hpp"
#include "lib/core/types.hpp"

namespace abut {
namespace errors_test {

TEST(InputError, MessageNamesSourceFieldValueAndExpectation) {
  const InputError e("scene.json", "/interfaces/0/pairs/1/law/points", "[[0,1]]", "points starting at (0, 0)");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("scene.json"), std::string::npos);
  EXPECT_NE(msg.find("/interfaces/0/pairs/1/law/points"), std::string::npos);
  EXPECT_NE(msg.find("[[0,1]]"), std::string::npos);
  EXPECT_NE(msg.find("starting at (0, 0)"), std::string::npos);
}

TEST(NumericalErrors, CarryTheirDiagnosticData) {
  NotPMatrixInfo info;
  info.pair = 2;
  info.pair_name = "J-J y=14.25";
  info.pairs = {2};
  info.pair_names = {"J-J y=14.25"};
  info.criterion = -0.3;
  info.compliance = 2e-6;
  info.softening_slope = 650000.0;
  info.solution_case = LcpSolutionCase::kSeveralSolutions;
  info.solutions = 2;
  const NotPMatrixError np(1.25, info);
  EXPECT_DOUBLE_EQ(np.time(), 1.25);
  EXPECT_EQ(np.pair(), 2);
  EXPECT_EQ(np.pairName(), "J-J y=14.25");
  EXPECT_DOUBLE_EQ(np.criterion(), -0.3);
  const std::string msg = np.what();
  // The message is formed from the fields: the case, the pair by name, time, criterion, advice.
  for (const char* part : {"t = 1.25 s", "pair 'J-J y=14.25'", "several solutions", "(2 found by enumeration)",
                           "1 - w k_s = -0.3", "stiffer structure", "softening slope", "smaller dt"})
    EXPECT_NE(msg.find(part), std::string::npos) << part << " in: " << msg;
  const LossOfDefinitenessError ld("A", 0.8, "pivot 3 negative");
  EXPECT_NE(std::string(ld.what()).find("'A'"), std::string::npos);
  EXPECT_DOUBLE_EQ(ld.criticalLoadFactor(), 0.8);
}

TEST(Assert, ThrowsLogicErrorWithCondition) {
  EXPECT_THROW(ABUT_ASSERT(1 + 1 == 3, "arithmetic {}", 42), LogicError);
}

TEST(StrongId, DistinctTypesCompare) {
  NodeId a(3), b(4);
  EXPECT_LT(a, b);
  EXPECT_FALSE(NodeId().valid());
  static_assert(!std::is_convertible_v<NodeId, PairId>);
}

TEST(Logging, RejectsUnknownLevel) {
  EXPECT_NO_THROW(SetLogLevel("info"));
  EXPECT_THROW(SetLogLevel("loud"), InputError);
  SetLogLevel("warn");
}

}  // namespace errors_test
}  // namespace abut
