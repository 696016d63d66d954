// Adaptive time stepping (TransientAnalysis, StepControl::kAdaptive) against the
// truth: the two pounding oscillators (tests/support/two_oscillators.hpp) and
// their event-driven exact solution (lib/studies/exact_pounding_solver.hpp).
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
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace transient_analysis_adaptive_test {

using testing::paperGroundAcc;

// Peaks of |u_A|, |u_B| and of the pair's force over every committed step.
class PeakRecorder final : public Recorder {
 public:
  void Record(const StepSample& s) override {
    uA = std::max(uA, std::abs((*s.u)(0)));
    uB = std::max(uB, std::abs((*s.u)(1)));
    if (s.r && s.r->size() > 0) N = std::max(N, (*s.r)(0));
  }
  double uA = 0, uB = 0, N = 0;
};

struct Outcome {
  double eN = 0, eA = 0, eB = 0;  // true relative errors of the peaks
  TransientStatistics stats;
  double worst() const { return std::max({eN, eA, eB}); }
  long taken() const { return stats.steps + stats.substeps; }
};

const ExactPoundingResult& exactSolution() {
  static const ExactPoundingResult e = testing::TwoOscillators().exact();
  return e;
}

Outcome RunOscillators(const std::string& integrator, TransientOptions options) {
  const testing::TwoOscillators o;
  contact::Interface iface("AB", 2);
  iface.AddPair("p", o.bN, o.gap, std::make_unique<materials::LinearElasticLaw>(o.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys = o.system();
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, o.iota}}, B, &coupling, *integ,
                             options);
  PeakRecorder peaks;
  Outcome out;
  out.stats = analysis.Run(peaks);
  const ExactPoundingResult& e = exactSolution();
  out.eN = std::abs(peaks.N / e.peak_force[0] - 1.0);
  out.eA = std::abs(peaks.uA / e.peak_abs_u(0) - 1.0);
  out.eB = std::abs(peaks.uB / e.peak_abs_u(1) - 1.0);
  return out;
}

TransientOptions adaptive(double tolerance, double dt_max = 0.005) {
  return {.dt = dt_max, .duration = 5.0, .step_control = StepControl::kAdaptive, .tolerance = tolerance};
}

// The true relative errors of the peak contact force and both peak displacements
// against the exact solution stay within half the tolerance and fall with it.
// Measured (newmark; generalized-alpha alike), errors N, uA, uB and steps taken:
//   1e-2: 1.5e-4 1.2e-4 4.4e-5   2087      1e-3: 1.7e-4 2.2e-5 7.6e-7   6128
//   1e-4: 2.7e-5 3.8e-6 4.1e-7  19127      1e-5: 1.8e-6 3.6e-7 4.4e-8  61399
// Houbolt (Milne's estimate, its velocity criterion; integrators/houbolt.hpp):
//   1e-2: 1.2e-4 1.4e-4 4.0e-6   4777      1e-3: 1.6e-5 1.8e-5 1.7e-6  15254
//   1e-4: 4.9e-6 2.0e-6 4.0e-7  42634      1e-5: 9.5e-7 1.7e-7 5.4e-8  98707
// (2.3x to 1.6x Newmark's steps, errors 0.01 to 0.1 of TOL: its criterion is the
// stricter on the stiff contact mode).
// The criterion (the local errors add up to at most TOL U) is conservative: the
// errors are 0.015 to 0.27 of TOL. At 1e-2 the 5 ms dt_max and the sampling of the
// force peak at the step ends dominate, so the force error first falls from 1e-3 on
// (from 1e-2 to 1e-3 it does not: 1.5e-4 -> 1.7e-4); from 1e-3 every error falls at
// every decade and by at least 10x over two (measured 17x to 157x).
TEST(AdaptiveStepping, TrueErrorsFallWithTheToleranceAndStayWithinHalfOfIt) {
  const std::vector<double> tolerances = {1e-2, 1e-3, 1e-4, 1e-5};
  for (const char* integ : {"newmark", "generalized-alpha", "houbolt"}) {
    SCOPED_TRACE(integ);
    std::vector<Outcome> runs;
    for (const double tol : tolerances) {
      const Outcome r = RunOscillators(integ, adaptive(tol));
      std::cout << fmt::format("{} tol {:.0e}: N {:.2e} uA {:.2e} uB {:.2e}, steps {} (+{} at events), {} rejected, "
                               "{} over tolerance, {} factorizations, dt {:.3g} to {:.3g} s\n",
                               integ, tol, r.eN, r.eA, r.eB, r.stats.steps, r.stats.substeps, r.stats.rejected_steps,
                               r.stats.steps_over_tolerance,
                               r.stats.factorizations, r.stats.smallest_step, r.stats.largest_step);
      EXPECT_LE(r.worst(), 0.5 * tol) << "tolerance " << tol;
      if (std::string(integ) == "houbolt") {
        // Houbolt's criterion weighs the contact mode's phase against the velocity
        // scale (TransientIntegrator::localErrorMeasure): it asks for steps below dt_min
        // during the contacts (measured 11, 44, 58, 5188 steps accepted over tolerance on
        // the lowest rung, 5 % of the steps at 1e-5), the errors stay 0.01 to 0.1 of TOL.
        EXPECT_LE(r.stats.steps_over_tolerance, r.stats.steps / 10);
      } else {
        EXPECT_EQ(r.stats.steps_over_tolerance, 0);
      }
      runs.push_back(r);
    }
    for (std::size_t k = 2; k < runs.size(); ++k) {
      EXPECT_LT(runs[k].eN, runs[k - 1].eN) << "tolerance " << tolerances[k];
      EXPECT_LT(runs[k].eA, runs[k - 1].eA) << "tolerance " << tolerances[k];
      EXPECT_LT(runs[k].eB, runs[k - 1].eB) << "tolerance " << tolerances[k];
    }
    EXPECT_GE(runs[1].eN / runs[3].eN, 10.0);
    EXPECT_GE(runs[1].eA / runs[3].eA, 10.0);
    EXPECT_GE(runs[1].eB / runs[3].eB, 10.0);
  }
}

