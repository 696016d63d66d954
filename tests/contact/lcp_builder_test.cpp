// LcpBuilder: the assembled (scaled) M, q and force map of small problems against
// the matrices assembled by hand from the rows of contact/lcp_builder.hpp -- two
// frictionless pairs (a linear law and a three-kink crushing chain), a damped
// pair (mu row and its scaling), a Coulomb pair (stick elimination, face rows) --
// and the structure cache (rebuilt only when W, the layout or a law changes).
#include "contact/lcp_builder.hpp"

#include <gtest/gtest.h>

#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contact {
namespace lcp_builder_test {

using materials::CoulombFriction;
using materials::LinearElasticLaw;
using materials::PiecewiseLinearLaw;

constexpr double kBuilderTol = 1e-13;

Matrix rows(std::initializer_list<std::initializer_list<double>> r) {
  Matrix M(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(r.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : r) {
    Eigen::Index j = 0;
    for (double x : row) M(i, j++) = x;
    ++i;
  }
  return M;
}
Vector vec(std::initializer_list<double> v) {
  Vector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double a : v) x[i++] = a;
  return x;
}
Vector unit(int n, int i) { return Vector::Unit(n, i); }
Vector row(int n, int a, int b) { return unit(n, a) - unit(n, b); }  // +1 on DOF a, -1 on b

// Pair 0: linear k = 1000, gap 1 mm; pair 1: crushing (0, 0), (0.01, 100), (0.03, 0),
// slope changes 1e4, -1.5e4, 5e3, gap 0. Two frictionless 1-DOF-per-body rows.
Interface twoPairs() {
  Interface itf("AB", 3);
  itf.AddPair("linear", row(3, 0, 1), 1e-3, std::make_unique<LinearElasticLaw>(1000.0));
  itf.AddPair("crushing", row(3, 1, 2), 0.0,
              std::make_unique<PiecewiseLinearLaw>(PiecewiseLinearLaw::crushing(100, 0.01, 0.03)));
  return itf;
}

const Matrix kW2 = rows({{1e-4, 2e-5}, {2e-5, 5e-5}});

TEST(LcpBuilder, TwoFrictionlessPairsMatchTheHandAssembledLcp) {
  Interface itf = twoPairs();
  LcpBuilder lcp(itf);
  lcp.Collect({true, true}, {false, false});
  ASSERT_EQ(lcp.order(), 4);
  ASSERT_EQ(lcp.blocks().size(), 2u);
  const PairBlock& b0 = lcp.blocks()[0];
  const PairBlock& b1 = lcp.blocks()[1];
  EXPECT_EQ(b0.col, 0);
  EXPECT_EQ(b0.lambda0, 0);
  EXPECT_EQ(b0.kinks, 1);
  EXPECT_EQ(b1.col, 1);
  EXPECT_EQ(b1.lambda0, 1);
  EXPECT_EQ(b1.kinks, 3);
  EXPECT_EQ(b1.fN, 1);
  EXPECT_EQ(b1.mu, -1);
  EXPECT_EQ(b1.sigma0, -1);
  EXPECT_FALSE(lcp.anyDamped());
  EXPECT_TRUE(b1.owns(3));
  EXPECT_FALSE(b1.owns(4));

  EXPECT_TRUE(lcp.Gather(0.0, vec({3e-3, 5e-3}), kW2, 0.0));
  lcp.FormQ(0.0, nullptr);
  // p = P v with P = [1000 0 0 0; 0 1e4 -1.5e4 5e3]; rows lambda_0 + (W P v)_j - (z_j - g_j)
  // for the first kink of each pair, lambda_i - lambda_{i-1} + (d_i - d_{i-1}) along the chain.
  const Matrix M = rows({{1.1, 0.2, -0.3, 0.1},  //
                         {0.02, 1.5, -0.75, 0.25},
                         {0, -1, 1, 0},
                         {0, 0, -1, 1}});
  EXPECT_LE((lcp.M() - M).lpNorm<Eigen::Infinity>(), kBuilderTol) << lcp.M();
  // q = (-(3e-3 - 1e-3), -(5e-3 - 0), 0.01, 0.02), divided by its largest entry 0.02.
  EXPECT_LE((lcp.q() - vec({-0.1, -0.25, 0.5, 1.0})).lpNorm<Eigen::Infinity>(), kBuilderTol) << lcp.q();
  EXPECT_EQ(lcp.normalVariables(), (std::vector<int>{0, 1, 2, 3}));

  // Forces of v' = (1, 0.5, 0.25, 0): v = 0.02 v', p = P v.
  Vector r = Vector::Constant(2, -7.0);
  lcp.Forces(vec({1, 0.5, 0.25, 0}), r);
  EXPECT_NEAR(r[0], 1000 * 0.02, 1e-12);
  EXPECT_NEAR(r[1], 0.02 * (1e4 * 0.5 - 1.5e4 * 0.25), 1e-12);
}

TEST(LcpBuilder, OnlyTheFlaggedPairsEnterTheLcp) {
  Interface itf = twoPairs();
  LcpBuilder lcp(itf);
  lcp.Collect({false, true}, {false, false});
  ASSERT_EQ(lcp.order(), 3);
  ASSERT_EQ(lcp.blocks().size(), 1u);
  EXPECT_EQ(lcp.blocks()[0].pair, 1);
  EXPECT_EQ(lcp.blocks()[0].fN, 0);
  lcp.Gather(0.0, vec({3e-3, 5e-3}), kW2, 0.0);
  lcp.FormQ(0.0, nullptr);
  // Only W_11 = 5e-5 acts: the row 1 + 5e-5 P of the crushing pair alone.
  const Matrix M = rows({{1.5, -0.75, 0.25}, {-1, 1, 0}, {0, -1, 1}});
  EXPECT_LE((lcp.M() - M).lpNorm<Eigen::Infinity>(), kBuilderTol) << lcp.M();
  // Pair 0 untouched by the forces: r is zero outside F.
  Vector r = Vector::Constant(2, -7.0);
  lcp.Forces(vec({1, 0, 0}), r);
  EXPECT_EQ(r[0], -7.0);
  EXPECT_NEAR(r[1], 0.02 * 1e4, 1e-10);
}

TEST(LcpBuilder, DampedPairGetsAScaledMuRow) {
  // k = 1000, c = 50, W = 1e-4, a1 = 100: rows lambda_0 + 1e-4 mu - z_N and
  // mu - 1000 lambda_0 - c a1 (z_N - 1e-4 mu) - c o; Dr = (1, 1/1000), Dc = (1, 1000).
  LinearElasticLaw::Options o;
  o.damping = 50.0;
  Interface itf("AB", 2);
  itf.AddPair("damped", row(2, 0, 1), 0.0, std::make_unique<LinearElasticLaw>(1000.0, o));
  LcpBuilder lcp(itf);
  lcp.Collect({true}, {true});
  ASSERT_EQ(lcp.order(), 2);
  EXPECT_TRUE(lcp.anyDamped());
  EXPECT_EQ(lcp.blocks()[0].mu, 1);
  EXPECT_EQ(lcp.blocks()[0].kappa, 1000.0);
  lcp.Gather(0.0, vec({2e-3}), rows({{1e-4}}), 100.0);
  const Vector offset = vec({0.1});
  lcp.FormQ(100.0, &offset);
  EXPECT_LE((lcp.M() - rows({{1, 0.1}, {-1, 1.5}})).lpNorm<Eigen::Infinity>(), kBuilderTol) << lcp.M();
  // q = (-2e-3, -50 (100 * 2e-3 + 0.1) / 1000 = -0.015) / 0.015.
  EXPECT_LE((lcp.q() - vec({-2e-3 / 0.015, -1.0})).lpNorm<Eigen::Infinity>(), kBuilderTol) << lcp.q();
  EXPECT_EQ(lcp.normalVariables(), (std::vector<int>{0, 1}));
  Vector r(1);
  lcp.Forces(vec({0.3, 0.2}), r);  // p = mu = 0.015 * 1000 * 0.2
  EXPECT_NEAR(r[0], 3.0, 1e-12);
}

TEST(LcpBuilder, CoulombPairEliminatesTheStickEquation) {
  // k = 1000, f = 0.4, k_T = 2000 (c = 5e-4); W = [1e-3 2e-4; 2e-4 5e-4]:
  // A = W_TT + c = 1e-3, R_T = -(W_TN k, 1, -1) / A = (-200, -1000, 1000),
  // normal row e_0 + W_N. R = (1.96, -0.2, 0.2),
  // face rows (f R_N -+ R_T) / k = (0.6, 1, -1) and (0.2, -1, 1).
  CoulombFriction::Options co;
  co.f = 0.4;
  co.k_t = 2000.0;
  Interface itf("AB", 4);
  Matrix bt = Matrix::Zero(4, 1);
  bt(1, 0) = 1.0;
  bt(3, 0) = -1.0;
  itf.AddPair("rubbing", row(4, 0, 2), bt, 1e-3, std::make_unique<LinearElasticLaw>(1000.0),
              std::make_unique<CoulombFriction>(co));
  LcpBuilder lcp(itf);
  lcp.Collect({true}, {false});
  ASSERT_EQ(lcp.order(), 3);
  const PairBlock& b = lcp.blocks()[0];
  EXPECT_EQ(b.n_t, 1);
  EXPECT_EQ(b.faces, 2);
  EXPECT_EQ(b.sigma0, 1);
  EXPECT_EQ(b.fT, 1);
  const Matrix W = rows({{1e-3, 2e-4}, {2e-4, 5e-4}});
  lcp.Gather(0.0, vec({3e-3, 1e-4}), W, 0.0);
  lcp.FormQ(0.0, nullptr);
  const Matrix M = rows({{1.96, -0.2, 0.2}, {0.6, 1, -1}, {0.2, -1, 1}});
  EXPECT_LE((lcp.M() - M).lpNorm<Eigen::Infinity>(), 1e-12) << lcp.M();
  EXPECT_EQ(lcp.normalVariables(), (std::vector<int>{0}));  // the friction rows are not in the normal block
  // r0_T = z_T / A = 0.1, z0_N = 3e-3 - 2e-4 * 0.1; q = (-(z0_N - g), -0.1 / k, 0.1 / k) / 1.98e-3.
  const double L = 1.98e-3;
  EXPECT_LE((lcp.q() - vec({-1.0, -1e-4 / L, 1e-4 / L})).lpNorm<Eigen::Infinity>(), 1e-12) << lcp.q();
  // r = r0 + R v, v = L v': v' = (1, 0, 0) is p = 1000 L, q_T = 0.1 - 200 L.
  Vector r(2);
  lcp.Forces(vec({1, 0, 0}), r);
  EXPECT_NEAR(r[0], 1000 * L, 1e-12);
  EXPECT_NEAR(r[1], 0.1 - 200 * L, 1e-12);
}

TEST(LcpBuilder, StructureIsRebuiltOnlyWhenItsInputsChange) {
  Interface itf = twoPairs();
  LcpBuilder lcp(itf);
  lcp.Collect({true, true}, {false, false});
  EXPECT_TRUE(lcp.Gather(0.0, vec({3e-3, 5e-3}), kW2, 0.0));
  EXPECT_FALSE(lcp.Gather(0.1, vec({1e-3, 2e-3}), kW2, 0.0));  // only z changed: q, not M
  EXPECT_FALSE(lcp.Gather(0.2, vec({1e-3, 2e-3}), kW2, 7.0));  // a1 matters only for damped pairs
  EXPECT_EQ(lcp.assemblies(), 1);
  Matrix W = kW2;
  W(0, 1) = W(1, 0) = 3e-5;
  EXPECT_TRUE(lcp.Gather(0.3, vec({1e-3, 2e-3}), W, 0.0));
  EXPECT_NEAR(lcp.M()(0, 1), 3e-5 * 1e4, kBuilderTol);  // the new W_01 times pair 1's k_0
  lcp.Invalidate();
  EXPECT_TRUE(lcp.Gather(0.4, vec({1e-3, 2e-3}), W, 0.0));
  lcp.Collect({true, false}, {false, false});  // another layout
  EXPECT_TRUE(lcp.Gather(0.5, vec({1e-3, 2e-3}), W, 0.0));
  EXPECT_EQ(lcp.assemblies(), 4);
}

}  // namespace lcp_builder_test
}  // namespace abut::contact
