// The Hunt-Crossley family (materials/normal_law_hunt_crossley.hpp) in the impact test
// of lib/studies/two_mass_impact.hpp, against an independent integration of the
// single-impact ODE m x'' + max(0, k x^n + chi x^n x') = 0 (tests/support/impact_ode.hpp,
// Dormand-Prince 5(4) at 1e-12): the restitution each calibration formula achieves at
// its target (the table of docs/impact-laws/hunt_crossley.md is printed here), the convergence order
// of the per-step damping linearisation, e independent of v0, and the energy and
// momentum balances.
//
// Two ODE references per case: with the exact k x^n (the MODEL's e, the table) and with
// the law's secant interpolation of it (abut's elastic force, so that the difference
// abut - ODE is the step and damping-linearisation error alone). abut must agree with the
// second within 2 x its estimated error + 1e-6 (RunImpact's estimated_error is
// |e(dt) - e(2 dt)|: the finest run's own error for a first-order method, a third of it
// for a second-order one; 1e-6 for the ODE and the zero-crossing extrapolation), and with
// the first within that plus twice the linearisation effect |e_secant - e_exact|.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <tuple>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/studies/two_mass_impact.hpp"
#include "materials/normal_law_hunt_crossley.hpp"
#include "tests/support/impact_ode.hpp"

