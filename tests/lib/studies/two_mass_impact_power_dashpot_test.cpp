// The power-law dashpot (materials/normal_law_power_dashpot.hpp) in the impact test of
// lib/studies/two_mass_impact.hpp,
//     m x'' + alpha sqrt(m k) x^((p-1)/2) x' + k x^p = 0   (force max(0, ...): no tension),
// against an exact reference:
//   p = 1:      the Kelvin-Voigt no-tension closed form with xi = alpha / 2 (Schwager
//               and Poeschel 2007, tests/support/impact_closed_forms.hpp);
//   p = 1.5, 2: the independent dopri5 integration of the ODE (tests/support/impact_ode.hpp,
//               1e-12) with the same clamp max(0, k x^p + c(x) x') in both phases: with the
//               exact k x^p it is the model's e, with the law's secants abut's elastic force.
// Tolerances (as two_mass_impact_jankowski_test.cpp): abut agrees with the reference of its
// own elastic force within 2 x RunImpact's estimated error + 1e-6 (first-order convergence
// for p = 1, where the dashpot force jumps to c v0 at impact: the estimate is the finest
// run's error; order 5/4 and above for p > 1, where it overestimates it), and with the exact
// law within that plus twice the secant effect |e_ode(secants) - e_ode(exact)|.
// Also: the orders of the linearisations, e independent of v0 (d_max scaled with v0^(2/(p+1))), energy and momentum balances,
// damping in both phases from the committed state, and bad input naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <tuple>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/studies/two_mass_impact.hpp"
#include "materials/normal_law_power_dashpot.hpp"
#include "tests/support/impact_closed_forms.hpp"
#include "tests/support/impact_ode.hpp"

