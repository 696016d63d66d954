// Jankowski's law (materials/normal_law_jankowski.hpp) in the impact test of
// lib/studies/two_mass_impact.hpp against an independent integration of its ODE
// (tests/support/impact_ode.hpp: Dormand-Prince 5(4) at 1e-12, the approach /
// restitution switch at x' = 0 located and the integration restarted there):
//     m x'' + beta x^1.5 + c(x) x' = 0 while x' > 0,   m x'' + beta x^1.5 = 0 after,
//     c(x) = 2 xi sqrt(beta sqrt(x) m).
// The ODE with the exact beta x^1.5 gives the MODEL's e for each target (the table of
// docs/impact-laws/jankowski.md is printed here); with the law's secants it is abut's elastic force,
// and abut must agree with it within 2 x its estimated error + 1e-6 (as in
// two_mass_impact_hunt_crossley_test.cpp), and with the exact one within that plus
// twice the secant effect. Also: the convergence order of the linearisations, e
// independent of v0, the energy and momentum balances.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/studies/two_mass_impact.hpp"
#include "materials/normal_law_jankowski.hpp"
#include "tests/support/impact_ode.hpp"

namespace abut {
namespace two_mass_impact_jankowski_test {

using materials::JankowskiLaw;
using Linearisation = JankowskiLaw::Linearisation;

constexpr double kBeta = 2.5e7;  // kN/m^1.5
constexpr double kM1 = 100.0, kM2 = 100.0, kV0 = 1.0;
constexpr int kSegments = 40;

double hertzPenetration(double v0) { return std::pow(5.0 * reducedMass(kM1, kM2) * v0 * v0 / (4.0 * kBeta), 0.4); }

JankowskiLaw makeLaw(double e, double v0, Linearisation lin = Linearisation::kExtrapolated) {
  return {kBeta, JankowskiLaw::dampingRatioForRestitution(e), reducedMass(kM1, kM2), 1.05 * hertzPenetration(v0),
          JankowskiLaw::Options{.segments = kSegments, .linearisation = lin}};
}

testing_support::OdeImpact SolveOde(const JankowskiLaw& law, double v0, bool secants) {
  const auto force = [&](double x, double v, int phase, double) {
    if (x <= 0.0) return 0.0;
    const double elastic = secants ? law.piecewise().force(x) : law.exactForce(x);
    return std::max(0.0, elastic + (phase == 0 ? law.dashpotAt(x) * v : 0.0));
  };
  return testing_support::IntegrateImpact(force, reducedMass(kM1, kM2), v0, contactTimeEstimate(law, kM1, kM2));
}

void ExpectBalances(const ImpactResult& r, double v0) {
  const double e = r.restitution;
  EXPECT_NEAR(r.energy_lost, 0.5 * reducedMass(kM1, kM2) * (1.0 - e * e) * v0 * v0, 1e-5 * 0.5 * kM1 * v0 * v0);
  EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
}

TEST(JankowskiLaw, DampsOnApproachOnlyFromTheCommittedState) {
  JankowskiLaw law = makeLaw(0.5, kV0, Linearisation::kCommitted);
  EXPECT_TRUE(law.hasDamping());
  EXPECT_EQ(law.dampingCoefficient(), 0.0);
  law.SetTrialPenetration(0.002);
  law.Commit();
  const double c = 2.0 * law.dampingRatio() * std::sqrt(kBeta * std::sqrt(0.002) * 50.0);
  EXPECT_NEAR(law.dampingCoefficient(), c, 1e-12 * c);  // approaching: 0 -> 2 mm
  law.SetTrialPenetration(0.0015);
  law.Commit();
  EXPECT_EQ(law.dampingCoefficient(), 0.0);  // restitution: 2 -> 1.5 mm
  law.SetTrialPenetration(0.0018);
  law.Commit();
  EXPECT_GT(law.dampingCoefficient(), 0.0);  // approaching again
  law.SetTrialPenetration(-1e-5);
  law.Commit();
  EXPECT_EQ(law.dampingCoefficient(), 0.0);
}

// xi = 9 sqrt(5) / 2 (1 - e^2) / (e (e (9 pi - 16) + 16)): 0 at e = 1, large as e -> 0.
TEST(JankowskiLaw, DampingRatioIsJankowskisFormula) {
  EXPECT_EQ(JankowskiLaw::dampingRatioForRestitution(1.0), 0.0);
  const double e = 0.5;
  EXPECT_DOUBLE_EQ(JankowskiLaw::dampingRatioForRestitution(e),
                   9.0 * std::sqrt(5.0) / 2.0 * 0.75 / (0.5 * (0.5 * (9.0 * std::numbers::pi - 16.0) + 16.0)));
}

TEST(JankowskiLaw, RejectsBadParametersNamingThem) {
  for (const auto& [beta, xi, m, d_max, field] :
       {std::tuple{0.0, 0.1, 1.0, 0.01, "beta"}, std::tuple{1e7, -0.1, 1.0, 0.01, "xi"},
        std::tuple{1e7, 0.1, 0.0, 0.01, "m"}, std::tuple{1e7, 0.1, 1.0, -0.01, "d_max"}}) {
    try {
      (void)JankowskiLaw(beta, xi, m, d_max, {}, "scene.json", "/law/");
      ADD_FAILURE() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), std::string("/law/") + field) << e.what();
    }
  }
}

