// Contract tests every TransientIntegrator of the factory must pass: the NVI input
// checks, the consistent start, second-order convergence on a closed-form forced
// response, unconditional stability, the treatment of the unknown force f_x, and a
// 3-DOF rigid-slab storey against its exact modal solution.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "tests/integrators/integrator_test_support.hpp"

namespace abut::integrators {
namespace {

using namespace abut::integrators::testing;
constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

class Contract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<TransientIntegrator> make() const { return makeIntegrator(GetParam()); }
};

TEST_P(Contract, RejectsUseBeforeStartAndBadInput) {
  auto integ = make();
  EXPECT_THROW((void)integ->Coefficients(0.01), InputError);
  EXPECT_THROW((void)integ->EffectiveLoad(0.01, Vector::Zero(1)), InputError);
  EXPECT_THROW(integ->Commit(0.01, Vector::Zero(1), Vector::Zero(1)), InputError);
  const OwnedSystem sys = sdof(2.0 * kPi, 0.05);
  const Vector z1 = Vector::Zero(1);
  EXPECT_THROW(integ->Start(sys.view(), 0.0, Vector::Zero(2), z1, z1), InputError);
  EXPECT_THROW(integ->Start(SecondOrderSystem{}, 0.0, z1, z1, z1), InputError);
  integ->Start(sys.view(), 0.0, z1, z1, z1);
  for (double bad : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW((void)integ->Coefficients(bad), InputError) << bad;
    EXPECT_THROW((void)integ->EffectiveLoad(bad, z1), InputError) << bad;
  }
  EXPECT_THROW((void)integ->EffectiveLoad(0.01, Vector::Zero(3)), InputError);
  try {
    (void)integ->EffectiveLoad(-1.0, z1);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(integ->Commit(0.01, Vector::Constant(1, std::numeric_limits<double>::quiet_NaN()), z1),
               DivergenceError);
  EXPECT_THROW(integ->SetHistory(Matrix::Zero(1, integ->historySize() + 1), 0.01), InputError);
}

TEST_P(Contract, StartsWithTheConsistentAcceleration) {
  Matrix m(2, 2), c(2, 2), k(2, 2);
  m << 2.0, 0.0, 0.0, 1.0;
  c << 0.3, -0.1, -0.1, 0.2;
  k << 30.0, -10.0, -10.0, 10.0;
  const OwnedSystem sys(m, c, k);
  Vector u0(2), v0(2), f0(2);
  u0 << 0.1, -0.2;
  v0 << 0.5, 0.25;
  f0 << 1.0, 3.0;
  auto integ = make();
  integ->Start(sys.view(), 1.5, u0, v0, f0);
  const Vector a_exact = m.ldlt().solve(f0 - c * v0 - k * u0);
  // Residual of a 2x2 solve: a few ulps of the largest term |k u0| ~ 5.
  EXPECT_LE((integ->state().a - a_exact).norm(), 16 * kEps * 5.0);
  EXPECT_EQ(integ->state().t, 1.5);
}

// Equal coefficients for an equal step: the analysis' factorisation cache relies on it.
TEST_P(Contract, CoefficientsDependOnlyOnTheStepOnceStarted) {
  const OwnedSystem sys = sdof(2.0 * kPi, 0.05);
  auto integ = make();
  const Vector z1 = Vector::Zero(1);
  (void)integrate(*integ, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1), z1,
                  uniformSteps(0.01, 0.05));
  EXPECT_EQ(integ->Coefficients(0.01), integ->Coefficients(0.01));
  EXPECT_NE(integ->Coefficients(0.01), integ->Coefficients(0.02));
}

// VelocityAt(dt, u) predicts the velocity Commit(dt, u, .) produces, and is
// affine in u with the slope a1 of K_hat (the rate map of contact damping).
TEST_P(Contract, VelocityAtPredictsTheCommittedVelocity) {
  const OwnedSystem sys = sdof(2.0 * kPi / 0.3, 0.05);
  const DecayingSine g;
  auto integ = make();
  integ->Start(sys.view(), 0.0, Vector::Zero(1), Vector::Zero(1), Vector::Constant(1, -g.acceleration(0.0)));
  for (int n = 0; n < 5; ++n) {  // through Houbolt's start-up steps and a regular one
    const double dt = 0.01 * (1.0 + 0.3 * n);
    const EffectiveCoefficients c = integ->Coefficients(dt);
    const Vector f = Vector::Constant(1, -g.acceleration(integ->state().t + dt));
    const double k_hat = c.a0 * sys.M.coeff(0, 0) + c.a1 * sys.C.coeff(0, 0) + sys.K.coeff(0, 0);
    const Vector u = integ->EffectiveLoad(dt, f) / k_hat;
    const Vector v0 = integ->VelocityAt(dt, Vector::Zero(1));
    const Vector v = integ->VelocityAt(dt, u);
    // Affine with slope a1: exact up to round-off of the terms (~ a1 |u|).
    EXPECT_NEAR(v[0], v0[0] + c.a1 * u[0], 64 * kEps * (std::abs(v0[0]) + c.a1 * std::abs(u[0])));
    integ->Commit(dt, u, f);
    EXPECT_NEAR(integ->state().v[0], v[0], 64 * kEps * (std::abs(v[0]) + c.a1 * std::abs(u[0])));
  }
}

// The unknown force f_x enters K_hat u = F_hat(f) + f_x with factor 1 and Commit
// receives the total load: splitting a load into a "known" part (here zero) and
// f_x must give the same trajectory as passing it all as known.
TEST_P(Contract, UnknownForceEntersLikeAKnownLoad) {
  const OwnedSystem sys = sdof(2.0 * kPi / 0.3, 0.05);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  const auto steps = uniformSteps(0.01, 1.0);
  auto a = make();
  const Trajectory ref = integrate(*a, sys, f, Vector::Zero(1), Vector::Zero(1), steps);
  auto b = make();
  b->Start(sys.view(), 0.0, Vector::Zero(1), Vector::Zero(1), f(0.0));
  double worst = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const double dt = steps[n];
    const EffectiveCoefficients c = b->Coefficients(dt);
    const double k_hat = c.a0 * sys.M.coeff(0, 0) + c.a1 * sys.C.coeff(0, 0) + sys.K.coeff(0, 0);
    const Vector f_x = f(b->state().t + dt);
    const Vector u = (b->EffectiveLoad(dt, Vector::Zero(1)) + f_x) / k_hat;
    b->Commit(dt, u, f_x);
    worst = std::max(worst, std::abs(u[0] - ref.u[n + 1][0]));
    scale = std::max(scale, std::abs(ref.u[n + 1][0]));
  }
  // Same arithmetic up to the order of additions: round-off only (100 steps, each
  // a few ulps of the largest term, which is ~ a0 |u| ~ 1e4 |u| for dt = 0.01).
  EXPECT_LE(worst, 1e4 * 100 * kEps * scale);
}