namespace abut {
namespace two_mass_impact_power_dashpot_test {

using materials::PowerDashpotLaw;
using Linearisation = PowerDashpotLaw::Linearisation;

constexpr double kM1 = 100.0, kM2 = 100.0, kV0 = 1.0;
constexpr int kSegments = 40;

// Stiffnesses giving an undamped penetration of 2 ... 7 mm at 1 m/s (50 t).
double stiffnessFor(double p) { return p == 1.0 ? 1e6 : p == 1.5 ? 2.5e7 : 1e10; }

// The undamped largest penetration ((p + 1) m v0^2 / (2 k))^(1/(p+1)) [m].
double undampedPenetration(double p, double v0) {
  return std::pow((p + 1.0) * reducedMass(kM1, kM2) * v0 * v0 / (2.0 * stiffnessFor(p)), 1.0 / (p + 1.0));
}

PowerDashpotLaw makeLaw(double p, double alpha, double v0, Linearisation lin = Linearisation::kExtrapolated) {
  return {stiffnessFor(p), p, alpha, reducedMass(kM1, kM2), 1.05 * undampedPenetration(p, v0),
          PowerDashpotLaw::Options{.segments = kSegments, .linearisation = lin}};
}

// The reference ODE with the no-tension clamp, the exact spring or the law's secants.
double odeRestitution(const PowerDashpotLaw& law, double v0, bool secants) {
  const auto force = [&](double x, double v, int, double) {
    if (x <= 0.0) return 0.0;
    return std::max(0.0, (secants ? law.piecewise().force(x) : law.exactForce(x)) + law.dashpotAt(x) * v);
  };
  return testing_support::IntegrateImpact(force, reducedMass(kM1, kM2), v0, contactTimeEstimate(law, kM1, kM2))
      .restitution;
}

// The exact e of the model: the closed form for p = 1, the ODE with the exact spring otherwise.
double exactRestitution(const PowerDashpotLaw& law) {
  if (law.exponent() == 1.0)
    return testing_support::kelvinVoigtNoTension(0.5 * law.alpha(), std::sqrt(law.stiffness() / law.reducedMass())).e;
  return odeRestitution(law, kV0, false);
}

// RunImpact to 1e-3 (not 1e-4) from dt = t_c,est / 800, as for Jankowski: with 40 secants
// the momentum round-off grows as 1 / dt^2 and passes 1e-5 near dt = 8e-7 s (measured
// 1.06e-5 at p = 1.5, alpha = 1, with 1e-4); from / 800 the difference of two runs is in
// the asymptotic range. e is then known to estimated_error (~1e-4), checked below.
ImpactResult runImpact(const PowerDashpotLaw& law, double v0) {
  return RunImpact(law, kM1, kM2, v0,
                   ImpactOptions{.tolerance = 1e-3, .initial_dt = contactTimeEstimate(law, kM1, kM2) / 800.0});
}

void ExpectBalances(const ImpactResult& r, double v0) {
  const double e = r.restitution;
  EXPECT_NEAR(r.energy_lost, 0.5 * reducedMass(kM1, kM2) * (1.0 - e * e) * v0 * v0, 1e-5 * 0.5 * kM1 * v0 * v0);
  EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
}

TEST(PowerDashpotLaw, DampsInBothPhasesFromTheCommittedState) {
  PowerDashpotLaw law = makeLaw(1.5, 0.5, kV0, Linearisation::kCommitted);
  const double scale = 0.5 * std::sqrt(reducedMass(kM1, kM2) * stiffnessFor(1.5));
  EXPECT_TRUE(law.hasDamping());
  EXPECT_EQ(law.dampingCoefficient(), 0.0);  // c(0) = 0 for p > 1
  law.SetTrialPenetration(0.002);
  EXPECT_EQ(law.dampingCoefficient(), 0.0);  // a trial changes nothing
  law.Commit();
  EXPECT_NEAR(law.dampingCoefficient(), scale * std::pow(0.002, 0.25), 1e-12 * scale);  // approach
  law.SetTrialPenetration(0.0015);
  law.Commit();
  EXPECT_NEAR(law.dampingCoefficient(), scale * std::pow(0.0015, 0.25), 1e-12 * scale);  // restitution too
  law.SetTrialPenetration(-1e-5);
  law.Commit();
  EXPECT_EQ(law.dampingCoefficient(), 0.0);  // open: forgotten
  EXPECT_FALSE(makeLaw(1.5, 0.0, kV0).hasDamping());
}

// Extrapolated: c at 2 d_n - d_{n-1}.
TEST(PowerDashpotLaw, ExtrapolatedTakesTheDashpotAtTheExtrapolatedPenetration) {
  PowerDashpotLaw law = makeLaw(2.0, 0.5, kV0, Linearisation::kExtrapolated);
  for (double d : {0.001, 0.0015}) {
    law.SetTrialPenetration(d);
    law.Commit();
  }
  EXPECT_DOUBLE_EQ(law.dampingCoefficient(), law.dashpotAt(0.002));
}

// p = 1: k d exactly (one segment), c = alpha sqrt(m k) constant, also before the contact.
TEST(PowerDashpotLaw, IsTheLinearDashpotForPEqualOne) {
  const PowerDashpotLaw law = makeLaw(1.0, 0.4, kV0);
  ASSERT_EQ(law.piecewise().numKinks(), 1);
  EXPECT_DOUBLE_EQ(law.piecewise().slope(0), 1e6);
  EXPECT_DOUBLE_EQ(law.piecewise().force(0.5), 5e5);
  EXPECT_DOUBLE_EQ(law.dampingCoefficient(), 0.4 * std::sqrt(50.0 * 1e6));
}

TEST(PowerDashpotLaw, RejectsBadParametersNamingThem) {
  for (const auto& [k, p, alpha, m, field] :
       {std::tuple{0.0, 1.5, 0.1, 1.0, "k"}, std::tuple{-1.0, 1.5, 0.1, 1.0, "k"}, std::tuple{1e7, 0.9, 0.1, 1.0, "p"},
        std::tuple{1e7, 3.1, 0.1, 1.0, "p"}, std::tuple{1e7, 1.5, -0.1, 1.0, "alpha"},
        std::tuple{1e7, 1.5, 0.1, 0.0, "m"}, std::tuple{1e7, 1.5, 0.1, -2.0, "m"}}) {
    try {
      (void)PowerDashpotLaw(k, p, alpha, m, 0.01, {}, "scene.json", "/law/");
      ADD_FAILURE() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), std::string("/law/") + field) << e.what();
    }
  }
  EXPECT_THROW((void)PowerDashpotLaw(1e7, 1.5, 0.1, 1.0, 0.0, {}), InputError);
  EXPECT_THROW((void)PowerDashpotLaw(1e7, 1.5, 0.1, 1.0, 0.01, {.segments = 0}), InputError);
}

// The ODE reference reproduces the closed form where there is one (p = 1): a check of the
// reference and of its no-tension separation.
TEST(PowerDashpotImpact, TheOdeReferenceIsTheClosedFormForPEqualOne) {
  for (double alpha : {0.2, 1.0}) {
    const PowerDashpotLaw law = makeLaw(1.0, alpha, kV0);
    EXPECT_NEAR(odeRestitution(law, kV0, false), exactRestitution(law), 1e-9) << alpha;
  }
}

