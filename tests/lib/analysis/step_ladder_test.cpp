// StepLadder: the rungs dt_max / 2^k and the accept / reject rules.
#include "lib/analysis/step_ladder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"

namespace abut {
namespace step_ladder_test {

TEST(StepLadder, RungsAreHalvingsDownToDtMin) {
  const StepLadder l({.dt_max = 0.004, .dt_min = 0.0005});
  EXPECT_EQ(l.rungs(), 4);  // 4, 2, 1, 0.5 ms
  EXPECT_DOUBLE_EQ(l.step(0), 0.004);
  EXPECT_DOUBLE_EQ(l.step(3), 0.0005);
  EXPECT_EQ(StepLadder({.dt_max = 0.004, .dt_min = 0.0006}).rungs(), 3);  // 0.5 ms < dt_min: not a rung
  EXPECT_EQ(StepLadder({.dt_max = 0.004, .dt_min = 0.004}).rungs(), 1);
}

TEST(StepLadder, AcceptGrowsByOneRungAtMostAndShrinksToTheTarget) {
  const StepLadder l({.dt_max = 1.0, .dt_min = 1.0 / 1024, .safety = 0.8, .order = 2});
  // target / h = 0.8 eta^(-1/2): >= 2 (eta <= 0.16) up one rung, never more.
  EXPECT_EQ(l.afterAccepted(5, 1e-12), 4);
  EXPECT_EQ(l.afterAccepted(5, 0.15), 4);
  EXPECT_EQ(l.afterAccepted(5, 0.2), 5);
  EXPECT_EQ(l.afterAccepted(0, 1e-12), 0);  // the top rung stays
  // eta = 1: target 0.8 h, one rung down; eta = 0.5: 1.13 h, stay.
  EXPECT_EQ(l.afterAccepted(5, 1.0), 6);
  EXPECT_EQ(l.afterAccepted(5, 0.5), 5);
}

TEST(StepLadder, RejectGoesDownAtLeastOneRungAndAsFarAsTheTargetNeeds) {
  const StepLadder l({.dt_max = 1.0, .dt_min = 1.0 / 1024, .safety = 0.8, .order = 2});
  EXPECT_EQ(l.afterRejected(2, 1.01), 3);
  // eta = 100: target 0.08 h, 4 halvings (1/16 = 0.0625 <= 0.08 < 1/8).
  EXPECT_EQ(l.afterRejected(2, 100.0), 6);
  EXPECT_EQ(l.afterRejected(9, 1e6), 10);  // bounded by the lowest rung
  EXPECT_EQ(l.lowest(), 10);
}

// The controller's thresholds against its formula (target / h = safety eta^(-1/p),
// grow when >= 2, else ceil(log2(h / target)) halvings), over eta from 1e-9 to 1e9.
TEST(StepLadder, ThresholdsDecideAsTheFormula) {
  for (int order : {1, 2, 3})
    for (double safety : {0.5, 0.8, 0.9, 1.0}) {
      const StepLadder l({.dt_max = 1.0, .dt_min = 1.0 / 4096, .safety = safety, .order = order});
      for (int i = 0; i <= 1800; ++i) {
        const double eta = std::pow(10.0, -9.0 + 0.01 * i);
        const double target = safety * std::pow(eta, -1.0 / order);
        const double ratio = 1.0 / target;
        const int halvings = ratio <= 1.0 ? 0 : static_cast<int>(std::ceil(std::log2(ratio) - 1e-12));
        const int rung = 6;
        const int accepted = target >= 2.0 ? rung - 1 : std::min(rung + halvings, l.lowest());
        EXPECT_EQ(l.afterAccepted(rung, eta), accepted) << "p " << order << " safety " << safety << " eta " << eta;
        if (eta > 1.0)
          EXPECT_EQ(l.afterRejected(rung, eta), std::min(rung + std::max(1, halvings), l.lowest())) << eta;
      }
    }
  const StepLadder l({.dt_max = 1.0, .dt_min = 1.0 / 1024});
  EXPECT_EQ(l.afterAccepted(3, std::numeric_limits<double>::infinity()), l.lowest());
  EXPECT_EQ(l.afterRejected(3, std::numeric_limits<double>::infinity()), l.lowest());
  EXPECT_EQ(l.afterAccepted(3, std::nan("")), 3);
}

TEST(StepLadder, BadOptionsAreInputErrors) {
  EXPECT_THROW(StepLadder({.dt_max = 0.0}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 2.0}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 0.1, .safety = 1.5}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 0.1, .order = 0}), InputError);
}

}  // namespace step_ladder_test
}  // namespace abut