// SDOF T = 0.25 s, zeta = 5 %, under the paper's ground motion, from rest; the
// error is the maximum over all steps of |u_n - u(t_n)| relative to max |u|.
// A second-order scheme has e = C dt^2 (1 + O((omega dt)^2)); at the coarsest
// dt/T = 0.02, (omega dt)^2 = 0.016, so the log2 ratios lie within a few hundredths
// of 2 plus the oscillation of the max-norm location: [1.9, 2.1].
TEST_P(Contract, SecondOrderOnTheDecayingSineResponse) {
  const double T = 0.25, omega = 2.0 * kPi / T, zeta = 0.05;
  const OwnedSystem sys = sdof(omega, zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  std::vector<double> errors;
  for (int k = 0; k <= 4; ++k) {
    const double dt = 0.005 / std::pow(2.0, k);
    auto integ = make();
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
  std::printf("[%s] decaying-sine SDOF rel. errors:", GetParam().c_str());
  for (double e : errors) std::printf(" %.3e", e);
  std::printf("  orders:");
  for (double q : p) std::printf(" %.3f", q);
  std::printf("\n");
  for (double q : p) {
    EXPECT_GE(q, 1.9);
    EXPECT_LE(q, 2.1);
  }
}

// Undamped free vibration, u0 = 1, v0 = 0, 1e5 steps at dt/T = 1, 10, 100.
TEST_P(Contract, UnconditionallyStableOrSaysSo) {
  const double omega = 2.0 * kPi;
  const OwnedSystem sys = sdof(omega, 0.0);
  for (double ratio : {1.0, 10.0, 100.0}) {
    auto integ = make();
    integ->Start(sys.view(), 0.0, Vector::Ones(1), Vector::Zero(1), Vector::Zero(1));
    const double dt = ratio;  // T = 1 s
    const Vector z1 = Vector::Zero(1);
    double peak = 0.0, e0 = 0.5 * omega * omega, e_drift = 0.0;
    bool blew_up = false;
    const int n_steps = kLongRun;  // 1e5 (1e4 under sanitizers)
    for (int n = 0; n < n_steps; ++n) {
      const EffectiveCoefficients cn = integ->Coefficients(dt);
      const Vector u = integ->EffectiveLoad(dt, z1) / (cn.a0 + omega * omega);
      if (!u.allFinite() || std::abs(u[0]) > 1e6) {
        blew_up = true;
        break;
      }
      integ->Commit(dt, u, z1);
      peak = std::max(peak, std::abs(u[0]));
      const auto& s = integ->state();
      const double energy = 0.5 * s.v[0] * s.v[0] + 0.5 * omega * omega * s.u[0] * s.u[0];
      e_drift = std::max(e_drift, std::abs(energy - e0) / e0);
    }
    if (GetParam() == "newmark-linear") {
      // Conditionally stable (dt/T < sqrt(3)/pi = 0.551): must blow up here.
      EXPECT_TRUE(blew_up) << ratio;
      continue;
    }
    ASSERT_FALSE(blew_up) << ratio;
    // Houbolt's start-up may overshoot once (the step-1 cubic with omega dt >> 1
    // gives u1 -> -2 u0); after that the amplitude only decays.
    EXPECT_LE(peak, 3.0) << ratio;
    const double final_amp = std::abs(integ->state().u[0]);
    if (GetParam() == "newmark") {
      // Average acceleration conserves the energy exactly in exact arithmetic:
      // round-off random walk, bounded by n_steps * eps times a small constant.
      EXPECT_LE(e_drift, 10.0 * n_steps * kEps) << ratio;
    } else {
      EXPECT_LT(final_amp, 1e-3) << ratio;  // numerically damped (rho < 1 at dt/T >= 1)
    }
  }
}

// One-storey rigid-slab building (ux, uy, rz at the mass centre) on four columns
// with different stiffnesses (eccentric: lateral-torsional coupling), Rayleigh
// damping, the paper's excitation along x. Exact: modal superposition of the
// closed-form SDOF responses. Both the error and its order over three halvings.
TEST_P(Contract, RigidSlabStoreyAgreesWithTheExactModalSolution) {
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
    auto integ = make();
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
  std::printf("[%s] rigid-slab storey (T1 = %.4f s) rel. errors:", GetParam().c_str(), T1);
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
  // so only the last two ratios are held to [1.8, 2.2].
  for (std::size_t i = p.size() - 2; i < p.size(); ++i) {
    EXPECT_GE(p[i], 1.8);
    EXPECT_LE(p[i], 2.2);
  }
}

INSTANTIATE_TEST_SUITE_P(All, Contract, ::testing::ValuesIn(integratorNames()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& ch : s)
                             if (ch == '-') ch = '_';
                           return s;
                         });

}  // namespace
}  // namespace abut::integrators
