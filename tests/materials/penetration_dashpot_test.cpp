// materials/penetration_dashpot.hpp: the penetration history behind the c(d) dashpots
// (Hunt-Crossley, Jankowski, power_dashpot) and the checked secant chords. The laws'
// impact tests measure the orders that follow from these points; here the points
// themselves, exactly.
#include "materials/penetration_dashpot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lib/core/errors.hpp"

namespace abut::materials {
namespace penetration_dashpot_test {

constexpr auto kCommitted = DashpotLinearisation::kCommitted;
constexpr auto kExtrapolated = DashpotLinearisation::kExtrapolated;

TEST(PenetrationHistory, CommittedAndExtrapolatedPointsFollowTheCommittedPenetrations) {
  PenetrationHistory h;
  EXPECT_EQ(h.linearisationPoint(kCommitted), 0.0);
  EXPECT_EQ(h.linearisationPoint(kExtrapolated), 0.0);
  EXPECT_FALSE(h.approaching());
  h.SetTrial(1e-3);
  EXPECT_EQ(h.linearisationPoint(kCommitted), 0.0);  // a trial is not used until committed
  h.Commit();
  EXPECT_EQ(h.linearisationPoint(kCommitted), 1e-3);
  EXPECT_EQ(h.linearisationPoint(kExtrapolated), 2e-3);  // 2 d_n - d_{n-1}, d_{n-1} = 0
  EXPECT_TRUE(h.approaching());
  h.SetTrial(1.5e-3);
  h.Commit();
  EXPECT_DOUBLE_EQ(h.linearisationPoint(kExtrapolated), 2e-3);
  h.SetTrial(0.5e-3);  // restitution
  h.Commit();
  EXPECT_FALSE(h.approaching());
  EXPECT_EQ(h.linearisationPoint(kCommitted), 0.5e-3);
  h.SetTrial(0.1e-3);
  h.Commit();
  EXPECT_EQ(h.linearisationPoint(kExtrapolated), 0.0);  // 2 (0.1) - 0.5 < 0: clipped at 0
}

TEST(PenetrationHistory, RevertDropsTheTrialAndOpeningForgetsThePenetrations) {
  PenetrationHistory h;
  h.SetTrial(2e-3);
  h.Commit();
  h.SetTrial(3e-3);
  h.Revert();
  h.Commit();  // commits the reverted trial: the state of before
  EXPECT_EQ(h.linearisationPoint(kCommitted), 2e-3);
  h.SetTrial(-1e-4);  // opened
  h.Commit();
  EXPECT_EQ(h.linearisationPoint(kCommitted), 0.0);
  EXPECT_FALSE(h.approaching());
  h.SetTrial(1e-4);  // the next contact starts from d_n = d_{n-1} = 0
  h.Commit();
  EXPECT_EQ(h.linearisationPoint(kExtrapolated), 2e-4);
}

TEST(CheckedPowerLawSecants, AreTheSharedChordsAndRefuseBadChordsNamingTheField) {
  const PiecewiseLinearForm f = checkedPowerLawSecants(1e6, 1.5, 0.01, 10, "s.json", "/law/");
  const PiecewiseLinearForm g = PiecewiseLinearForm::powerLawSecants(1e6, 1.5, 0.01, 10);
  EXPECT_EQ(f.kinks, g.kinks);
  EXPECT_EQ(f.slope_changes, g.slope_changes);
  const auto field = [](double d_max, int segments) {
    try {
      (void)checkedPowerLawSecants(1e6, 1.5, d_max, segments, "s.json", "/law/");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(field(0.0, 10).find("/law/d_max"), std::string::npos);
  EXPECT_NE(field(std::numeric_limits<double>::infinity(), 10).find("/law/d_max"), std::string::npos);
  EXPECT_NE(field(0.01, 0).find("/law/segments"), std::string::npos);
  EXPECT_NE(field(0.01, 100001).find("/law/segments"), std::string::npos);
  EXPECT_EQ(field(0.01, 100000), "no error");
}

}  // namespace penetration_dashpot_test
}  // namespace abut::materials