// Fixed steps (newmark, event location) of equal accuracy need more steps than the
// adaptive run takes (rejected steps counted): "equal accuracy" robustly, as in
// docs/benchmarks.md (e), every finer step keeping the error (a single fixed step
// count can fall on the peaks by luck: 61403 steps give 1.3e-6, 61399 6.3e-6). Some
// fixed run with n to 1.5 n steps, n the adaptive count, is worse than the adaptive
// run, so the robust fixed count exceeds n. Measured worst of the fixed runs against
// the adaptive error: 1e-2: 7.6e-3 vs 1.5e-4; 1e-3: 5.1e-4 vs 1.7e-4; 1e-4: 7.4e-5 vs
// 2.7e-5; 1e-5: 4.3e-6 vs 1.8e-6.
TEST(AdaptiveStepping, FixedStepsOfEqualAccuracyNeedMoreSteps) {
  for (const double tol : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const Outcome a = RunOscillators("newmark", adaptive(tol));
    const long n = a.taken() + a.stats.rejected_steps;
    double worst_fixed = 0.0;
    for (const double f : {1.0, 1.1, 1.2, 1.3, 1.4, 1.5}) {
      const long m = std::lround(f * static_cast<double>(n));
      const Outcome r =
          RunOscillators("newmark", {.dt = 5.0 / m, .duration = 5.0, .step_control = StepControl::kLocate});
      worst_fixed = std::max(worst_fixed, r.worst());
    }
    std::cout << fmt::format("tol {:.0e}: adaptive {:.2e} with {} steps, worst fixed of {} to {} steps {:.2e}\n", tol,
                             a.worst(), n, n, std::lround(1.5 * n), worst_fixed);
    EXPECT_GE(worst_fixed, 1.5 * a.worst()) << "tolerance " << tol;
  }
}

// Steps are rungs dt_max / 2^k only, each factorised once: a few dozen factors
// (the rungs used, the last step's and those of the event location's trial steps)
// for thousands of steps.
TEST(AdaptiveStepping, StepsAreRungsOfTheLadderFactorisedOnce) {
  const Outcome r = RunOscillators("newmark", adaptive(1e-4));
  const double kmin = std::log2(0.005 / r.stats.smallest_step), kmax = std::log2(0.005 / r.stats.largest_step);
  EXPECT_NEAR(kmin, std::round(kmin), 1e-9);
  EXPECT_NEAR(kmax, std::round(kmax), 1e-9);
  EXPECT_LE(std::round(kmin), 10);  // dt_min = dt_max / 1024
  EXPECT_GT(r.stats.steps, 10000);
  EXPECT_LT(r.stats.factorizations, 60);
  EXPECT_EQ(r.stats.substeps, 6);  // 3 impacts: 6 events end steps
}

TEST(AdaptiveStepping, IntegratorsWithoutAnEstimateAreRefused) {
  EXPECT_THROW((void)RunOscillators("newmark-linear", adaptive(1e-3)), InputError);
  EXPECT_THROW((void)RunOscillators("newmark", adaptive(0.0)), InputError);
  TransientOptions o = adaptive(1e-3);
  o.dt_min = 0.01;  // above dt_max
  EXPECT_THROW((void)RunOscillators("newmark", o), InputError);
}

}  // namespace transient_analysis_adaptive_test
}  // namespace abut
