// Newmark: options, the exact energy conservation of average acceleration on an
// undamped multi-DOF system, numerical damping with gamma > 1/2, and the
// Newmark recurrence written out by hand for one step.
#include "integrators/newmark.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lib/core/errors.hpp"
#include "tests/contracts/integrator_test_support.hpp"

namespace abut::integrators {
namespace newmark_test {

using namespace abut::integrators::testing;

TEST(Newmark, OptionsAndNames) {
  EXPECT_EQ(Newmark().name(), "newmark");
  EXPECT_EQ(Newmark(Newmark::Options::linearAcceleration()).name(), "newmark-linear");
  EXPECT_DOUBLE_EQ(Newmark::Options::linearAcceleration().beta, 1.0 / 6.0);
  EXPECT_THROW(Newmark(Newmark::Options{0.0, 0.5}), InputError);
  EXPECT_THROW(Newmark(Newmark::Options{0.25, 0.4}), InputError);
  EXPECT_THROW(Newmark(Newmark::Options{0.6, 0.5}), InputError);
}

// One step by hand on an SDOF (m = 2, c = 0.3, k = 50), u0 = 0.1, v0 = -0.2, f0 = 1, f1 = 1.5.
TEST(Newmark, OneStepByHand) {
  const OwnedSystem sys(Matrix::Constant(1, 1, 2.0), Matrix::Constant(1, 1, 0.3), Matrix::Constant(1, 1, 50.0));
  const double dt = 0.05, b = 0.25, g = 0.5, u0 = 0.1, v0 = -0.2;
  const double a0 = (1.0 - 0.3 * v0 - 50.0 * u0) / 2.0;
  // Solve m a1 + c v1 + k u1 = 1.5 with the Newmark kinematics in a1 directly.
  const double u_pred = u0 + dt * v0 + dt * dt * (0.5 - b) * a0, v_pred = v0 + dt * (1 - g) * a0;
  const double a1 = (1.5 - 0.3 * v_pred - 50.0 * u_pred) / (2.0 + 0.3 * g * dt + 50.0 * b * dt * dt);
  Newmark nm;
  nm.Start(sys.view(), 0.0, Vector::Constant(1, u0), Vector::Constant(1, v0), Vector::Constant(1, 1.0));
  const auto c = nm.coefficients(dt);
  const double u1 = nm.effectiveLoad(dt, Vector::Constant(1, 1.5))[0] / (c.a0 * 2.0 + c.a1 * 0.3 + 50.0);
  nm.Commit(dt, Vector::Constant(1, u1), Vector::Constant(1, 1.5));
  // Same algebra in another order: round-off of the largest term a0 u ~ 1600 * 0.1.
  EXPECT_NEAR(nm.state().u[0], u_pred + b * dt * dt * a1, 1e3 * kEps);
  EXPECT_NEAR(nm.state().v[0], v_pred + g * dt * a1, 1e3 * kEps / dt);
  EXPECT_NEAR(nm.state().a[0], a1, 1e3 * kEps / (dt * dt));
}

// One step by hand on 2 DOF, with a symmetric C (the integrator applies it as a dot
// product per column of C^T) and with a non-symmetric one (gyroscopic coupling
// +-g: it must be applied as C, not C^T, whose step differs by O(g dt)).
TEST(Newmark, OneStepByHandWithSymmetricAndNonSymmetricDamping) {
  Matrix m(2, 2), k(2, 2);
  m << 2.0, 0.0, 0.0, 1.0;
  k << 60.0, -20.0, -20.0, 40.0;
  const double dt = 0.05, b = 0.25, g = 0.5;
  Vector u0(2), v0(2), f0(2), f1(2);
  u0 << 0.1, -0.05;
  v0 << -0.2, 0.3;
  f0 << 1.0, 0.0;
  f1 << 1.5, -0.5;
  for (const double gyro : {0.0, 4.0}) {
    Matrix c(2, 2);
    c << 0.3, gyro, -gyro, 0.2;
    const OwnedSystem sys(m, c, k);
    const Vector a0 = m.ldlt().solve(f0 - c * v0 - k * u0);
    const Vector u_pred = u0 + dt * v0 + dt * dt * (0.5 - b) * a0, v_pred = v0 + dt * (1 - g) * a0;
    const Vector a1 = (m + g * dt * c + b * dt * dt * k).lu().solve(f1 - c * v_pred - k * u_pred);
    Newmark nm;
    nm.Start(sys.view(), 0.0, u0, v0, f0);
    const auto co = nm.coefficients(dt);
    const Matrix khat = co.a0 * m + co.a1 * c + k;
    nm.Commit(dt, khat.lu().solve(nm.effectiveLoad(dt, f1)), f1);
    const Vector u1 = u_pred + b * dt * dt * a1;
    EXPECT_LE((nm.state().u - u1).lpNorm<Eigen::Infinity>(), 1e3 * kEps) << "gyro " << gyro;
    EXPECT_LE((nm.state().a - a1).lpNorm<Eigen::Infinity>(), 1e3 * kEps / (dt * dt)) << "gyro " << gyro;
    if (gyro > 0.0) {  // the transposed C gives another step: the check above can fail
      const Matrix ct = c.transpose();
      const Vector a0t = m.ldlt().solve(f0 - ct * v0 - k * u0);
      const Vector ut = u0 + dt * v0 + dt * dt * (0.5 - b) * a0t;
      const Vector at = (m + g * dt * ct + b * dt * dt * k).lu().solve(f1 - ct * (v0 + dt * (1 - g) * a0t) - k * ut);
      EXPECT_GT((ut + b * dt * dt * at - u1).lpNorm<Eigen::Infinity>(), 1e-5);
    }
  }
}

// Average acceleration conserves E = v'Mv/2 + u'Ku/2 of an undamped linear system
// exactly; here 3 DOF, dt/T_min = 5, 1e5 steps: the drift is round-off only,
// <= n_steps * eps times a small constant.
TEST(Newmark, AverageAccelerationConservesEnergyOnAThreeDofSystem) {
  Matrix m = Matrix::Zero(3, 3), k(3, 3);
  m.diagonal() << 1.0, 2.0, 1.5;
  k << 400.0, -200.0, 0.0, -200.0, 300.0, -100.0, 0.0, -100.0, 100.0;
  const OwnedSystem sys(m, Matrix::Zero(3, 3), k);
  Newmark nm;
  Vector u0(3), v0(3);
  u0 << 0.01, -0.02, 0.03;
  v0 << 0.1, 0.0, -0.1;
  nm.Start(sys.view(), 0.0, u0, v0, Vector::Zero(3));
  auto energy = [&] { return 0.5 * nm.state().v.dot(m * nm.state().v) + 0.5 * nm.state().u.dot(k * nm.state().u); };
  const double e0 = energy(), dt = 1.0;  // T_min ~ 0.2 s
  const auto c = nm.coefficients(dt);
  const Eigen::LDLT<Matrix> khat(c.a0 * m + k);
  const int n_steps = kLongRun;  // 1e5 (1e4 under sanitizers)
  double drift = 0.0;
  for (int n = 0; n < n_steps; ++n) {
    nm.Commit(dt, khat.solve(nm.effectiveLoad(dt, Vector::Zero(3))), Vector::Zero(3));
    drift = std::max(drift, std::abs(energy() - e0) / e0);
  }
  EXPECT_LE(drift, 10.0 * n_steps * kEps);
}

// gamma > 1/2 damps: the amplitude of free vibration decreases.
TEST(Newmark, GammaAboveOneHalfDamps) {
  const OwnedSystem sys = sdof(2 * std::numbers::pi, 0.0);
  Newmark nm(Newmark::Options{0.3025, 0.6});
  const Trajectory tr = integrate(nm, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1),
                                  Vector::Zero(1), std::vector<double>(200, 0.1));
  EXPECT_LT(std::abs(tr.u.back()[0]) + std::abs(tr.v.back()[0]) / (2 * std::numbers::pi), 0.9);
}

}  // namespace newmark_test
}  // namespace abut::integrators
