// Adaptive stepping to a tolerance with a per-peak estimate (lib/studies/adaptive_tolerance.hpp):
// exact on a pure O(TOL) error model, and on the two pounding oscillators against the
// event-driven exact solution and against step doubling's estimate.
#include "lib/studies/adaptive_tolerance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/errors.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace adaptive_tolerance_test {

using testing::paperGroundAcc;

TEST(AdaptiveTolerance, TheEstimateIsExactForAnErrorProportionalToTheTolerance) {
  // Q(tol) = Q* (1 + c tol): (Q(tol/4) - Q(tol)) / 3 is the exact error of Q(tol/4).
  const double c = 0.2;
  const auto peaks = [&](double tol) { return std::vector<double>{2.0 * (1 + c * tol), -3.0 * (1 - c * tol)}; };
  AdaptiveToleranceOptions o;
  o.tolerance = 1e-2;
  const auto r = RunAdaptiveToTolerance(peaks, {"a", "b"}, o);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.tolerances, (std::vector<double>{1e-2, 1e-2 / 4}));
  EXPECT_NEAR(r.estimated_error[0], c * 2.5e-3 / (1 + c * 2.5e-3), 1e-14);
  EXPECT_EQ(r.peaks, peaks(2.5e-3));
  // An estimate over the tolerance moves the pair down: c = 20 gives 20 tol / 4 / (1 + 20 tol / 4),
  // 0.048 at 1e-2 against 2.5e-3, 0.012 at 2.5e-3 against 6.25e-4, 0.0031 next: four runs.
  const auto more = RunAdaptiveToTolerance([&](double tol) { return std::vector<double>{1 + 20 * tol}; }, {"a"}, o);
  ASSERT_TRUE(more.converged);
  EXPECT_EQ(more.tolerances.size(), 4u);
  o.max_refinements = 1;
  EXPECT_FALSE(RunAdaptiveToTolerance([&](double tol) { return std::vector<double>{1 + 20 * tol}; }, {"a"}, o).converged);
  o.refinement = 1.0;
  EXPECT_THROW((void)RunAdaptiveToTolerance(peaks, {"a", "b"}, o), InputError);
}

// The two oscillators' peaks N, |uA|, |uB| by one analysis: adaptive at `tol`
// (dt_max 5 ms) or fixed steps `dt` (tol = 0, kAccept).
std::vector<double> OscillatorPeaks(const std::string& integrator, double tol, double dt) {
  const testing::TwoOscillators o;
  contact::Interface iface("AB", 2);
  iface.AddPair("p", o.bN, o.gap, std::make_unique<materials::LinearElasticLaw>(o.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys = o.system();
  TransientOptions options{.dt = dt, .duration = 5.0, .step_control = StepControl::kAccept};
  if (tol > 0.0) options.step_control = StepControl::kAdaptive, options.tolerance = tol;
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, o.iota}}, B, &coupling, *integ,
                             options);
  struct Peaks final : Recorder {
    double N = 0, uA = 0, uB = 0;
    void Record(const StepSample& s) override {
      uA = std::max(uA, std::abs((*s.u)(0)));
      uB = std::max(uB, std::abs((*s.u)(1)));
      N = std::max(N, (*s.r)(0));
    }
  } rec;
  (void)analysis.Run(rec);
  return {rec.N, rec.uA, rec.uB};
}

// The estimate against the truth, and against step doubling (fixed Houbolt steps from
// 4 ms, as tests/lib/studies/step_doubling_test.cpp), the check of it: the adaptive
// and the doubling peaks agree within 3x the sum of their estimates (measured: the
// difference is step doubling's own error, its run being the coarser). Measured true
// error / estimate (TOL 1e-2, 1e-3, 1e-4; N, uA, uB): houbolt 1.11 1.03 0.69, 1.05 0.91
// 0.99, 0.77 0.85 1.05; newmark 3.81 1.02 0.29, 4.56 0.68 0.75, 1.42 0.62 1.22: Newmark's
// force peak, sampled at the step ends, converges erratically (as with fixed steps,
// step_doubling_test.cpp), so its estimate is up to 4.6x optimistic; the true errors
// stay within 0.1 TOL (measured at most 0.102 TOL).
TEST(AdaptiveTolerance, BoundsTheTrueErrorsOfTheOscillatorsAndAgreesWithStepDoubling) {
  const auto exact = testing::TwoOscillators().exact();
  const std::vector<double> ref = {exact.peak_force[0], exact.peak_abs_u(0), exact.peak_abs_u(1)};
  const std::vector<std::string> names = {"N", "uA", "uB"};
  const auto trueError = [&](const std::vector<double>& q, std::size_t i) { return std::abs(q[i] / ref[i] - 1.0); };
  for (const double tol : {1e-2, 1e-3, 1e-4}) {
    StepDoublingOptions d;
    d.tolerance = tol;
    d.initial_dt = 4e-3;
    const auto doubling =
        RunToTolerance([](double dt) { return OscillatorPeaks("houbolt", 0.0, dt); }, names, d);
    ASSERT_TRUE(doubling.converged);
    for (const char* integ : {"houbolt", "newmark"}) {
      SCOPED_TRACE(fmt::format("{} tol {:g}", integ, tol));
      AdaptiveToleranceOptions o;
      o.tolerance = tol;
      // dt_max 5 ms at TOL, scaled with the steps (sqrt of the tolerance) as RunSceneAdaptiveToTolerance does.
      const auto r = RunAdaptiveToTolerance(
          [&](double t) { return OscillatorPeaks(integ, t, 0.005 * std::sqrt(t / tol)); }, names, o);
      ASSERT_TRUE(r.converged);
      for (std::size_t i = 0; i < names.size(); ++i) {
        const double truth = trueError(r.peaks, i);
        const double truth_d = trueError(doubling.peaks, i);
        // |Q_adaptive - Q_doubling| against the two estimates: the check without an exact solution.
        const double apart = std::abs(r.peaks[i] - doubling.peaks[i]) / ref[i];
        std::cout << fmt::format("{} tol {:.0e} {}: adaptive (tol {:.2g}) estimate {:.2e} true {:.2e} ({:.2f} x); "
                                 "doubling (dt {:.3g}) estimate {:.2e} true {:.2e}; apart {:.2e}\n",
                                 integ, tol, names[i], r.tolerances.back(), r.estimated_error[i], truth,
                                 truth / r.estimated_error[i], doubling.dt, doubling.estimated_error[i], truth_d, apart);
        EXPECT_LE(truth, 0.2 * tol) << names[i];  // measured at most 0.1 TOL (newmark N at 1e-3)
        EXPECT_LE(truth, (std::string(integ) == "houbolt" ? 2.0 : 6.0) * r.estimated_error[i]) << names[i];
        EXPECT_LE(apart, 3.0 * (r.estimated_error[i] + doubling.estimated_error[i])) << names[i];
      }
    }
  }
}

}  // namespace adaptive_tolerance_test
}  // namespace abut
