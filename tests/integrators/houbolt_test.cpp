// Houbolt: the classical coefficients, the start-up cubics, exactness for cubic
// motions on any step sequence, the start-up's effect on the order and on the
// error constant, and convergence with randomly varying and split steps.
#include "integrators/houbolt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "tests/contracts/integrator_test_support.hpp"

namespace abut::integrators {
namespace houbolt_test {

using namespace abut::integrators::testing;

TEST(Houbolt, StartUpAndRegularCoefficients) {
  const OwnedSystem sys = sdof(2.0 * kPi, 0.05);
  Houbolt h;
  const Vector z = Vector::Zero(1);
  h.Start(sys.view(), 0.0, Vector::Ones(1), z, z);
  const double dt = 0.01;
  // Coefficients come from a 4x4 solve: a few ulps relative.
  const double tol = 64 * kEps;
  auto near = [&](double got, double want) { EXPECT_NEAR(got, want, tol * std::abs(want)); };
  // Step 1: Hermite-Taylor cubic (u0, v0, a0, u1): p'' = 6 u1/h^2 + ..., p' = 3 u1/h + ...
  near(h.coefficients(dt).a0, 6.0 / (dt * dt));
  near(h.coefficients(dt).a1, 3.0 / dt);
  h.Commit(dt, Vector::Ones(1), z);
  // Step 2: cubic through (u0, v0) at t0, u1, u2 (derived by hand in s = (t - t2)/h:
  // p = u2 + c1 s + c2 s^2 + c3 s^3 with the u2-weights c1 = 2, c2 = 5/4, c3 = 1/4).
  near(h.coefficients(dt).a0, 2.0 * 1.25 / (dt * dt));
  near(h.coefficients(dt).a1, 2.0 / dt);
  h.Commit(dt, Vector::Ones(1), z);
  // Regular: a0 = 2/dt^2, a1 = 11/(6 dt).
  near(h.coefficients(dt).a0, 2.0 / (dt * dt));
  near(h.coefficients(dt).a1, 11.0 / (6.0 * dt));
  // An unequal next step changes them (the cubic through the actual times): for
  // dt_new = dt/2 after steps of dt, the nodes are s = 0, -1, -3, -5 in units of
  // dt_new and the u_{n+1}-weight of p'' is 2 (sum of 1/(s_i s_j) over pairs of
  // {-1, -3, -5}) = 2 (1/3 + 1/5 + 1/15) = 6/5, of p' the sum of -1/s_i = 1 + 1/3 + 1/5.
  near(h.coefficients(dt / 2).a0, 1.2 / (0.25 * dt * dt));
  near(h.coefficients(dt / 2).a1, (1.0 + 1.0 / 3.0 + 0.2) / (0.5 * dt));
  EXPECT_EQ(h.stepsTaken(), 2);
}

// Every formula (start-up and unequal steps) is exact for cubics, so a motion
// u(t) = c0 + c1 t + c2 t^2 + c3 t^3 driven by f = M u'' + C u' + K u is reproduced
// to round-off on any step sequence.
TEST(Houbolt, ExactForCubicMotionOnRandomSteps) {
  Matrix m(2, 2), c(2, 2), k(2, 2);
  m << 2.0, 0.5, 0.5, 1.0;
  c << 0.4, -0.1, -0.1, 0.3;
  k << 50.0, -20.0, -20.0, 20.0;
  const OwnedSystem sys(m, c, k);
  Vector c0(2), c1(2), c2(2), c3(2);
  c0 << 0.1, -0.2;
  c1 << 0.3, 0.7;
  c2 << -0.5, 0.2;
  c3 << 0.25, -0.4;
  auto u = [&](double t) { return Vector(c0 + t * c1 + t * t * c2 + t * t * t * c3); };
  auto ud = [&](double t) { return Vector(c1 + 2 * t * c2 + 3 * t * t * c3); };
  auto udd = [&](double t) { return Vector(2 * c2 + 6 * t * c3); };
  const Load f = [&](double t) { return Vector(m * udd(t) + c * ud(t) + k * u(t)); };
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> factor(0.2, 3.0);
  std::vector<double> steps;
  for (int i = 0; i < 40; ++i) steps.push_back(0.02 * factor(rng));
  Houbolt h;
  const Trajectory tr = integrate(h, sys, f, u(0.0), ud(0.0), steps);
  double worst = 0.0;
  for (std::size_t n = 0; n < tr.t.size(); ++n) {
    worst = std::max(worst, (tr.u[n] - u(tr.t[n])).lpNorm<Eigen::Infinity>());
    worst = std::max(worst, 1e-2 * (tr.v[n] - ud(tr.t[n])).lpNorm<Eigen::Infinity>());
  }
  // |u| ~ 1; each step divides by a0 ~ 1/dt^2 what it multiplied: a 4x4 solve with
  // step ratios up to 15 loses a few digits; 1e-9 is still 1e6 times below the O(dt^4)
  // ~ 1e-7 error a non-cubic-exact formula would make.
  EXPECT_LE(worst, 1e-9);
}

struct SdofCase {
  double T = 0.25, zeta = 0.05;
  double omega() const { return 2.0 * kPi / T; }
};

double maxRelError(const Trajectory& tr, const SdofCase& sc, const DecayingSine& g, std::size_t first = 0) {
  double e = 0.0, scale = 0.0;
  for (std::size_t n = first; n < tr.t.size(); ++n) {
    const double ex = exactResponse(g, sc.omega(), sc.zeta, 1.0, tr.t[n]).first;
    e = std::max(e, std::abs(tr.u[n][0] - ex));
    scale = std::max(scale, std::abs(ex));
  }
  return e / scale;
}

// The error after a fixed number of steps (10) is the start-up error plus 8 regular
// local errors: all O(dt^4) when the start-up keeps the local order, so the log2
// ratios are ~4 (a start-up with an O(dt^2) residual in u, e.g. u_{-1} = u_{-2} = u0,
// would give ~2 here). Asserted >= 3.5: the next term is O((omega dt)^2) ~ 1e-3 relative.
TEST(Houbolt, StartUpKeepsTheLocalOrder) {
  const SdofCase sc;
  const OwnedSystem sys = sdof(sc.omega(), sc.zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  std::vector<double> e2, e10;
  for (int k = 0; k <= 4; ++k) {
    const double dt = 0.002 / std::pow(2.0, k);
    Houbolt h;
    const Trajectory tr = integrate(h, sys, f, Vector::Zero(1), Vector::Zero(1), std::vector<double>(10, dt));
    const double ex2 = exactResponse(g, sc.omega(), sc.zeta, 1.0, tr.t[2]).first;
    const double ex10 = exactResponse(g, sc.omega(), sc.zeta, 1.0, tr.t[10]).first;
    e2.push_back(std::abs(tr.u[2][0] - ex2));
    e10.push_back(std::abs(tr.u[10][0] - ex10));
  }
  const auto p2 = orders(e2), p10 = orders(e10);
  std::printf("houbolt start-up: error after 2 steps orders:");
  for (double q : p2) std::printf(" %.3f", q);
  std::printf("; after 10 steps:");
  for (double q : p10) std::printf(" %.3f", q);
  std::printf("\n");
  for (double q : p2) EXPECT_GE(q, 3.5);
  for (double q : p10) EXPECT_GE(q, 3.5);
}

// The global error with the start-up versus a run started at t = 2 dt from the
// exact history (u(0), u(dt), u(2 dt)): the start-up must not dominate the error
// constant. Over 2 s (~8 periods) the two global errors agree within 2 % (the
// start-up perturbation is O(dt^4) against a global O(dt^2) error).
TEST(Houbolt, StartUpDoesNotDominateTheErrorConstant) {
  const SdofCase sc;
  const OwnedSystem sys = sdof(sc.omega(), sc.zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  for (double dt : {0.004, 0.001}) {
    const auto steps = uniformSteps(dt, 2.0);
    Houbolt a;
    const Trajectory with_start = integrate(a, sys, f, Vector::Zero(1), Vector::Zero(1), steps);
    // Exact history at t = 0, dt, 2 dt, then the regular formula from the first step on.
    Houbolt b;
    const auto [u2, v2] = exactResponse(g, sc.omega(), sc.zeta, 1.0, 2 * dt);
    b.Start(sys.view(), 2 * dt, Vector::Constant(1, u2), Vector::Constant(1, v2), f(2 * dt));
    Matrix hist(1, 3);
    hist << u2, exactResponse(g, sc.omega(), sc.zeta, 1.0, dt).first, 0.0;
    b.SetHistory(hist, dt);
    Trajectory exact_start;
    for (std::size_t n = 2; n < steps.size(); ++n) {
      const EffectiveCoefficients c = b.coefficients(dt);
      const double k_hat = c.a0 + c.a1 * sys.C.coeff(0, 0) + sys.K.coeff(0, 0);
      const Vector fn = f(b.state().t + dt);
      b.Commit(dt, b.effectiveLoad(dt, fn) / k_hat, fn);
      exact_start.t.push_back(b.state().t);
      exact_start.u.push_back(b.state().u);
    }
    Trajectory tail;
    tail.t.assign(with_start.t.begin() + 3, with_start.t.end());
    tail.u.assign(with_start.u.begin() + 3, with_start.u.end());
    const double e_start = maxRelError(tail, sc, g), e_exact = maxRelError(exact_start, sc, g);
    std::printf("houbolt dt = %g: global error with start-up %.4e, from exact history %.4e\n", dt, e_start,
                e_exact);
    EXPECT_NEAR(e_start / e_exact, 1.0, 0.02) << dt;
  }
}

// Random step sizes: dt_i = h * U(0.5, 1.5), fixed seed, new sequence per level
// (the mean step halves). Second order in h; the random ratios make each level's
// error constant differ by a few %, so the log2 ratios are held to [1.8, 2.2].
TEST(Houbolt, SecondOrderWithRandomlyVaryingSteps) {
  const SdofCase sc;
  const OwnedSystem sys = sdof(sc.omega(), sc.zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> factor(0.5, 1.5);
  std::vector<double> errors;
  for (int k = 0; k <= 4; ++k) {
    const double h = 0.005 / std::pow(2.0, k);
    std::vector<double> steps;
    double t = 0.0;
    while (t < 2.0) {
      steps.push_back(h * factor(rng));
      t += steps.back();
    }
    Houbolt hb;
    errors.push_back(maxRelError(integrate(hb, sys, f, Vector::Zero(1), Vector::Zero(1), steps), sc, g));
  }
  const auto p = orders(errors);
  std::printf("houbolt random steps: errors");
  for (double e : errors) std::printf(" %.3e", e);
  std::printf(" orders");
  for (double q : p) std::printf(" %.3f", q);
  std::printf("\n");
  for (double q : p) {
    EXPECT_GE(q, 1.8);
    EXPECT_LE(q, 2.2);
  }
}

// Steps split at "events" (as the contact step control will do): every 7th step of
// h is replaced by theta h and (1 - theta) h with theta ~ U(0.02, 0.98). The
// variable-step cubic keeps the method convergent at order 2 (the split steps are
// only more accurate); same bounds as above.
TEST(Houbolt, SecondOrderWithSplitSteps) {
  const SdofCase sc;
  const OwnedSystem sys = sdof(sc.omega(), sc.zeta);
  const DecayingSine g;
  const Load f = [&](double t) { return Vector::Constant(1, -g.acceleration(t)); };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> theta(0.02, 0.98);
  std::vector<double> errors;
  for (int k = 0; k <= 4; ++k) {
    const double h = 0.005 / std::pow(2.0, k);
    std::vector<double> steps;
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (int i = 0; i < n; ++i) {
      if (i % 7 == 3) {
        const double th = theta(rng);
        steps.push_back(th * h);
        steps.push_back((1 - th) * h);
      } else {
        steps.push_back(h);
      }
    }
    Houbolt hb;
    errors.push_back(maxRelError(integrate(hb, sys, f, Vector::Zero(1), Vector::Zero(1), steps), sc, g));
  }
  const auto p = orders(errors);
  std::printf("houbolt split steps: errors");
  for (double e : errors) std::printf(" %.3e", e);
  std::printf(" orders");
  for (double q : p) std::printf(" %.3f", q);
  std::printf("\n");
  for (double q : p) {
    EXPECT_GE(q, 1.8);
    EXPECT_LE(q, 2.2);
  }
}

TEST(Houbolt, HistoryIsTheLastThreeDisplacements) {
  const OwnedSystem sys = sdof(2.0 * kPi, 0.0);
  Houbolt h;
  const Trajectory tr = integrate(h, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1),
                                  Vector::Zero(1), std::vector<double>(5, 0.05));
  const Matrix hist = h.history();
  EXPECT_EQ(hist(0, 0), tr.u[5][0]);
  EXPECT_EQ(hist(0, 1), tr.u[4][0]);
  EXPECT_EQ(hist(0, 2), tr.u[3][0]);
}

}  // namespace houbolt_test
}  // namespace abut::integrators
