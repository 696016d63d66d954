// The local error estimate of TransientIntegrator (Zienkiewicz & Xie 1991 for the
// Newmark family) against the true local error of one step on an SDOF with a
// closed-form solution, and the schemes that give none.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "integrators/generalized_alpha.hpp"
#include "integrators/houbolt.hpp"
#include "integrators/newmark.hpp"
#include "lib/core/errors.hpp"

namespace abut::integrators {
namespace {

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

TEST(LocalErrorEstimate, SchemesWithoutAnEstimateSayAndRefuse) {
  EXPECT_FALSE(Houbolt().estimatesLocalError());
  EXPECT_FALSE(Newmark(Newmark::Options::linearAcceleration()).estimatesLocalError());  // beta = 1/6: it vanishes
  Houbolt h;
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  K.insert(0, 0) = 1.0;
  h.Start({&M, &C, &K}, 0.0, Vector::Ones(1), Vector::Zero(1), Vector::Zero(1));
  EXPECT_THROW((void)h.localErrorEstimate(0.1, Vector::Ones(1)), InputError);
}

}  // namespace
}  // namespace abut::integrators