namespace abut {
namespace two_mass_impact_hunt_crossley_test {

using materials::HuntCrossleyLaw;
using Model = HuntCrossleyLaw::DampingModel;
using Linearisation = HuntCrossleyLaw::Linearisation;

constexpr double kK = 2.5e7;  // kN/m^1.5
constexpr double kM1 = 100.0, kM2 = 100.0, kV0 = 1.0;
constexpr int kSegments = 40;

// The undamped Hertz impact's largest penetration (5 m_r v0^2 / (4 k))^(2/5): d_max is
// set 5 % above it (a damped impact penetrates less), so that the secants' size scales with v0.
double hertzPenetration(double v0) { return std::pow(5.0 * reducedMass(kM1, kM2) * v0 * v0 / (4.0 * kK), 0.4); }

HuntCrossleyLaw makeLaw(double chi, double v0, Linearisation lin = Linearisation::kExtrapolated) {
  return {kK, chi, 1.05 * hertzPenetration(v0), HuntCrossleyLaw::Options{.segments = kSegments, .linearisation = lin}};
}

// The ODE's e with the exact power law (secants = false) or the law's secants.
testing_support::OdeImpact SolveOde(const HuntCrossleyLaw& law, double v0, bool secants) {
  const double n = law.exponent();
  const auto force = [&](double x, double v, int, double) {
    if (x <= 0.0) return 0.0;
    const double elastic = secants ? law.piecewise().force(x) : law.exactForce(x);
    return std::max(0.0, elastic + law.chi() * std::pow(x, n) * v);
  };
  return testing_support::IntegrateImpact(force, reducedMass(kM1, kM2), v0, contactTimeEstimate(law, kM1, kM2));
}

void ExpectBalances(const ImpactResult& r, double v0) {
  // As in two_mass_impact_test.cpp: 1e-5 of the initial kinetic energy and of the momentum.
  const double e = r.restitution;
  EXPECT_NEAR(r.energy_lost, 0.5 * reducedMass(kM1, kM2) * (1.0 - e * e) * v0 * v0, 1e-5 * 0.5 * kM1 * v0 * v0);
  EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
}

const char* modelName(Model m) {
  return m == Model::kHuntCrossley         ? "hunt_crossley"
         : m == Model::kLankaraniNikravesh ? "lankarani_nikravesh"
                                           : "flores";
}

TEST(HuntCrossleyLaw, DampingFollowsTheCommittedPenetration) {
  const double chi = 3e6;
  for (const Linearisation lin : {Linearisation::kCommitted, Linearisation::kExtrapolated}) {
    HuntCrossleyLaw law = makeLaw(chi, kV0, lin);
    EXPECT_TRUE(law.hasDamping());  // although c_n = 0 before the first contact
    EXPECT_EQ(law.dampingCoefficient(), 0.0);
    law.SetTrialPenetration(0.002);
    EXPECT_EQ(law.dampingCoefficient(), 0.0);  // a trial does not change the step's c_n
    law.Commit();
    const double c1 = chi * std::pow(lin == Linearisation::kCommitted ? 0.002 : 0.004, 1.5);
    EXPECT_NEAR(law.dampingCoefficient(), c1, 1e-12 * c1);
    law.SetTrialPenetration(0.003);
    law.Commit();
    const double c2 = chi * std::pow(lin == Linearisation::kCommitted ? 0.003 : 0.004, 1.5);
    EXPECT_NEAR(law.dampingCoefficient(), c2, 1e-12 * c2);
    law.SetTrialPenetration(-1e-4);  // opens: the penetration is forgotten
    law.Commit();
    EXPECT_EQ(law.dampingCoefficient(), 0.0);
    EXPECT_TRUE(law.hasDamping());
  }
  EXPECT_FALSE(makeLaw(0.0, kV0).hasDamping());
}

// c_n = 0 when the analysis is set up (no penetration yet): ContactCoupling must still give
// the contact problem the rate map (it asks hasDamping(), not c_n > 0; without the map
// ContactProblem::Solve throws InputError for a law with damping), and the damping acts.
TEST(HuntCrossleyImpact, TheCouplingSetsUpTheRateMapAlthoughCnIsZeroAtTheStart) {
  const HuntCrossleyLaw law = makeLaw(kK * HuntCrossleyLaw::hysteresisFactor(Model::kFlores, 0.5, kV0), kV0);
  ASSERT_EQ(law.dampingCoefficient(), 0.0);
  ImpactMeasurement m;
  ASSERT_NO_THROW(m = MeasureImpact(law, kM1, kM2, kV0, contactTimeEstimate(law, kM1, kM2) / 400.0));
  EXPECT_LT(m.restitution, 0.6);
}

TEST(HuntCrossleyLaw, HysteresisFactorsAreThePublishedFormulas) {
  const double e = 0.7, v0 = 2.0;
  EXPECT_DOUBLE_EQ(HuntCrossleyLaw::hysteresisFactor(Model::kHuntCrossley, e, v0), 3.0 * 0.3 / 4.0);
  EXPECT_DOUBLE_EQ(HuntCrossleyLaw::hysteresisFactor(Model::kLankaraniNikravesh, e, v0), 3.0 * 0.51 / 8.0);
  EXPECT_DOUBLE_EQ(HuntCrossleyLaw::hysteresisFactor(Model::kFlores, e, v0), 8.0 * 0.3 / (5.0 * 0.7 * 2.0));
  for (Model m : {Model::kHuntCrossley, Model::kLankaraniNikravesh, Model::kFlores})
    EXPECT_EQ(HuntCrossleyLaw::hysteresisFactor(m, 1.0, v0), 0.0);
}

TEST(HuntCrossleyLaw, RejectsBadParametersNamingThem) {
  for (const auto& [k, chi, d_max, n, segments, field] :
       {std::tuple{0.0, 1.0, 0.01, 1.5, 20, "k"}, std::tuple{1e7, -1.0, 0.01, 1.5, 20, "chi"},
        std::tuple{1e7, std::nan(""), 0.01, 1.5, 20, "chi"}, std::tuple{1e7, 1.0, 0.0, 1.5, 20, "d_max"},
        std::tuple{1e7, 1.0, 0.01, 0.9, 20, "n"}, std::tuple{1e7, 1.0, 0.01, 3.5, 20, "n"},
        std::tuple{1e7, 1.0, 0.01, 1.5, 0, "segments"}}) {
    try {
      (void)HuntCrossleyLaw(k, chi, d_max, HuntCrossleyLaw::Options{.n = n, .segments = segments}, "scene.json",
                            "/law/");
      ADD_FAILURE() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), std::string("/law/") + field) << e.what();
    }
  }
}

