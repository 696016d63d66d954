// The local error estimate of TransientIntegrator (Zienkiewicz & Xie 1991 for the
// Newmark family, Milne's device for Houbolt) against the true local error of one
// step on an SDOF with a closed-form solution, and the schemes that give none.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <vector>

#include "integrators/generalized_alpha.hpp"
#include "integrators/houbolt.hpp"
#include "integrators/newmark.hpp"
#include "lib/core/errors.hpp"

namespace abut::integrators {
namespace local_error_estimate_test {

// Undamped SDOF m = 1, k = w^2, u(t) = cos(w t): one step of size h from the exact
// state at t0 (w t0 = 1, where u''' = w^3 sin(w t0) is far from zero). Returns
// (estimate, true local error u_1 - u(t0 + h)).
std::pair<double, double> OneStep(TransientIntegrator& integ, double w, double h) {
  const double t0 = 1.0 / w;
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  K.insert(0, 0) = w * w;
  const SecondOrderSystem sys{&M, &C, &K};
  const Vector u0 = Vector::Constant(1, std::cos(w * t0)), v0 = Vector::Constant(1, -w * std::sin(w * t0));
  const Vector zero = Vector::Zero(1);
  integ.Start(sys, t0, u0, v0, zero);
  const auto c = integ.coefficients(h);
  const Vector u1 = integ.effectiveLoad(h, zero) / (c.a0 + w * w);
  return {integ.localErrorEstimate(h, u1)(0), u1(0) - std::cos(w * (t0 + h))};
}

// For Newmark the estimate is the leading term of the true local error: their ratio
// tends to 1 as O(h) (both are (beta - 1/6) h^3 u''' + O(h^4)).
TEST(LocalErrorEstimate, NewmarkMatchesTheTrueLocalErrorOfOneStep) {
  const double w = 2.0 * M_PI;
  for (const Newmark::Options o : {Newmark::Options{0.25, 0.5}, Newmark::Options{0.3025, 0.6}}) {
    Newmark nm(o);
    ASSERT_TRUE(nm.estimatesLocalError());
    double previous = 0.0;
    for (const double wh : {0.1, 0.05, 0.025, 0.0125}) {
      const auto [estimate, truth] = OneStep(nm, w, wh / w);
      const double deviation = std::abs(estimate / truth - 1.0);
      std::cout << fmt::format("newmark beta {} w h {}: estimate {:.4e} true {:.4e} ratio - 1 {:.2e}\n", o.beta, wh,
                               estimate, truth, estimate / truth - 1.0);
      EXPECT_LE(deviation, 0.4 * wh) << "w h = " << wh;
      if (previous > 0.0) EXPECT_LE(deviation, 0.6 * previous) << "w h = " << wh;  // first order in h
      previous = deviation;
    }
  }
}

// Generalized-alpha's own local error differs from Newmark's by its alpha terms; the
// estimate has the right order (h^3) and size (measured: 1.15-1.17 times the truth at
// rho_inf = 0.9, w h = 0.1 to 0.025).
TEST(LocalErrorEstimate, GeneralizedAlphaHasTheRightOrderAndSize) {
  const double w = 2.0 * M_PI;
  GeneralizedAlpha ga;
  ASSERT_TRUE(ga.estimatesLocalError());
  double e_prev = 0.0;
  for (const double wh : {0.1, 0.05, 0.025}) {
    const auto [estimate, truth] = OneStep(ga, w, wh / w);
    std::cout << fmt::format("generalized-alpha w h {}: estimate {:.4e} true {:.4e} ratio {:.3f}\n", wh, estimate,
                             truth, estimate / truth);
    EXPECT_GT(estimate / truth, 1.0);
    EXPECT_LT(estimate / truth, 1.25);
    if (e_prev != 0.0) EXPECT_NEAR(e_prev / estimate, 8.0, 1.0);  // h^3
    e_prev = estimate;
  }
}

// Houbolt's estimate (integrators/houbolt.hpp: Milne's device, e = C_c / (C_c + C_p)
// (u_c - u_p)) on the damped SDOF u'' + 2 zeta w u' + w^2 u = 0, u(t) = exp(-zeta w t)
// cos(w_d t), from an exact history (the past points on the closed form: SetHistory
// of three and exact steps committed, or Start() and exact steps), then one Houbolt
// step. `gaps` are the spacings in units of h: {h_past (SetHistory only), the committed
// steps..., the step}. Returns (estimate, true local error).
struct DampedSdof {
  double w = 2.0 * M_PI, zeta = 0.05;
  double wd() const { return w * std::sqrt(1.0 - zeta * zeta); }
  double u(double t) const { return std::exp(-zeta * w * t) * std::cos(wd() * t); }
  double v(double t) const {
    return std::exp(-zeta * w * t) * (-zeta * w * std::cos(wd() * t) - wd() * std::sin(wd() * t));
  }
};

std::pair<double, double> HouboltStepFromExactHistory(const std::vector<double>& gaps, double h, bool from_start) {
  const DampedSdof s;
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  C.insert(0, 0) = 2.0 * s.zeta * s.w;
  K.insert(0, 0) = s.w * s.w;
  const SecondOrderSystem sys{&M, &C, &K};
  const Vector zero = Vector::Zero(1);
  const auto col = [](double x) { return Vector::Constant(1, x); };
  Houbolt hb;
  double t = 0.3 / s.wd();  // w_d t = 0.3: u'''' ~ w^4 u far from zero
  hb.Start(sys, t, col(s.u(t)), col(s.v(t)), zero);
  std::size_t k = 0;
  if (!from_start) {
    const double hp = gaps[k++] * h;
    Matrix hist(1, 3);
    hist << s.u(t), s.u(t - hp), s.u(t - 2.0 * hp);
    hb.SetHistory(hist, hp);
    EXPECT_FALSE(hb.localErrorEstimateAvailable());
  }
  for (; k + 1 < gaps.size(); ++k) {  // exact steps committed
    t += gaps[k] * h;
    hb.Commit(gaps[k] * h, col(s.u(t)), zero);
  }
  EXPECT_TRUE(hb.localErrorEstimateAvailable());
  const double dt = gaps.back() * h;
  const auto c = hb.coefficients(dt);
  const double uc = hb.effectiveLoad(dt, zero)(0) / (c.a0 + c.a1 * 2.0 * s.zeta * s.w + s.w * s.w);
  return {hb.localErrorEstimate(dt, col(uc))(0), uc - s.u(t + dt)};
}

// The estimate tends to the true local error (ratio - 1 = O(h)) and the true local
// error is O(h^4), at equal steps, at unequal steps (the constants from the actual
// times) and in the start-up (the predictor is the start-up cubic: step 2 from u0, v0,
// a0, u1; step 3 from u0, v0, u1, u2). Measured at w h = 0.1, 0.05, 0.025, 0.0125,
// estimate / true - 1: equal +5.0e-2 +2.3e-2 +1.1e-2 +5.3e-3 (true error order 3.94,
// 3.98, 3.99); spacing 1, 1.5, 0.6, 1.2: +6.8e-2 ... +5.9e-3 (order 3.86 to 3.97);
// step doubled: +7.1e-2 ... +6.7e-3; start-up step 2: +2.6e-2 ... +2.5e-3.
TEST(LocalErrorEstimate, HouboltMatchesTheTrueLocalErrorOfOneStep) {
  const double w = DampedSdof{}.w;
  struct Case {
    const char* name;
    std::vector<double> gaps;
    bool from_start;
  };
  const std::vector<Case> cases = {{"equal", {1, 1, 1}, false},
                                   {"unequal", {1, 1.5, 0.6, 1.2}, false},
                                   {"halved", {1, 1, 0.5}, false},
                                   {"doubled", {1, 1, 2}, false},
                                   {"start-up step 2", {1, 1}, true},
                                   {"start-up step 3", {0.7, 1.3, 1}, true}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    double previous_deviation = 0.0, previous_truth = 0.0;
    for (const double wh : {0.1, 0.05, 0.025, 0.0125}) {
      const auto [estimate, truth] = HouboltStepFromExactHistory(c.gaps, wh / w, c.from_start);
      const double deviation = std::abs(estimate / truth - 1.0);
      std::cout << fmt::format("houbolt {} w h {}: estimate {:.4e} true {:.4e} ratio - 1 {:+.2e}{}\n", c.name, wh,
                               estimate, truth, estimate / truth - 1.0,
                               previous_truth != 0.0 ? fmt::format(", order {:.2f}", std::log2(previous_truth / truth))
                                                     : std::string());
      EXPECT_LE(deviation, wh) << "w h = " << wh;  // measured 0.25 to 0.71 w h
      if (previous_deviation > 0.0) {
        EXPECT_LE(deviation, 0.6 * previous_deviation) << "w h = " << wh;  // O(h)
      }
      if (previous_truth != 0.0) {
        EXPECT_NEAR(std::log2(previous_truth / truth), 4.0, 0.2) << "w h = " << wh;  // measured 3.86 to 3.99
      }
      previous_deviation = deviation;
      previous_truth = truth;
    }
  }
}

// Equal steps: the estimate is 11/35 (u_c - u_p), u_p = 4 u_n - 6 u_{n-1} + 4 u_{n-2} - u_{n-3}.
TEST(LocalErrorEstimate, HouboltAtEqualStepsIsElevenThirtyFifthsOfCorrectorMinusPredictor) {
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  K.insert(0, 0) = 4.0;
  Houbolt hb;
  const Vector zero = Vector::Zero(1);
  hb.Start({&M, &C, &K}, 0.0, Vector::Ones(1), zero, zero);
  Matrix hist(1, 3);
  hist << 0.3, -0.2, 0.5;  // u_n, u_{n-1}, u_{n-2}
  hb.SetHistory(hist, 0.1);
  hb.Commit(0.1, Vector::Constant(1, 0.7), zero);  // now u_n .. u_{n-3} = 0.7, 0.3, -0.2, 0.5
  const double uc = 1.1;
  const double up = 4 * 0.7 - 6 * 0.3 + 4 * -0.2 - 0.5;
  EXPECT_NEAR(hb.localErrorEstimate(0.1, Vector::Constant(1, uc))(0), 11.0 / 35.0 * (uc - up), 1e-12);
}

TEST(LocalErrorEstimate, SchemesWithoutAnEstimateSayAndRefuse) {
  EXPECT_TRUE(Houbolt().estimatesLocalError());
  EXPECT_EQ(Houbolt().localErrorMeasure(), TransientIntegrator::LocalErrorMeasure::kVelocity);
  EXPECT_EQ(Newmark().localErrorMeasure(), TransientIntegrator::LocalErrorMeasure::kDisplacement);
  EXPECT_FALSE(Newmark(Newmark::Options::linearAcceleration()).estimatesLocalError());  // beta = 1/6: it vanishes
  Newmark linear(Newmark::Options::linearAcceleration());
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  K.insert(0, 0) = 1.0;
  linear.Start({&M, &C, &K}, 0.0, Vector::Ones(1), Vector::Zero(1), Vector::Zero(1));
  EXPECT_THROW((void)linear.localErrorEstimate(0.1, Vector::Ones(1)), InputError);
  // Houbolt's first step has no previous cubic: no estimate (zero), and it says so.
  Houbolt h;
  h.Start({&M, &C, &K}, 0.0, Vector::Ones(1), Vector::Zero(1), Vector::Zero(1));
  EXPECT_FALSE(h.localErrorEstimateAvailable());
  EXPECT_EQ(h.localErrorEstimate(0.1, Vector::Ones(1))(0), 0.0);
}

}  // namespace local_error_estimate_test
}  // namespace abut::integrators