// As for Hunt-Crossley (against the ODE of the same secant law, dt0 = t_c,est / 400):
// committed first order (measured 0.725, 0.966, 0.994, 1.005). Extrapolated is NOT second
// order here: c ~ d^(1/4) is not differentiable at d = 0, so in the first steps of the
// contact (d ~ v0 dt) the extrapolated coefficient is off by O(c(v0 dt)) = O(dt^(1/4)) for
// O(1) steps, an impulse error O(dt^(5/4)): order 5/4, measured 0.889, 1.307, 1.281, 1.269
// (2.5 times smaller errors than committed at equal dt). The last three are checked to
// the asymptotic order +- 0.1.
TEST(JankowskiImpact, TheDampingLinearisationConvergesAtItsOrder) {
  for (const auto& [lin, order] :
       {std::pair{Linearisation::kCommitted, 1.0}, std::pair{Linearisation::kExtrapolated, 1.25}}) {
    const JankowskiLaw law = makeLaw(0.5, kV0, lin);
    const double reference = SolveOde(law, kV0, true).restitution;
    double dt = contactTimeEstimate(law, kM1, kM2) / 400.0;
    std::vector<double> err;
    for (int i = 0; i < 5; ++i, dt /= 2.0) err.push_back(MeasureImpact(law, kM1, kM2, kV0, dt).restitution - reference);
    std::string line = fmt::format("{} {}: e - e_ode(secants)", law.name(),
                                   lin == Linearisation::kCommitted ? "committed" : "extrapolated");
    for (double x : err) line += fmt::format(" {:+.3e}", x);
    line += "; orders";
    for (std::size_t i = 1; i < err.size(); ++i) {
      const double p = std::log2(std::abs(err[i - 1] / err[i]));
      line += fmt::format(" {:.3f}", p);
      if (i >= 2 && order > 0.0) {
        EXPECT_NEAR(p, order, 0.1) << line;
      }
    }
    fmt::print("{}\n", line);
  }
}

class JankowskiCalibration : public ::testing::TestWithParam<double> {};

TEST_P(JankowskiCalibration, AbutMatchesTheOdeAndTheTableShowsWhatTheFormulaReaches) {
  const double target = GetParam();
  const JankowskiLaw law = makeLaw(target, kV0);
  const double exact = SolveOde(law, kV0, false).restitution, secant = SolveOde(law, kV0, true).restitution;
  // RunImpact's stopping tolerance 1e-3 (not 1e-4): the order-5/4 convergence would go
  // on to dt ~ 4e-7 s at e = 0.2, where the momentum round-off passes 1e-5 (it grows as
  // 1 / dt^2 with this 40-segment law: 6.6e-7 at dt = 3.1e-6 s, 1.05e-5 at 7.8e-7 s).
  // From dt = t_c,est / 800 (not / 200), so that the difference of two runs is in the
  // asymptotic range at any e (at e = 0.9 the first halvings from / 200 agree by chance).
  const ImpactResult r = RunImpact(
      law, kM1, kM2, kV0, ImpactOptions{.tolerance = 1e-3, .initial_dt = contactTimeEstimate(law, kM1, kM2) / 800.0});
  ASSERT_TRUE(r.converged);
  fmt::print("| jankowski | {} | {:.4f} | {:+.4f} | {:.6f} | {:.1e} | {:.1e} | {:.2e} |\n", target, exact,
             exact - target, r.restitution, r.restitution - exact, secant - exact, r.dt);
  const double tol = 2.0 * r.estimated_error + 1e-6;
  EXPECT_NEAR(r.restitution, secant, tol);
  EXPECT_NEAR(r.restitution, exact, tol + 2.0 * std::abs(secant - exact));
  ExpectBalances(r, kV0);
}

INSTANTIATE_TEST_SUITE_P(Targets, JankowskiCalibration, ::testing::Values(0.2, 0.4, 0.6, 0.8, 0.9));

// c ~ x^(1/4) x' scales like the spring: the same xi gives the same e at any v0.
TEST(JankowskiImpact, RestitutionIsIndependentOfTheImpactVelocity) {
  const ImpactResult base = RunImpact(makeLaw(0.6, kV0), kM1, kM2, kV0);
  ASSERT_TRUE(base.converged);
  for (double v0 : {0.25, 4.0}) {
    const ImpactResult r = RunImpact(makeLaw(0.6, v0), kM1, kM2, v0);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.restitution, base.restitution, 2.0 * (r.estimated_error + base.estimated_error) + 1e-6) << v0;
    ExpectBalances(r, v0);
  }
}

}  // namespace two_mass_impact_jankowski_test
}  // namespace abut
