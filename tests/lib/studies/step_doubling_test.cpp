// Step doubling (lib/studies/step_doubling.hpp): exact on a pure h^p error model, and on
// the two pounding oscillators against the event-driven exact solution.
#include "lib/studies/step_doubling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/errors.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace step_doubling_test {

using testing::paperGroundAcc;

TEST(StepDoubling, RichardsonIsExactForAPureSecondOrderError) {
  // Q(h) = Q* (1 + c h^2): the estimate (Q(h/2) - Q(h)) / 3 is the exact error of Q(h/2).
  const double c = 50.0;
  std::vector<double> truth = {2.0, -3.0};
  const auto peaks = [&](double h) { return std::vector<double>{truth[0] * (1 + c * h * h), truth[1] * (1 - c * h * h)}; };
  StepDoublingOptions o;
  o.tolerance = 1e-4;
  o.initial_dt = 0.01;
  const auto r = RunToTolerance(peaks, {"a", "b"}, o);
  ASSERT_TRUE(r.converged);
  // Relative to the reported peak Q(dt) = Q* (1 + c dt^2), as the estimate is.
  const double true_err = c * r.dt * r.dt / (1.0 + c * r.dt * r.dt);
  // Rounding only: the estimate is a difference of O(1) numbers, 1e-15 relative.
  EXPECT_NEAR(r.estimated_error[0], true_err, 1e-12);
  EXPECT_LE(r.max_estimated_error, o.tolerance);
  // It stopped at the first step that meets the tolerance (the previous one did not).
  EXPECT_GT(c * 4 * r.dt * r.dt / (1.0 + c * 4 * r.dt * r.dt), o.tolerance);
  EXPECT_EQ(r.dts.size(), 1u + static_cast<std::size_t>(std::log2(o.initial_dt / r.dt) + 0.5));
}

// The scene rule: shears against the largest shear, torques against the larger of
// the largest torque and that shear x 1 m, contact forces against the largest one.
TEST(StepDoubling, ErrorScalesPerKind) {
  using K = PeakKind;
  const std::vector<K> kinds = {K::kShear, K::kShear, K::kTorque, K::kShear, K::kTorque, K::kNormalForce,
                                K::kNormalForce};
  const auto s = errorScales(kinds, {500.0, -20.0, 0.04, 300.0, 0.01, 1005.0, -3.0});
  EXPECT_EQ(s, (std::vector<double>{500.0, 500.0, 500.0 * kTorqueArm, 500.0, 500.0 * kTorqueArm, 1005.0, 1005.0}));
  // A large torque is its own scale.
  EXPECT_EQ(errorScales({K::kShear, K::kTorque}, {10.0, -4000.0})[1], 4000.0);
}

// A torque near zero beside large shears (0.04 kNm beside 500 kN) whose value moves
// at round-off level from one dt to the next: relative to itself its error never
// drops (the old rule halved max_halvings times and failed); relative to its kind's
// scale it is negligible, and the shear's own h^2 error decides the step.
TEST(StepDoubling, ANearZeroTorqueDoesNotChaseRoundOff) {
  const double c = 50.0;
  const auto peaks = [&](double h) {
    const double wobble = 0.5 * std::sin(1.0 / h);  // not smooth in h: no asymptotic range
    return std::vector<double>{500.0 * (1 + c * h * h), 0.04 * (1 + wobble)};
  };
  StepDoublingOptions o;
  o.tolerance = 1e-4;
  o.initial_dt = 0.01;
  o.max_halvings = 8;
  EXPECT_FALSE(RunToTolerance(peaks, {"HxA", "MzA"}, o).converged);
  const auto r = RunToTolerance(peaks, {"HxA", "MzA"}, o, [](const std::vector<double>& q) {
    return errorScales({PeakKind::kShear, PeakKind::kTorque}, q);
  });
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.scales[1], r.peaks[0] * kTorqueArm);
  EXPECT_LE(r.estimated_error[1], 0.04 / 3.0 / 500.0);  // |dMz| <= 0.04 against 500 kNm
  // The same step as the shear alone needs.
  const auto alone = RunToTolerance([&](double h) { return std::vector<double>{peaks(h)[0]}; }, {"HxA"}, o);
  EXPECT_EQ(r.dt, alone.dt);
}