class PowerDashpotCalibration : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(PowerDashpotCalibration, RestitutionIsTheExactOne) {
  const auto [p, alpha] = GetParam();
  const PowerDashpotLaw law = makeLaw(p, alpha, kV0);
  const double exact = exactRestitution(law);
  const double secant = p == 1.0 ? exact : odeRestitution(law, kV0, true);
  const ImpactResult r = runImpact(law, kV0);
  ASSERT_TRUE(r.converged);
  fmt::print("| {} | {} | {:.6f} | {:.6f} | {:+.1e} | {:.1e} | {:.1e} | {:.2e} |\n", p, alpha, exact, r.restitution,
             r.restitution - exact, secant - exact, r.estimated_error, r.dt);
  const double tol = 2.0 * r.estimated_error + 1e-6;
  EXPECT_NEAR(r.restitution, secant, tol);
  EXPECT_NEAR(r.restitution, exact, tol + 2.0 * std::abs(secant - exact));
  ExpectBalances(r, kV0);
}

INSTANTIATE_TEST_SUITE_P(ExponentsAndAlphas, PowerDashpotCalibration,
                         ::testing::Combine(::testing::Values(1.0, 1.5, 2.0), ::testing::Values(0.2, 1.0)));

// The scaling of the header: with d_max ~ v0^(2/(p+1)) the same alpha gives the same e at any v0.
TEST(PowerDashpotImpact, RestitutionIsIndependentOfTheImpactVelocity) {
  for (double p : {1.0, 1.5, 2.0}) {
    const ImpactResult base = runImpact(makeLaw(p, 0.5, kV0), kV0);
    ASSERT_TRUE(base.converged);
    for (double v0 : {0.25, 4.0}) {
      const ImpactResult r = runImpact(makeLaw(p, 0.5, v0), v0);
      ASSERT_TRUE(r.converged);
      fmt::print("p {} v0 {}: e {:.6f} (v0 = 1: {:.6f})\n", p, v0, r.restitution, base.restitution);
      EXPECT_NEAR(r.restitution, base.restitution, 2.0 * (r.estimated_error + base.estimated_error) + 1e-6)
          << p << " " << v0;
      ExpectBalances(r, v0);
    }
  }
}

// Against the ODE of the same secant law, dt0 = t_c,est / 400 halved 4 times. committed:
// first order. extrapolated: c ~ d^((p-1)/2) is not differentiable at d = 0, so in the
// first steps (d ~ v0 dt) the extrapolated coefficient is off by O(dt^((p-1)/2)) over O(1)
// steps, an impulse error O(dt^((p+1)/2)): order 5/4 for p = 1.5 (as Jankowski's), 3/2 for
// p = 2. Measured: p = 1.5 committed 0.70 0.96 0.99 1.00, extrapolated 0.84 1.32 1.29 1.27;
// p = 2 committed 0.58 0.57 0.86 0.94, extrapolated 0.95 0.52 1.65 1.61 (the pre-asymptotic
// range is longer for p = 2). Checked: p = 1.5 the last three orders +- 0.1, p = 2 the last +- 0.15.
TEST(PowerDashpotImpact, TheDampingLinearisationConvergesAtItsOrder) {
  for (const auto& [p, lin, order] :
       {std::tuple{1.5, Linearisation::kCommitted, 1.0}, std::tuple{1.5, Linearisation::kExtrapolated, 1.25},
        std::tuple{2.0, Linearisation::kCommitted, 1.0}, std::tuple{2.0, Linearisation::kExtrapolated, 1.5}}) {
    const PowerDashpotLaw law = makeLaw(p, 0.5, kV0, lin);
    const double reference = odeRestitution(law, kV0, true);
    double dt = contactTimeEstimate(law, kM1, kM2) / 400.0;
    std::vector<double> err;
    for (int i = 0; i < 5; ++i, dt /= 2.0) err.push_back(MeasureImpact(law, kM1, kM2, kV0, dt).restitution - reference);
    std::string line =
        fmt::format("p {} {}: e - e_ode(secants)", p, lin == Linearisation::kCommitted ? "committed" : "extrapolated");
    for (double x : err) line += fmt::format(" {:+.2e}", x);
    line += "; orders";
    for (std::size_t i = 1; i < err.size(); ++i) {
      const double observed = std::log2(std::abs(err[i - 1] / err[i]));
      line += fmt::format(" {:.2f}", observed);
      if (p == 1.5 && i >= 2) {
        EXPECT_NEAR(observed, order, 0.1) << line;
      }
      if (p == 2.0 && i == err.size() - 1) {
        EXPECT_NEAR(observed, order, 0.15) << line;
      }
    }
    fmt::print("{}\n", line);
  }
}

}  // namespace two_mass_impact_power_dashpot_test
}  // namespace abut
