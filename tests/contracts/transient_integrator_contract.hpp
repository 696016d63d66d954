#pragma once
// The contract every integrators::TransientIntegrator
// (integrators/transient_integrator.hpp) passes, as a typed, parameterised
// GoogleTest suite that a user's own scheme can instantiate. What differs between
// schemes is stated as traits, never by name:
//
//   struct MySchemeCase {
//     static std::unique_ptr<abut::integrators::TransientIntegrator> make() { return std::make_unique<MyScheme>(); }
//     static constexpr int kOrder = 2;                 // order of accuracy
//     static constexpr bool kDissipative = true;       // spectral radius < 1 at large dt/T
//     static constexpr double kStabilityLimit = abut::contracts::kUnconditionallyStable;  // else the largest stable dt/T
//     static constexpr int kStartupSteps = 0;          // steps before the regular formula (Houbolt: 2)
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, TransientIntegratorContract, ::testing::Types<MySchemeCase>);
//
// (in namespace abut::contracts). The contract: the NVI input checks; the
// consistent start; coefficients that depend only on the step once started;
// velocityAt() predicting the committed velocity; the unknown force f_x entering
// like a known load; convergence at the stated order on an undamped free vibration
// (the observed order from 3 step sizes) and on a forced damped response with a
// closed form; the spectral radius (= 1 for a non-dissipative scheme, < 1 for a
// dissipative one at large dt/T, > 1 past the stability limit) and long runs
// that stay bounded (or blow up past the limit); a restart through history()
// and SetHistory() that continues the same trajectory; a 3-DOF rigid-slab storey
// against its exact modal solution. The trait-dependent checks are predicates
// (::testing::AssertionResult), so a test can show that a scheme claiming the
// wrong traits fails them (tests/integrators/transient_integrator_test.cpp).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include "integrators/accuracy.hpp"
#include "integrators/transient_integrator.hpp"
#include "lib/core/errors.hpp"
#include "tests/contracts/integrator_test_support.hpp"

