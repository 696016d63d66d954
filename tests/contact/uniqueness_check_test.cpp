// The uniqueness check: the names and severity order of the verdicts, the
// stability margin 1 + w S_r of a softening law, the P-test of a builder's normal
// block on both sides of w k_s = 1, and the diagnosis of a non-P step (the pair
// blamed, its criterion, the failing rows, the enumerated case).
#include "contact/uniqueness_check.hpp"

#include <gtest/gtest.h>

#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"

namespace abut::contact {
namespace uniqueness_check_test {

using materials::LinearElasticLaw;
using materials::PiecewiseLinearLaw;

// Crushing (0, 0), (0.01, 100), (0.03, 0): segment slopes 1e4, -5e3, 0, so k_s = 5e3
// and the pair's block is P iff w < 1 / 5e3 = 2e-4.
PiecewiseLinearLaw crushing() { return PiecewiseLinearLaw::crushing(100, 0.01, 0.03); }

// "stable" (linear, column 0) and "soft" (crushing, column 1), uncoupled.
Interface twoPairs() {
  Interface itf("AB", 3);
  itf.AddPair("stable", Vector(Vector::Unit(3, 0) - Vector::Unit(3, 1)), 0.0, std::make_unique<LinearElasticLaw>(1e3));
  itf.AddPair("soft", Vector(Vector::Unit(3, 1) - Vector::Unit(3, 2)), 0.0,
              std::make_unique<PiecewiseLinearLaw>(crushing()));
  return itf;
}

Matrix diag2(double a, double b) {
  Matrix W = Matrix::Zero(2, 2);
  W(0, 0) = a;
  W(1, 1) = b;
  return W;
}

TEST(UniquenessCheck, NamesAndSeverityOrder) {
  EXPECT_STREQ(toString(PMatrixCheck::kNotChecked), "not checked");
  EXPECT_STREQ(toString(PMatrixCheck::kPMatrix), "P-matrix");
  EXPECT_STREQ(toString(PMatrixCheck::kNotP), "not P");
  EXPECT_STREQ(toString(PMatrixCheck::kUnknown), "unknown");
  EXPECT_LT(severity(PMatrixCheck::kNotChecked), severity(PMatrixCheck::kPMatrix));
  EXPECT_LT(severity(PMatrixCheck::kPMatrix), severity(PMatrixCheck::kUnknown));
  EXPECT_LT(severity(PMatrixCheck::kUnknown), severity(PMatrixCheck::kNotP));
}

TEST(UniquenessCheck, StabilityMarginIsTheWorstSofteningSegment) {
  const PiecewiseLinearLaw law = crushing();
  const auto& form = law.piecewise();
  EXPECT_DOUBLE_EQ(stabilityMargin(form, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(stabilityMargin(form, 1e-4), 0.5);
  EXPECT_NEAR(stabilityMargin(form, 2e-4), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(stabilityMargin(form, 3e-4), -0.5);
  // Two softening segments: the steeper one (-3e4) decides.
  const PiecewiseLinearLaw two({{0, 0}, {0.01, 100}, {0.02, 80}, {0.021, 50}, {0.03, 0}});
  EXPECT_DOUBLE_EQ(stabilityMargin(two.piecewise(), 1e-5), 1.0 - 1e-5 * 3e4);
  // A law that never softens.
  EXPECT_EQ(stabilityMargin(LinearElasticLaw(1e6).piecewise(), 1.0), 1.0);
}

TEST(UniquenessCheck, NormalBlockIsPBelowTheCriterionOnly) {
  Interface itf = twoPairs();
  LcpBuilder lcp(itf);
  lcp.Collect({true, true}, {false, false});
  Vector z(2);
  z << 1e-3, 0.02;
  lcp.Gather(0.0, z, diag2(1e-4, 1e-4), 0.0);
  NormalBlockCheck check = checkNormalBlock(lcp, 8);
  EXPECT_EQ(check.verdict, PMatrixCheck::kPMatrix);
  EXPECT_TRUE(check.failing.empty());
  lcp.Gather(0.0, z, diag2(1e-4, 3e-4), 0.0);
  check = checkNormalBlock(lcp, 8);
  EXPECT_EQ(check.verdict, PMatrixCheck::kNotP);
  // The failing minor lies in the soft pair's lambda rows (positions 1..3), the
  // first two: det [1 + w k_0, w k_1; -1, 1] = 1 + w S_1 = -0.5.
  EXPECT_EQ(check.failing, (std::vector<int>{1, 2}));
}

NotPMatrixInfo diagnose(double z_soft, int enumeration_max) {
  Interface itf = twoPairs();
  LcpBuilder lcp(itf);
  lcp.Collect({true, true}, {false, false});
  Vector z(2);
  z << 1e-3, z_soft;
  const Matrix W = diag2(1e-4, 3e-4);
  lcp.Gather(0.0, z, W, 0.0);
  lcp.FormQ(0.0, nullptr);
  const NormalBlockCheck check = checkNormalBlock(lcp, 8);
  return DiagnoseNotP(itf, lcp, W, check, enumeration_max);
}

TEST(UniquenessCheck, DiagnosisBlamesTheSofteningPair) {
  const NotPMatrixInfo info = diagnose(0.035, 0);
  EXPECT_EQ(info.pair, 1);
  EXPECT_EQ(info.pair_name, "soft");
  EXPECT_EQ(info.pairs, (std::vector<int>{1}));
  EXPECT_EQ(info.pair_names, (std::vector<std::string>{"soft"}));
  EXPECT_EQ(info.compliance, 3e-4);
  EXPECT_DOUBLE_EQ(info.softening_slope, 5e3);
  EXPECT_DOUBLE_EQ(info.criterion, -0.5);
  EXPECT_EQ(info.block_order, 4);
  EXPECT_EQ(info.rows, "soft:lambda0, soft:lambda1");
  // Order 4 > enumeration_max = 0: not enumerated.
  EXPECT_EQ(info.solution_case, LcpSolutionCase::kUndetermined);
  EXPECT_EQ(info.solutions, -1);
}

TEST(UniquenessCheck, EnumerationTellsSeveralFromUnique) {
  // The soft pair solves d + w p(d) = z: z = 0.035 has d = 0.00875, 0.02 and 0.035
  // (p = 87.5, 50, 0); z = 0.02 only d = 0.005 (the other branches leave their segments).
  const NotPMatrixInfo several = diagnose(0.035, 10);
  EXPECT_EQ(several.solution_case, LcpSolutionCase::kSeveralSolutions);
  EXPECT_EQ(several.solutions, 3);
  const NotPMatrixInfo unique = diagnose(0.02, 10);
  EXPECT_EQ(unique.solution_case, LcpSolutionCase::kUniqueHere);
  EXPECT_EQ(unique.solutions, 1);
}

}  // namespace uniqueness_check_test
}  // namespace abut::contact