// The linearisation's convergence order: e at dt0, dt0/2, ..., dt0/16 (dt0 = t_c,est / 400)
// against the ODE of the same secant law (its 1e-12 error is negligible), order =
// log2(err(dt) / err(dt/2)). Committed: the coefficient lags the end-of-step one by a step,
// O(dt): first order, measured 0.987, 1.001, 1.017, 1.003; the last three are checked to
// 1 +- 0.1 (a half or second order is far outside). Extrapolated: O(dt^2) while the steps
// are equal; measured errors 2.9e-4, 1.2e-5, 2.5e-6, 2.7e-7, 4.2e-7: at least second order
// (2.8 from t_c/800 to t_c/3200) down to a floor of ~5e-7 that no longer follows dt
// (Newmark's error at the 2 x 40 kink crossings of the secant law, which depends on where
// the kinks fall in the steps): checked as an order > 1.8 over that range and an error
// < 1e-6 at the finest step.
TEST(HuntCrossleyImpact, TheDampingLinearisationConvergesAtItsOrder) {
  const double chi = kK * HuntCrossleyLaw::hysteresisFactor(Model::kLankaraniNikravesh, 0.5, kV0);
  for (const auto& [lin, order] :
       {std::pair{Linearisation::kCommitted, 1.0}, std::pair{Linearisation::kExtrapolated, 0.0}}) {
    const HuntCrossleyLaw law = makeLaw(chi, kV0, lin);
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
    if (lin == Linearisation::kExtrapolated) {
      // At least second order from t_c / 800 to t_c / 3200, down to the floor.
      EXPECT_GT(std::log2(std::abs(err[1] / err[3])) / 2.0, 1.8) << line;
      EXPECT_LT(std::abs(err.back()), 1e-6) << line;
    }
  }
}

// Target e -> achieved e of each formula (the model's, from the exact ODE) and abut's.
class HuntCrossleyCalibration : public ::testing::TestWithParam<std::tuple<Model, double>> {};

TEST_P(HuntCrossleyCalibration, AbutMatchesTheOdeAndTheTableShowsWhatTheFormulaReaches) {
  const auto [model, target] = GetParam();
  const double chi = kK * HuntCrossleyLaw::hysteresisFactor(model, target, kV0);
  const HuntCrossleyLaw law = makeLaw(chi, kV0);
  const double exact = SolveOde(law, kV0, false).restitution, secant = SolveOde(law, kV0, true).restitution;
  const ImpactResult r = RunImpact(law, kM1, kM2, kV0);
  ASSERT_TRUE(r.converged);
  fmt::print("| {} | {} | {:.4f} | {:+.4f} | {:.6f} | {:.1e} | {:.1e} | {:.2e} |\n", modelName(model), target, exact,
             exact - target, r.restitution, r.restitution - exact, secant - exact, r.dt);
  const double tol = 2.0 * r.estimated_error + 1e-6;
  EXPECT_NEAR(r.restitution, secant, tol);
  EXPECT_NEAR(r.restitution, exact, tol + 2.0 * std::abs(secant - exact));
  ExpectBalances(r, kV0);
}

INSTANTIATE_TEST_SUITE_P(TargetsAndFormulas, HuntCrossleyCalibration,
                         ::testing::Combine(::testing::Values(Model::kHuntCrossley, Model::kLankaraniNikravesh,
                                                              Model::kFlores),
                                            ::testing::Values(0.2, 0.4, 0.6, 0.8, 0.9)));

// chi proportional to k / v0 makes e a function of the target alone: the same e at
// v0 = 0.25, 1 and 4 m/s (d_max scaled with the penetration, so the secants scale too:
// the linearised law is self-similar as well). A chi calibrated at 1 m/s and kept at
// 4 m/s gives another e (the calibration, not the law, removes the v0 dependence).
TEST(HuntCrossleyImpact, RestitutionIsIndependentOfTheImpactVelocity) {
  const double target = 0.6;
  const auto calibrated = [&](double v0) {
    return makeLaw(kK * HuntCrossleyLaw::hysteresisFactor(Model::kLankaraniNikravesh, target, v0), v0);
  };
  const ImpactResult base = RunImpact(calibrated(kV0), kM1, kM2, kV0);
  ASSERT_TRUE(base.converged);
  for (double v0 : {0.25, 4.0}) {
    const ImpactResult r = RunImpact(calibrated(v0), kM1, kM2, v0);
    ASSERT_TRUE(r.converged);
    fmt::print("v0 {}: e {:.6f} (v0 = 1: {:.6f})\n", v0, r.restitution, base.restitution);
    EXPECT_NEAR(r.restitution, base.restitution, 2.0 * (r.estimated_error + base.estimated_error) + 1e-6) << v0;
    ExpectBalances(r, v0);
  }
  const HuntCrossleyLaw fixed =
      makeLaw(kK * HuntCrossleyLaw::hysteresisFactor(Model::kLankaraniNikravesh, target, kV0), 4.0);
  const ImpactResult faster = RunImpact(fixed, kM1, kM2, 4.0);
  ASSERT_TRUE(faster.converged);
  EXPECT_LT(faster.restitution, base.restitution - 0.1);  // 4 times the dashpot speed: far more loss
}

}  // namespace two_mass_impact_hunt_crossley_test
}  // namespace abut
