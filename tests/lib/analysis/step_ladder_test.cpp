// StepLadder: the rungs dt_max / 2^k and the accept / reject rules.
#include "lib/analysis/step_ladder.hpp"

#include <gtest/gtest.h>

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

TEST(StepLadder, BadOptionsAreInputErrors) {
  EXPECT_THROW(StepLadder({.dt_max = 0.0}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 2.0}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 0.1, .safety = 1.5}), InputError);
  EXPECT_THROW(StepLadder({.dt_max = 1.0, .dt_min = 0.1, .order = 0}), InputError);
}

}  // namespace step_ladder_test
}  // namespace abut