namespace abut::contracts {

inline constexpr double kUnconditionallyStable = std::numeric_limits<double>::infinity();

namespace integrator {

using integrators::EffectiveCoefficients;
using integrators::TransientIntegrator;
using Maker = std::function<std::unique_ptr<TransientIntegrator>()>;
using namespace abut::integrators::testing;
constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// max_n |u_n - cos(2 pi t_n)| of the undamped free vibration T = 1 s, u0 = 1,
// v0 = 0, over two periods, with dt = T / steps_per_period.
inline double freeVibrationError(const Maker& make, int steps_per_period) {
  const OwnedSystem sys = sdof(2.0 * kPi, 0.0);
  auto integ = make();
  const Trajectory tr = integrate(*integ, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1),
                                  Vector::Zero(1), uniformSteps(1.0 / steps_per_period, 2.0));
  double e = 0.0;
  for (std::size_t n = 0; n < tr.t.size(); ++n) e = std::max(e, std::abs(tr.u[n][0] - std::cos(2.0 * kPi * tr.t[n])));
  return e;
}

// The observed order log2(e(dt) / e(dt/2)) on the free vibration at dt/T = 1/40,
// 1/80, 1/160 lies within 0.1 of `order` ((omega dt)^2 <= 0.025: the built-in
// schemes give 1.995-1.999, Houbolt, with the largest error constant, 1.94 on the
// coarsest pair).
inline ::testing::AssertionResult convergesAtOrder(const Maker& make, int order) {
  const double e[3] = {freeVibrationError(make, 40), freeVibrationError(make, 80), freeVibrationError(make, 160)};
  const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
  std::printf("[contract] free-vibration errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", e[0], e[1], e[2], p1, p2);
  if (std::abs(p1 - order) > 0.1 || std::abs(p2 - order) > 0.1)
    return ::testing::AssertionFailure() << "observed orders " << p1 << ", " << p2 << ", stated " << order;
  return ::testing::AssertionSuccess();
}

// The spectral radius of the amplification matrix (integrators/accuracy.hpp):
// inside the stability limit at most 1 (exactly 1, to round-off, without
// numerical dissipation); at dt/T = 10 and 100 below 1 - 1e-3 for a dissipative
// scheme; just past a finite limit above 1.
inline ::testing::AssertionResult spectralRadiusAsStated(const Maker& make, bool dissipative, double stability_limit) {
  const double inside = std::isfinite(stability_limit) ? 0.9 * stability_limit : 100.0;
  for (double ratio : {0.01, 0.1, 0.5 * std::min(1.0, inside), inside}) {
    const double rho = integrators::analyzeAccuracy(make, ratio).spectral_radius;
    if (rho > 1.0 + 1e-12) return ::testing::AssertionFailure() << "rho = " << rho << " > 1 at dt/T = " << ratio;
    if (!dissipative && rho < 1.0 - 1e-12)
      return ::testing::AssertionFailure() << "rho = " << rho << " < 1 at dt/T = " << ratio << " (stated non-dissipative)";
  }
  if (dissipative) {
    for (double ratio : {10.0, 100.0}) {
      if (ratio > inside) continue;
      const double rho = integrators::analyzeAccuracy(make, ratio).spectral_radius;
      if (!(rho < 1.0 - 1e-3))
        return ::testing::AssertionFailure() << "rho = " << rho << " at dt/T = " << ratio << " (stated dissipative)";
    }
  }
  if (std::isfinite(stability_limit)) {
    const double rho = integrators::analyzeAccuracy(make, 1.1 * stability_limit).spectral_radius;
    if (!(rho > 1.0)) return ::testing::AssertionFailure() << "rho = " << rho << " past the stated stability limit";
  }
  return ::testing::AssertionSuccess();
}

// Runs `steps` free-vibration steps of dt from the current state (zero load).
inline std::vector<Vector> freeSteps(TransientIntegrator& integ, const OwnedSystem& sys, double dt, int steps) {
  std::vector<Vector> u;
  const Vector z = Vector::Zero(sys.size());
  const Matrix M(sys.M), C(sys.C), K(sys.K);
  for (int n = 0; n < steps; ++n) {
    const EffectiveCoefficients c = integ.coefficients(dt);
    const Vector un = Eigen::LDLT<Matrix>(c.a0 * M + c.a1 * C + K).solve(integ.effectiveLoad(dt, z));
    integ.Commit(dt, un, z);
    u.push_back(un);
  }
  return u;
}

// A run stopped after the start-up plus 3 steps, its history() put into a new
// integrator started at that time (SetHistory), continues the same trajectory:
// displacements within 1e-12 of the peak (the restored step times differ from
// the accumulated ones by round-off), velocities too from the first step on.
inline ::testing::AssertionResult restartContinuesTheTrajectory(const Maker& make, int startup_steps) {
  Matrix m(2, 2), c(2, 2), k(2, 2);
  m << 2.0, 0.0, 0.0, 1.0;
  c << 0.3, -0.1, -0.1, 0.2;
  k << 300.0, -100.0, -100.0, 100.0;
  const OwnedSystem sys(m, c, k);
  const double dt = 0.013;
  auto a = make();
  a->Start(sys.view(), 0.0, (Vector(2) << 0.1, -0.05).finished(), (Vector(2) << 0.0, 0.4).finished(), Vector::Zero(2));
  (void)freeSteps(*a, sys, dt, startup_steps + 3);
  const Matrix h = a->history();
  auto b = make();
  b->Start(sys.view(), a->state().t, a->state().u, a->state().v, Vector::Zero(2));
  b->SetHistory(h, dt);
  if (b->history().cols() != h.cols()) return ::testing::AssertionFailure() << "history size changed";
  const auto ua = freeSteps(*a, sys, dt, 50), ub = freeSteps(*b, sys, dt, 50);
  const double scale = 0.1;  // the initial amplitude
  for (std::size_t n = 0; n < ua.size(); ++n)
    if ((ua[n] - ub[n]).lpNorm<Eigen::Infinity>() > 1e-12 * scale)
      return ::testing::AssertionFailure() << "step " << n << " after the restart: u differs by "
                                           << (ua[n] - ub[n]).lpNorm<Eigen::Infinity>();
  if ((a->state().v - b->state().v).lpNorm<Eigen::Infinity>() > 1e-10 * scale)
    return ::testing::AssertionFailure() << "v differs after the restart by " << (a->state().v - b->state().v).lpNorm<Eigen::Infinity>();
  if (std::abs(a->state().t - b->state().t) > 100 * kEps * a->state().t)
    return ::testing::AssertionFailure() << "t differs: " << a->state().t << " / " << b->state().t;
  return ::testing::AssertionSuccess();
}

// Undamped free vibration, u0 = 1, v0 = 0, `steps` steps at dt/T = 1, 10, 100 (T =
// 1 s): bounded (|u| <= 3: Houbolt's start-up may overshoot once), the energy
// conserved to round-off without dissipation, decayed below 1e-3 with it; past a
// finite stability limit the run must blow up.
inline ::testing::AssertionResult longRunsAsStated(const Maker& make, bool dissipative, double stability_limit,
                                                   int steps) {
  const double omega = 2.0 * kPi;
  const OwnedSystem sys = sdof(omega, 0.0);
  for (double ratio : {1.0, 10.0, 100.0}) {
    auto integ = make();
    integ->Start(sys.view(), 0.0, Vector::Ones(1), Vector::Zero(1), Vector::Zero(1));
    const Vector z1 = Vector::Zero(1);
    double peak = 0.0, e0 = 0.5 * omega * omega, e_drift = 0.0;
    bool blew_up = false;
    for (int n = 0; n < steps; ++n) {
      const EffectiveCoefficients cn = integ->coefficients(ratio);
      const Vector u = integ->effectiveLoad(ratio, z1) / (cn.a0 + omega * omega);
      if (!u.allFinite() || std::abs(u[0]) > 1e6) {
        blew_up = true;
        break;
      }
      integ->Commit(ratio, u, z1);
      peak = std::max(peak, std::abs(u[0]));
      const auto& s = integ->state();
      e_drift = std::max(e_drift, std::abs(0.5 * s.v[0] * s.v[0] + 0.5 * omega * omega * s.u[0] * s.u[0] - e0) / e0);
    }
    if (ratio > stability_limit) {
      if (!blew_up) return ::testing::AssertionFailure() << "dt/T = " << ratio << " past the stability limit stayed bounded";
      continue;
    }
    if (blew_up) return ::testing::AssertionFailure() << "blew up at dt/T = " << ratio;
    if (peak > 3.0) return ::testing::AssertionFailure() << "peak " << peak << " at dt/T = " << ratio;
    if (dissipative && !(std::abs(integ->state().u[0]) < 1e-3))
      return ::testing::AssertionFailure() << "|u| = " << std::abs(integ->state().u[0]) << " after " << steps
                                           << " steps at dt/T = " << ratio << " (stated dissipative)";
    // Without dissipation the energy is conserved in exact arithmetic: a
    // round-off random walk, bounded by steps * eps times a small constant.
    if (!dissipative && e_drift > 10.0 * steps * kEps)
      return ::testing::AssertionFailure() << "energy drift " << e_drift << " at dt/T = " << ratio << " (stated non-dissipative)";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace integrator

template <class Case>
class TransientIntegratorContract : public ::testing::Test {
 protected:
  static std::unique_ptr<integrators::TransientIntegrator> make() { return Case::make(); }
  static integrator::Maker maker() { return [] { return Case::make(); }; }
};

TYPED_TEST_SUITE_P(TransientIntegratorContract);

TYPED_TEST_P(TransientIntegratorContract, RejectsUseBeforeStartAndBadInput) {
  using namespace integrator;
  auto integ = this->make();
  EXPECT_THROW((void)integ->coefficients(0.01), InputError);
  EXPECT_THROW((void)integ->effectiveLoad(0.01, Vector::Zero(1)), InputError);
  EXPECT_THROW(integ->Commit(0.01, Vector::Zero(1), Vector::Zero(1)), InputError);
  const OwnedSystem sys = sdof(2.0 * kPi, 0.05);
  const Vector z1 = Vector::Zero(1);
  EXPECT_THROW(integ->Start(sys.view(), 0.0, Vector::Zero(2), z1, z1), InputError);
  EXPECT_THROW(integ->Start(integrators::SecondOrderSystem{}, 0.0, z1, z1, z1), InputError);
  integ->Start(sys.view(), 0.0, z1, z1, z1);
  for (double bad : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW((void)integ->coefficients(bad), InputError) << bad;
    EXPECT_THROW((void)integ->effectiveLoad(bad, z1), InputError) << bad;
  }
  EXPECT_THROW((void)integ->effectiveLoad(0.01, Vector::Zero(3)), InputError);
  try {
    (void)integ->effectiveLoad(-1.0, z1);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(integ->Commit(0.01, Vector::Constant(1, std::numeric_limits<double>::quiet_NaN()), z1),
               DivergenceError);
  EXPECT_THROW(integ->SetHistory(Matrix::Zero(1, integ->historySize() + 1), 0.01), InputError);
}

TYPED_TEST_P(TransientIntegratorContract, StartsWithTheConsistentAcceleration) {
  Matrix m(2, 2), c(2, 2), k(2, 2);
  m << 2.0, 0.0, 0.0, 1.0;
  c << 0.3, -0.1, -0.1, 0.2;
  k << 30.0, -10.0, -10.0, 10.0;
  const integrators::testing::OwnedSystem sys(m, c, k);
  Vector u0(2), v0(2), f0(2);
  u0 << 0.1, -0.2;
  v0 << 0.5, 0.25;
  f0 << 1.0, 3.0;
  auto integ = this->make();
  integ->Start(sys.view(), 1.5, u0, v0, f0);
  const Vector a_exact = m.ldlt().solve(f0 - c * v0 - k * u0);
  // Residual of a 2x2 solve: a few ulps of the largest term |k u0| ~ 5.
  EXPECT_LE((integ->state().a - a_exact).norm(), 16 * integrator::kEps * 5.0);
  EXPECT_EQ(integ->state().t, 1.5);
}

// Equal coefficients for an equal step: the analysis' factorisation cache relies on it.
TYPED_TEST_P(TransientIntegratorContract, CoefficientsDependOnlyOnTheStepOnceStarted) {
  using namespace integrator;
  const OwnedSystem sys = sdof(2.0 * kPi, 0.05);
  auto integ = this->make();
  const Vector z1 = Vector::Zero(1);
  (void)integrate(*integ, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1), z1,
                  uniformSteps(0.01, 0.01 * (TypeParam::kStartupSteps + 3)));
  EXPECT_EQ(integ->coefficients(0.01), integ->coefficients(0.01));
  EXPECT_NE(integ->coefficients(0.01), integ->coefficients(0.02));
}

// velocityAt(dt, u) predicts the velocity Commit(dt, u, .) produces, and is
// affine in u with the slope a1 of K_hat (the rate map of contact damping).
TYPED_TEST_P(TransientIntegratorContract, VelocityAtPredictsTheCommittedVelocity) {
  using namespace integrator;
  const OwnedSystem sys = sdof(2.0 * kPi / 0.3, 0.05);
  const DecayingSine g;
  auto integ = this->make();
  integ->Start(sys.view(), 0.0, Vector::Zero(1), Vector::Zero(1), Vector::Constant(1, -g.acceleration(0.0)));
  for (int n = 0; n < TypeParam::kStartupSteps + 3; ++n) {  // through the start-up and regular steps
    const double dt = 0.01 * (1.0 + 0.3 * n);
    const EffectiveCoefficients c = integ->coefficients(dt);
    const Vector f = Vector::Constant(1, -g.acceleration(integ->state().t + dt));
    const double k_hat = c.a0 * sys.M.coeff(0, 0) + c.a1 * sys.C.coeff(0, 0) + sys.K.coeff(0, 0);
    const Vector u = integ->effectiveLoad(dt, f) / k_hat;
    const Vector v0 = integ->velocityAt(dt, Vector::Zero(1));
    const Vector v = integ->velocityAt(dt, u);
    // Affine with slope a1: exact up to round-off of the terms (~ a1 |u|).
    EXPECT_NEAR(v[0], v0[0] + c.a1 * u[0], 64 * kEps * (std::abs(v0[0]) + c.a1 * std::abs(u[0])));
    integ->Commit(dt, u, f);
    EXPECT_NEAR(integ->state().v[0], v[0], 64 * kEps * (std::abs(v[0]) + c.a1 * std::abs(u[0])));
  }
}

// The unknown force f_x enters K_hat u = F_hat(f) + f_x with factor 1 and Commit
// receives the total load: splitting a load into a "known" part (here zero) and
// f_x must give the same trajectory as passing it all as known.
TYPED_TEST_P(TransientIntegratorContract, UnknownForceEntersLikeAKnownLoad) {
  using namespace integrator;
  const OwnedSystem sys = sdof(2.0 * kPi / 0.3, 0.05);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  const auto steps = uniformSteps(0.01, 1.0);
  auto a = this->make();
  const Trajectory ref = integrate(*a, sys, f, Vector::Zero(1), Vector::Zero(1), steps);
  auto b = this->make();
  b->Start(sys.view(), 0.0, Vector::Zero(1), Vector::Zero(1), f(0.0));
  double worst = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const double dt = steps[n];
    const EffectiveCoefficients c = b->coefficients(dt);
    const double k_hat = c.a0 * sys.M.coeff(0, 0) + c.a1 * sys.C.coeff(0, 0) + sys.K.coeff(0, 0);
    const Vector f_x = f(b->state().t + dt);
    const Vector u = (b->effectiveLoad(dt, Vector::Zero(1)) + f_x) / k_hat;
    b->Commit(dt, u, f_x);
    worst = std::max(worst, std::abs(u[0] - ref.u[n + 1][0]));
    scale = std::max(scale, std::abs(ref.u[n + 1][0]));
  }
  // Same arithmetic up to the order of additions: round-off only (100 steps, each
  // a few ulps of the largest term, which is ~ a0 |u| ~ 1e4 |u| for dt = 0.01).
  EXPECT_LE(worst, 1e4 * 100 * kEps * scale);
}

TYPED_TEST_P(TransientIntegratorContract, FreeVibrationConvergesAtTheStatedOrder) {
  EXPECT_TRUE(integrator::convergesAtOrder(this->maker(), TypeParam::kOrder));
}

// SDOF T = 0.25 s, zeta = 5 %, under the paper's ground motion, from rest; the
// error is the maximum over all steps of |u_n - u(t_n)| relative to max |u|.
// An order-p scheme has e = C dt^p (1 + O((omega dt)^2)); at the coarsest
// dt/T = 0.02, (omega dt)^2 = 0.016, so the log2 ratios lie within a few hundredths
// of p plus the oscillation of the max-norm location: p -+ 0.1.
TYPED_TEST_P(TransientIntegratorContract, ForcedResponseConvergesAtTheStatedOrder) {
  using namespace integrator;
  const double T = 0.25, omega = 2.0 * kPi / T, zeta = 0.05;
  const OwnedSystem sys = sdof(omega, zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  std::vector<double> errors;
  for (int k = 0; k <= 4; ++k) {
    const double dt = 0.005 / std::pow(2.0, k);
    auto integ = this->make();
    const Trajectory tr = integrate(*integ, sys, f, Vector::Zero(1), Vector::Zero(1), uniformSteps(dt, 2.0));
    double e = 0.0, scale = 0.0;
    for (std::size_t n = 0; n < tr.t.size(); ++n) {
      const double exact = exactResponse(g, omega, zeta, 1.0, tr.t[n]).first;
      e = std::max(e, std::abs(tr.u[n][0] - exact));
      scale = std::max(scale, std::abs(exact));
    }
    errors.push_back(e / scale);
  }
  const auto p = orders(errors);
  std::printf("[contract] decaying-sine SDOF rel. errors:");
  for (double e : errors) std::printf(" %.3e", e);
  std::printf("  orders:");
  for (double q : p) std::printf(" %.3f", q);
  std::printf("\n");
  for (double q : p) EXPECT_NEAR(q, TypeParam::kOrder, 0.1);
}

TYPED_TEST_P(TransientIntegratorContract, SpectralRadiusAsStated) {
  EXPECT_TRUE(integrator::spectralRadiusAsStated(this->maker(), TypeParam::kDissipative, TypeParam::kStabilityLimit));
}

TYPED_TEST_P(TransientIntegratorContract, LongRunsAsStated) {
  EXPECT_TRUE(integrator::longRunsAsStated(this->maker(), TypeParam::kDissipative, TypeParam::kStabilityLimit,
                                           integrators::testing::kLongRun));
}

TYPED_TEST_P(TransientIntegratorContract, RestartThroughTheHistoryContinuesTheTrajectory) {
  EXPECT_TRUE(integrator::restartContinuesTheTrajectory(this->maker(), TypeParam::kStartupSteps));
}

// One-storey rigid-slab building (ux, uy, rz at the mass centre) on four columns
// with different stiffnesses (eccentric: lateral-torsional coupling), Rayleigh
// damping, the paper's excitation along x. Exact: modal superposition of the
// closed-form SDOF responses. Both the error and its order over three halvings.
TYPED_TEST_P(TransientIntegratorContract, RigidSlabStoreyAgreesWithTheExactModalSolution) {
  using namespace integrator;
  const double m = 60.0, a = 6.0, b = 4.0;          // t, m
  const double J = m * (a * a + b * b) / 12.0;       // t m^2
  const double kc[4] = {9000.0, 9000.0, 27000.0, 18000.0};  // kN/m per column, both directions
  const double xc[4] = {-a / 2, a / 2, a / 2, -a / 2}, yc[4] = {-b / 2, -b / 2, b / 2, b / 2};
  Matrix K = Matrix::Zero(3, 3), M = Matrix::Zero(3, 3);
  M.diagonal() << m, m, J;
  for (int i = 0; i < 4; ++i) {
    Vec3 gx(1.0, 0.0, -yc[i]), gy(0.0, 1.0, xc[i]);
    K += kc[i] * (gx * gx.transpose() + gy * gy.transpose());
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> modes(K, M);
  const Vector w = modes.eigenvalues().cwiseSqrt();
  const Matrix Phi = modes.eigenvectors();  // M-orthonormal
  // Rayleigh damping with 5 % in modes 1 and 3.
  const double z = 0.05, alpha = 2 * z * w[0] * w[2] / (w[0] + w[2]), beta = 2 * z / (w[0] + w[2]);
  const Matrix C = alpha * M + beta * K;
  const OwnedSystem sys(M, C, K);
  const DecayingSine g;
  const Vector influence = Vector::Unit(3, 0);
  const Load f = [&](double t) { return Vector(-M * influence * g.acceleration(t)); };
  auto exact = [&](double t) {
    Vector u = Vector::Zero(3);
    for (int i = 0; i < 3; ++i) {
      const double gamma = Phi.col(i).dot(M * influence);
      const double zi = alpha / (2 * w[i]) + beta * w[i] / 2;
      u += Phi.col(i) * exactResponse(g, w[i], zi, gamma, t).first;
    }
    return u;
  };
  const double T1 = 2 * kPi / w[0];
  std::vector<double> errors;
  for (int k = 0; k <= 3; ++k) {
    const double dt = T1 / 20.0 / std::pow(2.0, k);
    auto integ = this->make();
    const Trajectory tr = integrate(*integ, sys, f, Vector::Zero(3), Vector::Zero(3), uniformSteps(dt, 1.5));
    double e = 0.0, scale = 0.0;
    for (std::size_t n = 0; n < tr.t.size(); ++n) {
      const Vector ex = exact(tr.t[n]);
      e = std::max(e, (tr.u[n] - ex).lpNorm<Eigen::Infinity>());
      scale = std::max(scale, ex.lpNorm<Eigen::Infinity>());
    }
    errors.push_back(e / scale);
  }
  const auto p = orders(errors);
  std::printf("[contract] rigid-slab storey (T1 = %.4f s) rel. errors:", T1);
  for (double e : errors) std::printf(" %.3e", e);
  std::printf("  orders:");
  for (double q : p) std::printf(" %.3f", q);
  std::printf("\n");
  // Engineering agreement on the finest grid (dt = T1/160): 0.5 % of the peak. The
  // error is the phase error of the ~7 cycles in 1.5 s, ~ 2 pi * 7 * PE with
  // PE(dt/T = 1/160) ~ 1.3e-4 for average acceleration (atan formula) and a few
  // times that for Houbolt, whose numerical damping adds an amplitude error.
  EXPECT_LE(errors.back(), 5e-3);
  // The highest mode has omega dt ~ 2x the first one: coarse grids are pre-asymptotic,
  // so only the last two ratios are held to the order -+ 0.2.
  for (std::size_t i = p.size() - 2; i < p.size(); ++i) EXPECT_NEAR(p[i], TypeParam::kOrder, 0.2);
}

REGISTER_TYPED_TEST_SUITE_P(TransientIntegratorContract, RejectsUseBeforeStartAndBadInput,
                            StartsWithTheConsistentAcceleration, CoefficientsDependOnlyOnTheStepOnceStarted,
                            VelocityAtPredictsTheCommittedVelocity, UnknownForceEntersLikeAKnownLoad,
                            FreeVibrationConvergesAtTheStatedOrder, ForcedResponseConvergesAtTheStatedOrder,
                            SpectralRadiusAsStated, LongRunsAsStated, RestartThroughTheHistoryContinuesTheTrajectory,
                            RigidSlabStoreyAgreesWithTheExactModalSolution);

}  // namespace abut::contracts
