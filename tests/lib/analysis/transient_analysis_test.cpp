#include "lib/analysis/transient_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "lib/recorders/history_recorder.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace transient_analysis_test {

using testing::paperGroundAcc;

// The two oscillators (tests/support/two_oscillators.hpp, variant D damping),
// without contact: each an SDOF with a closed-form response.
struct Oscillators : testing::TwoOscillators {
  SparseMatrix B = SparseMatrix(2, 0);
};

// Max over the grid of |u_numerical - u_exact|.
double maxError(const std::string& integrator, double dt) {
  const Oscillators o;
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, Vector::Ones(2)}}, o.B, nullptr,
                             *integ, {.dt = dt, .duration = 2.0});
  Vector row(2);
  row << 1.0, 0.0;
  HistoryRecorder history({ResponseQuantity::linear("uA", "m", row)}, 0.0);
  (void)analysis.Run(history);
  const auto exact = ExactPoundingSolver::decayingSine(o.Md, o.Cd, o.Kd, Vector::Ones(2), {})
                         .statesAt(history.times(), ExactPoundingOptions{.duration = 2.0});
  double err = 0.0;
  for (std::size_t k = 0; k < exact.size(); ++k) err = std::max(err, std::abs(history.value(k, 0) - exact[k](0)));
  return err;
}

class SecondOrderConvergence : public ::testing::TestWithParam<std::string> {};

TEST_P(SecondOrderConvergence, AgainstTheClosedFormResponse) {
  // dt/T_A from 0.032 down to 0.002 (four halvings): asymptotic range of a
  // second-order scheme, so log2 of successive error ratios -> 2.
  std::vector<double> errors;
  for (double dt = 0.01; dt > 0.0006; dt /= 2) errors.push_back(maxError(GetParam(), dt));
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 1.8) << GetParam() << " halving " << k;
    EXPECT_LT(order, 2.3) << GetParam() << " halving " << k;
  }
  // Peak |uA| is ~8 mm; at dt = 0.625 ms the error is far below 0.1 % of it.
  EXPECT_LT(errors.back(), 1e-3 * 8e-3);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SecondOrderConvergence,
                         ::testing::Values("houbolt", "newmark", "generalized-alpha"));

TEST(TransientAnalysis, EnvelopeSeesPeakAndTime) {
  const Oscillators o;
  auto integ = integrators::makeIntegrator("newmark");
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  TransientAnalysis analysis(sys, {{0, 2, "AB"}}, {{paperGroundAcc, Vector::Ones(2)}}, o.B, nullptr, *integ,
                             {.dt = 0.0005, .duration = 5.0});
  Vector row(2);
  row << 0.0, 1.0;
  EnvelopeRecorder env({ResponseQuantity::linear("uB", "m", row)});
  const auto stats = analysis.Run(env);
  EXPECT_EQ(stats.steps, 10000);
  EXPECT_EQ(stats.factorizations, 1);  // constant dt: one factorization
  const auto exact = ExactPoundingSolver::decayingSine(o.Md, o.Cd, o.Kd, Vector::Ones(2), {}).Solve({});
  // Newmark's error at dt/T = 0.0011 is ~(omega dt)^2/12 ~ 4e-5 relative: allow 1e-3.
  EXPECT_NEAR(env["uB"].peak, exact.peak_abs_u(1), 1e-3 * exact.peak_abs_u(1));
  EXPECT_NEAR(env["uB"].time, exact.peak_abs_u_time(1), 2 * 0.0005);
}

// A step that does not divide the duration exactly leaves a remainder; one far
// shorter than dt joins the last step instead of becoming a degenerate step
// (Houbolt's cubic cannot take nearly coincident times).
TEST(TransientAnalysis, TinyRemainderJoinsTheLastStep) {
  const Oscillators o;
  struct LastTime final : Recorder {
    double t = 0.0;
    void Record(const StepSample& s) override { t = s.t; }
  } last;
  for (double dt : {0.000999999999, 0.001000000001, 0.0015}) {
    auto integ = integrators::makeIntegrator("houbolt");
    const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
    TransientAnalysis analysis(sys, {{0, 2, "AB"}}, {{paperGroundAcc, Vector::Ones(2)}}, o.B, nullptr, *integ,
                               {.dt = dt, .duration = 0.05});
    const auto stats = analysis.Run(last);
    EXPECT_DOUBLE_EQ(last.t, 0.05) << dt;
    EXPECT_EQ(stats.steps, dt == 0.0015 ? 34 : 50) << dt;
  }
}

TEST(TransientAnalysis, RejectsBadOptions) {
  const Oscillators o;
  auto integ = integrators::makeIntegrator("houbolt");
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  EXPECT_THROW(TransientAnalysis(sys, {}, {}, o.B, nullptr, *integ, {.dt = -1.0}), InputError);
  EXPECT_THROW(TransientAnalysis(sys, {}, {{paperGroundAcc, Vector::Ones(3)}}, o.B, nullptr, *integ, {}), InputError);
}

TEST(TransientAnalysis, RefusesMoreStepsThanTheLimitBeforeStarting) {
  // dt = 1e-300 once gave 0 steps (duration/dt overflowed lround) and all peaks 0.
  const Oscillators o;
  auto integ = integrators::makeIntegrator("houbolt");
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  const GroundInput g{paperGroundAcc, Vector::Ones(2)};
  for (const TransientOptions& bad : {TransientOptions{.dt = 1e-300, .duration = 5.0},
                                      TransientOptions{.dt = 1e-3, .duration = 1e19},
                                      TransientOptions{.dt = 1e-3, .duration = 0.05, .max_steps = 49}}) {
    try {
      TransientAnalysis(sys, {{0, 2, "AB"}}, {g}, o.B, nullptr, *integ, bad);
      ADD_FAILURE() << bad.dt << " " << bad.duration;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("max_steps"), std::string::npos) << e.what();
    }
  }
  // Exactly at the limit: 50 steps of 1 ms.
  TransientAnalysis at_limit(sys, {{0, 2, "AB"}}, {g}, o.B, nullptr, *integ, {.dt = 1e-3, .duration = 0.05, .max_steps = 50});
  RecorderList none;
  EXPECT_EQ(at_limit.Run(none).steps, 50);
}

TEST(TransientAnalysis, DivergenceIsReportedWithTime) {
  // A negative stiffness makes K_hat indefinite only for large dt; with small dt
  // the step is stable in K_hat but the response grows exponentially.
  Oscillators o;
  o.Kd.diagonal() << -40000.0, 60000.0;
  o.K = o.Kd.sparseView();
  auto integ = integrators::makeIntegrator("newmark");
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, Vector::Ones(2)}}, o.B, nullptr,
                             *integ, {.dt = 0.001, .duration = 5.0, .divergence_limit = 1.0});
  EnvelopeRecorder env({});
  EXPECT_THROW((void)analysis.Run(env), DivergenceError);
}

}  // namespace transient_analysis_test
}  // namespace abut