TEST(StepDoubling, RejectsBadOptions) {
  const auto peaks = [](double) { return std::vector<double>{1.0}; };
  StepDoublingOptions o;
  o.tolerance = 0.0;
  EXPECT_THROW(RunToTolerance(peaks, {"a"}, o), InputError);
  o = {};
  o.initial_dt = -1.0;
  EXPECT_THROW(RunToTolerance(peaks, {"a"}, o), InputError);
  o = {};
  EXPECT_THROW(RunToTolerance(peaks, {"a", "b"}, o), InputError);  // 1 value for 2 names
}

TEST(StepDoubling, MeetsTheToleranceOnTheExactPoundingSolution) {
  const testing::TwoOscillators scene;  // variant D
  const SparseMatrix &M = scene.M, &C = scene.C, &K = scene.K;
  const Vector& bN = scene.bN;
  const double gap = scene.gap, kc = scene.kc;
  const auto exact = scene.exact();
  const std::vector<double> ref = {exact.peak_force[0], exact.peak_abs_u(0), exact.peak_abs_u(1)};
  const auto solver = contact::makeLcpSolver("lemke");
  const auto peaks = [&](double dt) {
    contact::Interface iface("AB", 2);
    iface.AddPair("p", bN, gap, std::make_unique<materials::LinearElasticLaw>(kc));
    ContactCoupling coupling(iface, *solver);
    const SparseMatrix B = iface.B();
    // Houbolt with fixed steps: its own O(dt^2) error dominates the peaks, so they
    // converge regularly. (With event location the peak force of Newmark converges
    // erratically, ratios 2-15 per halving, because the peak is sampled at step
    // ends whose phase against the peak time changes: docs/benchmarks.md.)
    auto integ = integrators::makeIntegrator("houbolt");
    const integrators::SecondOrderSystem sys{&M, &C, &K};
    TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, scene.iota}}, B, &coupling, *integ,
                               {.dt = dt, .duration = 5.0, .step_control = StepControl::kAccept});
    struct Peaks final : Recorder {
      double N = 0, uA = 0, uB = 0;
      void Record(const StepSample& s) override {
        uA = std::max(uA, std::abs((*s.u)(0)));
        uB = std::max(uB, std::abs((*s.u)(1)));
        N = std::max(N, (*s.r)(0));
      }
    } rec;
    (void)analysis.Run(rec);
    return std::vector<double>{rec.N, rec.uA, rec.uB};
  };
  StepDoublingOptions o;
  o.tolerance = 1e-3;
  o.initial_dt = 4e-3;
  const auto r = RunToTolerance(peaks, {"N", "uA", "uB"}, o);
  ASSERT_TRUE(r.converged);
  double worst_true = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double true_err = std::abs(r.peaks[static_cast<std::size_t>(i)] - ref[static_cast<std::size_t>(i)]) /
                            ref[static_cast<std::size_t>(i)];
    EXPECT_LE(true_err, o.tolerance) << r.names[static_cast<std::size_t>(i)] << " at dt " << r.dt;
    worst_true = std::max(worst_true, true_err);
  }
  // The estimate tracks the true error within the factor the brief asks (2-3);
  // measured: estimate 4.18e-4 / true 4.53e-4 = 0.92 at dt = 2.5e-4 s (5 runs from 4 ms).
  const double ratio = r.max_estimated_error / worst_true;
  EXPECT_GT(ratio, 1.0 / 3.0) << "estimate " << r.max_estimated_error << " true " << worst_true << " dt " << r.dt;
  EXPECT_LT(ratio, 3.0) << "estimate " << r.max_estimated_error << " true " << worst_true << " dt " << r.dt;
}

}  // namespace step_doubling_test
}  // namespace abut
