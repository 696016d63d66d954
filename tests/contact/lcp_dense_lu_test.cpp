// The dense kernels of the pivoting LCP solvers (contact/lcp_dense_lu.hpp):
// exchange pivot against its formula, LU with partial pivoting against Eigen's,
// singularity at the documented threshold, principal subsystems, and polishing.
//
// Tolerances: a backward-stable LU solve has |A x - b| <= c n eps |A| |x| (Higham,
// Accuracy and Stability of Numerical Algorithms, thm 9.5); for the well
// conditioned random matrices here (diagonally shifted, cond < 1e2) 1e3 eps
// relative covers c n for n <= 12 with a margin. The exchange pivot is one
// division and one multiply-add per entry: 4 eps relative.
#include "contact/lcp_dense_lu.hpp"

#include <gtest/gtest.h>

#include "contact/lcp_solver.hpp"

#include <Eigen/LU>
#include <limits>
#include <random>

namespace abut::contact::detail {
namespace lcp_dense_lu_test {

constexpr double kLuEps = std::numeric_limits<double>::epsilon();

Matrix randomWellConditioned(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = u(rng);
  A.diagonal().array() += 2.0 * n;  // strictly diagonally dominant: cond < ~3
  return A;
}

TEST(LcpDenseLu, ExchangePivotFollowsItsFormula) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  const int rows = 5, cols = 7;
  Matrix T(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) T(i, j) = u(rng) * ((i + j) % 3 == 0 ? -1.0 : 1.0);
  T(2, 4) = 0.0;  // a zero in the pivot row: that column is skipped
  const int r = 2, c = 1;
  Matrix expected = T;
  const double p = T(r, c);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) {
      if (i == r && j == c) expected(i, j) = 1.0 / p;
      else if (i == r) expected(i, j) = T(r, j) / p;
      else if (j == c) expected(i, j) = -T(i, c) / p;
      else expected(i, j) = T(i, j) - T(i, c) * T(r, j) / p;
    }
  ExchangePivot(T.data(), T.rows(), rows, cols, r, c);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      EXPECT_NEAR(T(i, j), expected(i, j), 4 * kLuEps * (1.0 + std::abs(expected(i, j)))) << i << "," << j;
  // Pivoting back on the same entry restores the tableau.
  ExchangePivot(T.data(), T.rows(), rows, cols, r, c);
  ExchangePivot(T.data(), T.rows(), rows, cols, r, c);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) EXPECT_NEAR(T(i, j), expected(i, j), 1e2 * kLuEps * (1.0 + std::abs(expected(i, j))));
}

TEST(LcpDenseLu, AffineIsMvPlusQ) {
  std::mt19937 rng(3);
  const Matrix M = randomWellConditioned(6, rng);
  Vector q = Vector::LinSpaced(6, -1.0, 1.0), v = Vector::Zero(6), w;
  v[1] = 0.5, v[4] = -2.0;  // mostly zeros, as in contact problems
  Affine(M, q, v, w);
  EXPECT_LE((w - (M * v + q)).lpNorm<Eigen::Infinity>(), 1e2 * kLuEps);
}

TEST(LcpDenseLu, FactorAndSolveAgreeWithEigen) {
  std::mt19937 rng(5);
  for (int n : {1, 2, 3, 5, 8, 12}) {
    const Matrix A = randomWellConditioned(n, rng);
    const Vector b = Vector::LinSpaced(n, 1.0, 2.0);
    Matrix LU = A;
    Eigen::VectorXi perm(n);
    const LuInfo info = LuFactor(LU, perm, kDefaultPivotTolerance);
    ASSERT_FALSE(info.singular) << n;
    Vector x = b;
    LuSolve(LU, perm, x);
    EXPECT_LE((A * x - b).lpNorm<Eigen::Infinity>(), 1e3 * kLuEps * A.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>())
        << n;
    // The determinant's sign matches Eigen's.
    EXPECT_EQ(info.det_sign, A.determinant() > 0 ? 1 : -1) << n;
  }
}

TEST(LcpDenseLu, RankDeficientMatrixIsSingular) {
  Matrix A(3, 3);
  A << 1, 2, 3, 2, 4, 6, 1, 0, 1;  // row 2 = 2 row 1
  Eigen::VectorXi perm(3);
  EXPECT_TRUE(LuFactor(A, perm, kDefaultPivotTolerance).singular);
  // Nearly singular beyond the threshold 1 / (k pivot_tolerance): still singular;
  // comfortably inside it: factored.
  Matrix B = Matrix::Identity(2, 2), C = B;
  B(1, 1) = 1e-17;
  C(1, 1) = 1e-10;
  Eigen::VectorXi perm2(2);
  EXPECT_TRUE(LuFactor(B, perm2, kDefaultPivotTolerance).singular);
  EXPECT_FALSE(LuFactor(C, perm2, kDefaultPivotTolerance).singular);
}

TEST(LcpDenseLu, PrincipalSubsystemSolvesMAlphaAlpha) {
  std::mt19937 rng(9);
  const Matrix M = randomWellConditioned(7, rng);
  const Vector q = Vector::LinSpaced(7, -3.0, 3.0);
  DenseScratch s;
  s.Reserve(7);
  s.index.head(3) << 0, 3, 6;
  const LuInfo info = SolvePrincipal(M, q, s, 3, kDefaultPivotTolerance);
  ASSERT_FALSE(info.singular);
  Matrix Ma(3, 3);
  Vector qa(3);
  for (int a = 0; a < 3; ++a) {
    qa[a] = q[s.index[a]];
    for (int b = 0; b < 3; ++b) Ma(a, b) = M(s.index[a], s.index[b]);
  }
  const Vector x = s.b.head(3);
  EXPECT_LE((Ma * x + qa).lpNorm<Eigen::Infinity>(), 1e3 * kLuEps * (Ma.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>() + 1.0));
}

TEST(LcpDenseLu, PolishingRecoversTheBasicSolutionAndNeverWorsens) {
  // LCP with the solution v = (1, 0, 2): w = M v + q is 0 on the support, > 0 off it.
  Matrix M(3, 3);
  M << 4, 1, 0, 1, 3, 1, 0, 1, 5;
  const Vector v_star = Vector(Eigen::Vector3d(1.0, 0.0, 2.0));
  Vector q = -M * v_star;
  q[1] += 1.0;  // w_1 = 1 > 0
  DenseScratch s;
  Vector w;
  Vector v = v_star;
  v[0] += 1e-6, v[2] -= 3e-7;  // a pivoting method's rounding, exaggerated
  const double before = complementarityResidual(M, q, v);
  const double after = PolishOnSupport(M, q, v, 0.0, s, w, kDefaultPivotTolerance);
  EXPECT_LT(after, before);
  EXPECT_LE((v - v_star).lpNorm<Eigen::Infinity>(), 1e2 * kLuEps * 5.0);
  // Already exact (residual below the threshold): untouched.
  Vector exact = v_star;
  (void)PolishOnSupport(M, q, exact, 1.0, s, w, kDefaultPivotTolerance);
  EXPECT_EQ(exact, v_star);
}

}  // namespace lcp_dense_lu_test
}  // namespace abut::contact::detail
