#include "contact/lcp_block_principal_pivoting_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "contact/lcp_enumeration_solver.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_block_principal_pivoting_solver_test {

TEST(BlockPrincipalPivotingSolver, WarmStartFromTheExactActiveSetTakesOneIteration) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g;
  for (int n : {1, 5, 20, 60}) {
    Matrix A(n, n);
    Vector q(n);
    for (int j = 0; j < n; ++j) {
      q[j] = g(rng);
      for (int i = 0; i < n; ++i) A(i, j) = g(rng);
    }
    const Matrix M = A * A.transpose() / n + 0.1 * Matrix::Identity(n, n);
    const BlockPrincipalPivotingSolver s;
    const LcpResult cold = s.Solve(M, q);
    ASSERT_TRUE(cold.solved()) << n;
    const LcpResult warm = s.Solve(M, q, cold.active);
    ASSERT_TRUE(warm.solved()) << n;
    EXPECT_EQ(warm.iterations, 1) << n;
    EXPECT_EQ(warm.active, cold.active) << n;
  }
}

TEST(BlockPrincipalPivotingSolver, SafeguardBreaksTheCycleOfPureBlockPivoting) {
  // A P-matrix (minors 5, 2, 3, 1, 3, 12, det 12) on which exchanging the whole
  // infeasible set every time cycles (found by a search over small integer
  // problems); both safeguards end it: the default switch to Murty's method
  // warm-started from the current alpha (9 = block LU solves + Murty pivots) and
  // the Judice-Pires single-index steps (6 LU solves in all).
  Matrix M(3, 3);
  M << 5, -3, 3, -3, 2, 2, 4, -3, 3;
  const Vector q = (Vector(3) << 4, -4, 2).finished();
  BlockPrincipalPivotingSolver::Options pure;
  pure.max_block_tries = 1000000;
  pure.max_iterations = 50;
  EXPECT_EQ(BlockPrincipalPivotingSolver(pure).Solve(M, q).status, LcpStatus::kNoConvergence);
  const LcpResult ref = EnumerationSolver().Solve(M, q);
  const LcpResult r = BlockPrincipalPivotingSolver().Solve(M, q);
  ASSERT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_EQ(r.iterations, 9);
  EXPECT_LE((r.v - ref.v).lpNorm<Eigen::Infinity>(), 1e-14 * 16);  // a few LU roundings of O(1) data
  BlockPrincipalPivotingSolver::Options jp;
  jp.murty_fallback = false;
  const LcpResult s = BlockPrincipalPivotingSolver(jp).Solve(M, q);
  ASSERT_EQ(s.status, LcpStatus::kSolved);
  EXPECT_EQ(s.iterations, 6);
  EXPECT_LE((s.v - ref.v).lpNorm<Eigen::Infinity>(), 1e-14 * 16);
}

// The friction LCP of DESIGN.md section 2 for `P` pairs (rows lambda, s+, s- per
// pair, blocked), linear normal law k_N, elastic stick k_T, coefficient f, from a
// random SPD compliance W: not a P-matrix (the s+ and s- columns are opposite).
void FrictionLcp(int P, std::mt19937& rng, Matrix& M, Vector& q) {
  std::normal_distribution<double> g;
  Matrix R(2 * P, 2 * P);
  for (int j = 0; j < 2 * P; ++j)
    for (int i = 0; i < 2 * P; ++i) R(i, j) = g(rng);
  const Matrix W = R * R.transpose() / (2.0 * P) + 0.5 * Matrix::Identity(2 * P, 2 * P);
  const Matrix Wnn = W.topLeftCorner(P, P), Wnt = W.topRightCorner(P, P), Wtn = W.bottomLeftCorner(P, P),
               Wtt = W.bottomRightCorner(P, P);
  const double kN = 2.0, kT = 1.0, f = 0.3;
  const Matrix I = Matrix::Identity(P, P);
  const Matrix A = (I + kT * Wtt).inverse() * kT;
  Vector gap(P), zT(P);
  for (int i = 0; i < P; ++i) gap[i] = g(rng), zT[i] = g(rng);
  const Vector c = A * zT;
  const Matrix dq = -A * Wtn * kN;  // d q_T / d lambda
  M.resize(3 * P, 3 * P);
  M << I + kN * Wnn + Wnt * dq, -Wnt * A, Wnt * A,  //
      f * kN * I - dq, A, -A,                          //
      f * kN * I + dq, -A, A;
  q.resize(3 * P);
  q << gap + Wnt * c, -c, c;
}

TEST(BlockPrincipalPivotingSolver, SolvesTheNonPFrictionStructure) {
  // Block steps often put s+ and s- of one pair in alpha together (a singular
  // M(alpha,alpha)); the solver must then fall back to single-index steps rather
  // than give up (without that fallback, 7 of these 8 problems fail).
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 8; ++trial) {
    Matrix M;
    Vector q;
    FrictionLcp(21, rng, M, q);
    EXPECT_EQ(BlockPrincipalPivotingSolver().Solve(M, q).status, LcpStatus::kSolved) << trial;
    BlockPrincipalPivotingSolver::Options jp;
    jp.murty_fallback = false;
    EXPECT_EQ(BlockPrincipalPivotingSolver(jp).Solve(M, q).status, LcpStatus::kSolved) << trial;
  }
}

TEST(BlockPrincipalPivotingSolver, NonPIsReported) {
  // M = -1 with q = -1: alpha = {0} has det -1 < 0 (after the first solve shows w < 0).
  const LcpResult r = BlockPrincipalPivotingSolver().Solve(Matrix::Constant(1, 1, -1.0), Vector::Constant(1, -1.0));
  EXPECT_EQ(r.status, LcpStatus::kNotPMatrix);
  const LcpResult z = BlockPrincipalPivotingSolver().Solve(Matrix::Zero(1, 1), Vector::Constant(1, -1.0));
  EXPECT_EQ(z.status, LcpStatus::kSingularPivot);
}

TEST(BlockPrincipalPivotingSolver, OptionsAreChecked) {
  BlockPrincipalPivotingSolver::Options o;
  o.max_iterations = 0;
  EXPECT_THROW(BlockPrincipalPivotingSolver{o}, InputError);
  o = {};
  o.max_block_tries = -1;
  EXPECT_THROW(BlockPrincipalPivotingSolver{o}, InputError);
}

}  // namespace lcp_block_principal_pivoting_solver_test
}  // namespace abut::contact
