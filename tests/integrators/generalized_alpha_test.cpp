// Generalized-alpha: the Chung-Hulbert parameters from rho_inf, the equation at the
// alpha-points written out by hand for one step, and the contact force history
// (the total load of the previous step enters with weight alpha_f).
#include "integrators/generalized_alpha.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"
#include "tests/contracts/integrator_test_support.hpp"

namespace abut::integrators {
namespace generalized_alpha_test {

using namespace abut::integrators::testing;

TEST(GeneralizedAlpha, ParametersFromRhoInf) {
  const GeneralizedAlpha g(GeneralizedAlpha::Options{0.5});
  EXPECT_NEAR(g.alphaM(), 0.0, kEps);          // (2*0.5 - 1)/1.5
  EXPECT_NEAR(g.alphaF(), 1.0 / 3.0, kEps);    // 0.5/1.5
  EXPECT_NEAR(g.gamma(), 0.5 + 1.0 / 3.0, kEps);
  EXPECT_NEAR(g.beta(), 0.25 * (4.0 / 3.0) * (4.0 / 3.0), kEps);
  const GeneralizedAlpha one(GeneralizedAlpha::Options{1.0});
  EXPECT_NEAR(one.alphaM(), 0.5, kEps);
  EXPECT_NEAR(one.alphaF(), 0.5, kEps);
  EXPECT_NEAR(one.beta(), 0.25, kEps);
  EXPECT_THROW(GeneralizedAlpha(GeneralizedAlpha::Options{1.1}), InputError);
  EXPECT_THROW(GeneralizedAlpha(GeneralizedAlpha::Options{-0.1}), InputError);
}

// Two steps on an SDOF (m, c, k), the second with a contact force f_x: the balance
// (1 - am) m a_{n+1} + am m a_n + (1 - af)(c v_{n+1} + k u_{n+1}) + af (c v_n + k u_n)
//   = (1 - af) F_{n+1} + af F_n, with F the total load (f + f_x),
// must hold for the committed states.
TEST(GeneralizedAlpha, BalanceAtTheAlphaPointsIncludesThePreviousContactForce) {
  const double m = 2.0, c = 0.3, k = 80.0, dt = 0.04;
  const OwnedSystem sys(Matrix::Constant(1, 1, m), Matrix::Constant(1, 1, c), Matrix::Constant(1, 1, k));
  GeneralizedAlpha ga(GeneralizedAlpha::Options{0.7});
  ga.Start(sys.view(), 0.0, Vector::Constant(1, 0.05), Vector::Constant(1, 0.2), Vector::Constant(1, 1.0));
  struct S { double u, v, a, F; };
  std::vector<S> hist = {{ga.state().u[0], ga.state().v[0], ga.state().a[0], 1.0}};
  const double f_known[2] = {1.2, 0.8}, f_x[2] = {-3.0, 0.5};
  for (int n = 0; n < 2; ++n) {
    const auto co = ga.coefficients(dt);
    const double u = (ga.effectiveLoad(dt, Vector::Constant(1, f_known[n]))[0] + f_x[n]) / (co.a0 * m + co.a1 * c + k);
    ga.Commit(dt, Vector::Constant(1, u), Vector::Constant(1, f_known[n] + f_x[n]));
    hist.push_back({ga.state().u[0], ga.state().v[0], ga.state().a[0], f_known[n] + f_x[n]});
  }
  const double am = ga.alphaM(), af = ga.alphaF();
  for (int n = 0; n < 2; ++n) {
    const S& o = hist[n];
    const S& w = hist[n + 1];
    const double lhs = (1 - am) * m * w.a + am * m * o.a + (1 - af) * (c * w.v + k * w.u) + af * (c * o.v + k * o.u);
    const double rhs = (1 - af) * w.F + af * o.F;
    // Terms up to ~ m a ~ 10 and a0 m u ~ 1e3 * 0.05 in the solve: 1e3 ulps of 50.
    EXPECT_NEAR(lhs, rhs, 1e3 * 50.0 * kEps) << n;
  }
}

}  // namespace generalized_alpha_test
}  // namespace abut::integrators
