// Contract tests run for every LcpSolver (a typed test suite, as Drake's integrator
// tests): random P-matrices agree with complete enumeration; extremes (n = 1,
// degenerate ties, q with zeros, Murty/Bard's example, cond 1e12, no solution);
// warm starts; workspaces reused across sizes.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>

#include "contact/lcp_solver_registry.hpp"
#include "contact/p_matrix.hpp"

namespace abut::contact {
namespace {

// What each method is entitled to: pivoting methods are exact on every P-matrix;
// PGS only converges on symmetric positive definite M and on H-matrices with
// positive diagonal (lcp_pgs_solver.hpp).
template <class S>
struct Traits {
  static constexpr bool kExactOnP = true;
};
template <>
struct Traits<ProjectedGaussSeidelSolver> {
  static constexpr bool kExactOnP = false;
};

template <class S>
class LcpContract : public ::testing::Test {
 protected:
  S solver;
};

using Solvers = ::testing::Types<LemkeSolver, MurtyPivotingSolver, BlockPrincipalPivotingSolver,
                                 ProjectedGaussSeidelSolver, EnumerationSolver>;
TYPED_TEST_SUITE(LcpContract, Solvers);

// Acceptance of every solved result, as the issue states it: residual <= 1e-9 (1 + ||q||).
void expectSolvedWithin(const LcpResult& r, const Vector& q) {
  ASSERT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_TRUE(r.v.allFinite());
  EXPECT_LE(r.residual, 1e-9 * (1.0 + q.lpNorm<Eigen::Infinity>()));
  EXPECT_GE(r.v.minCoeff(), 0.0);
}

// Error bound for comparing two approximate solutions of a P-matrix LCP: with
// F(x) = min(x, M x + q), F(x) - F(y) = (I - D + D M)(x - y) for a diagonal D with
// entries in [0, 1] (min is piecewise linear with slopes summing to 1), so
// ||x - y|| <= c(M) (||F(x)|| + ||F(y)||), c(M) = max_D ||(I - D + D M)^-1||_inf
// (Chen and Xiang, Math. Program. 106, 2006). We take the max over the 2^n
// vertices D and allow a factor 2 for interior D.
double errorBoundConstant(const Matrix& M) {
  const int n = static_cast<int>(M.rows());
  double c = 0.0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    Matrix A = Matrix::Identity(n, n);
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) A.row(i) = M.row(i);
    c = std::max(c, A.inverse().cwiseAbs().rowwise().sum().maxCoeff());
  }
  return 2.0 * c;
}

// The unique solution by enumeration, and the comparison with it.
void expectAgreesWithEnumeration(const LcpSolver& s, const Matrix& M, const Vector& q) {
  const LcpResult ref = EnumerationSolver().Solve(M, q);
  ASSERT_EQ(ref.status, LcpStatus::kSolved);
  const LcpResult r = s.Solve(M, q);
  expectSolvedWithin(r, q);
  const double bound = errorBoundConstant(M) * (r.residual + ref.residual) +
                       8 * 2.2e-16 * (1.0 + ref.v.lpNorm<Eigen::Infinity>());  // + rounding of v itself
  EXPECT_LE((r.v - ref.v).lpNorm<Eigen::Infinity>(), bound) << "n = " << q.size() << "\nM =\n" << M << "\nq = " << q.transpose();
}

Matrix randomMatrix(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = g(rng);
  return A;
}

Vector randomQ(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vector q(n);
  for (int i = 0; i < n; ++i) q[i] = g(rng);
  return q;
}

// Symmetric positive definite: A A^T / n + 0.1 I (eigenvalues >= 0.1).
Matrix randomSpd(int n, std::mt19937& rng) {
  const Matrix A = randomMatrix(n, rng);
  return A * A.transpose() / n + 0.1 * Matrix::Identity(n, n);
}

// Non-symmetric P-matrix whose symmetric part is in general NOT positive
// definite (so P is not implied by definiteness), built from operations that
// preserve P: a unit upper triangular U with entries up to 2 (every principal
// minor 1), a permutation similarity, positive diagonal scalings D1 U D2, and a
// principal pivot transform on a random index set (which makes it dense; the PPT
// of a P-matrix is P, CPS 2009, theorem 4.1.3).
Matrix randomNonsymmetricP(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.5, 2.0);
  Matrix U = Matrix::Identity(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < j; ++i) U(i, j) = 2.0 * u(rng);
  std::vector<int> perm;  // (push_back: GCC 12 warns on vector(size_t(n)) with a signed n)
  for (int i = 0; i < n; ++i) perm.push_back(i);
  std::shuffle(perm.begin(), perm.end(), rng);
  Matrix M(n, n);
  Vector d1(n), d2(n);
  for (int i = 0; i < n; ++i) d1[i] = scale(rng), d2[i] = scale(rng);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = d1[i] * U(perm[static_cast<size_t>(i)], perm[static_cast<size_t>(j)]) * d2[j];
  for (int k = 0; k < n; ++k) {
    if (u(rng) < 0.0) continue;  // pivot on about half the indices
    const double p = M(k, k);
    const Vector col = M.col(k), row = M.row(k).transpose();
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (i != k && j != k) M(i, j) -= col[i] * row[j] / p;
    for (int i = 0; i < n; ++i)
      if (i != k) M(i, k) = col[i] / p, M(k, i) = -row[i] / p;
    M(k, k) = 1.0 / p;
  }
  return M;
}

// Strictly diagonally dominant, positive diagonal, non-symmetric: an H-matrix
// (P, and PGS converges on it).
Matrix randomDiagonallyDominant(int n, std::mt19937& rng) {
  Matrix M = randomMatrix(n, rng);
  for (int i = 0; i < n; ++i) M(i, i) = M.row(i).cwiseAbs().sum() + 0.5;
  return M;
}

TYPED_TEST(LcpContract, OneByOne) {
  Matrix M(1, 1);
  M << 2.0;
  LcpResult r = this->solver.Solve(M, Vector::Constant(1, -3.0));
  expectSolvedWithin(r, Vector::Constant(1, -3.0));
  EXPECT_NEAR(r.v[0], 1.5, 1e-10 * 4);  // tolerance of the solve: 1e-10 (1 + |q|)
  r = this->solver.Solve(M, Vector::Constant(1, 3.0));
  expectSolvedWithin(r, Vector::Constant(1, 3.0));
  EXPECT_EQ(r.v[0], 0.0);
  r = this->solver.Solve(M, Vector::Zero(1));
  expectSolvedWithin(r, Vector::Zero(1));
  EXPECT_EQ(r.v[0], 0.0);
}

TYPED_TEST(LcpContract, NoSolutionIsNeverSolved) {
  // w = -v - 1 < 0 for every v >= 0 (M = -1) and w = -1 (M = 0): infeasible.
  for (double m : {-1.0, 0.0}) {
    const LcpResult r = this->solver.Solve(Matrix::Constant(1, 1, m), Vector::Constant(1, -1.0));
    EXPECT_NE(r.status, LcpStatus::kSolved) << "m = " << m;
  }
  // n = 3: w_1 = -v_0 - 1 < 0 always (Pang's perturbed problem has this shape).
  Matrix M(3, 3);
  M << 1, 0, 0, -1, 1, 0, 0, 0, 1;
  const Vector q = (Vector(3) << 1.0, -1.0, 1.0).finished();
  // M here is P (triangular, unit diagonal): the solution exists, v = (0, 1, 0).
  expectSolvedWithin(this->solver.Solve(M, q), q);
  M(1, 1) = 0.0;  // now w_1 = -v_0 - 1: no solution
  EXPECT_NE(this->solver.Solve(M, q).status, LcpStatus::kSolved);
}

TYPED_TEST(LcpContract, RandomSymmetricPositiveDefiniteAgreesWithEnumeration) {
  std::mt19937 rng(20260101);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Matrix M = randomSpd(n, rng);
      expectAgreesWithEnumeration(this->solver, M, randomQ(n, rng));
    }
}

TYPED_TEST(LcpContract, RandomNonsymmetricPAgreesWithEnumeration) {
  std::mt19937 rng(424242);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Matrix M = randomNonsymmetricP(n, rng);
      ASSERT_TRUE(isPMatrix(M).isP()) << M;  // the generator's claim, checked exactly
      const Vector q = randomQ(n, rng);
      if (Traits<TypeParam>::kExactOnP) {
        expectAgreesWithEnumeration(this->solver, M, q);
      } else {
        const LcpResult r = this->solver.Solve(M, q);  // entitled to fail, not to lie
        EXPECT_TRUE(!r.solved() || r.residual <= 1e-9 * (1.0 + q.lpNorm<Eigen::Infinity>()));
      }
    }
}

TYPED_TEST(LcpContract, RandomDiagonallyDominantAgreesWithEnumeration) {
  std::mt19937 rng(777);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) expectAgreesWithEnumeration(this->solver, randomDiagonallyDominant(n, rng), randomQ(n, rng));
}

TYPED_TEST(LcpContract, DegenerateTiesAndZerosInQ) {
  // M = I + 1 1^T: with q = -1 every ratio of Lemke's first pivot ties and every
  // component is alike; the solution is v = 1/(n+1) (1, ..., 1).
  const int n = 5;
  const Matrix M = Matrix::Identity(n, n) + Matrix::Ones(n, n);
  LcpResult r = this->solver.Solve(M, -Vector::Ones(n));
  expectSolvedWithin(r, -Vector::Ones(n));
  EXPECT_LE((r.v - Vector::Constant(n, 1.0 / (n + 1))).lpNorm<Eigen::Infinity>(), 1e-9);
  // q = 0: v = 0 (degenerate: every basis containing... w = 0 too).
  r = this->solver.Solve(M, Vector::Zero(n));
  expectSolvedWithin(r, Vector::Zero(n));
  EXPECT_EQ(r.v.lpNorm<Eigen::Infinity>(), 0.0);
  // Zeros mixed with ties: q = (0, -1, 0, -1, -2).
  const Vector q = (Vector(n) << 0.0, -1.0, 0.0, -1.0, -2.0).finished();
  expectAgreesWithEnumeration(this->solver, M, q);
  // A degenerate solution: M = I, q = (0, -1): v = (0, 1) with w = (0, 0).
  r = this->solver.Solve(Matrix::Identity(2, 2), (Vector(2) << 0.0, -1.0).finished());
  expectSolvedWithin(r, (Vector(2) << 0.0, -1.0).finished());
  EXPECT_NEAR(r.v[1], 1.0, 1e-10 * 2);
  EXPECT_EQ(r.v[0], 0.0);
}

TYPED_TEST(LcpContract, MurtysCyclingExample) {
  // Murty's example (CPS 2009, section 4.2 / Murty 1988, chapter 4) of the
  // cyclic P-matrix M = [[1,2,0],[0,1,2],[2,0,1]] (det 9, all other minors 1), on
  // which simple principal pivoting rules can cycle; v = (1, 1, 1)/3.
  Matrix M(3, 3);
  M << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  const Vector q = -Vector::Ones(3);
  const LcpResult r = this->solver.Solve(M, q);
  if (!Traits<TypeParam>::kExactOnP) {  // neither symmetric nor an H-matrix: PGS may fail, not lie
    EXPECT_TRUE(!r.solved() || r.residual <= 1e-9 * 2.0);
    return;
  }
  expectSolvedWithin(r, q);
  EXPECT_LE((r.v - Vector::Constant(3, 1.0 / 3.0)).lpNorm<Eigen::Infinity>(), 1e-9);
}

TYPED_TEST(LcpContract, IllConditionedCondition1e12) {
  // M = Q diag(1, 10^-12/7 ... 10^-12) Q^T, condition number 1e12 exactly (by construction).
  const int n = 8;
  std::mt19937 rng(99);
  const Eigen::HouseholderQR<Matrix> qr(randomMatrix(n, rng));
  const Matrix Q = qr.householderQ();
  Vector d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, -12.0 * i / (n - 1));
  const Matrix M = Q * d.asDiagonal() * Q.transpose();
  const Vector q = randomQ(n, rng);
  const LcpResult r = this->solver.Solve(M, q);
  EXPECT_FALSE(r.solved() && !r.v.allFinite());
  EXPECT_TRUE(!r.solved() || r.residual <= 1e-9 * (1.0 + q.lpNorm<Eigen::Infinity>()));
  if (Traits<TypeParam>::kExactOnP) {
    // Pivoting methods end with a backward-stable LU on the support.
    EXPECT_EQ(r.status, LcpStatus::kSolved);
  }
}

TYPED_TEST(LcpContract, WarmStartFromTheSolutionSolves) {
  std::mt19937 rng(5);
  const Matrix M = randomSpd(8, rng);
  const Vector q = randomQ(8, rng);
  const LcpResult cold = this->solver.Solve(M, q);
  expectSolvedWithin(cold, q);
  const LcpResult warm = this->solver.Solve(M, q, cold.active);
  expectSolvedWithin(warm, q);
  EXPECT_LE((warm.v - cold.v).lpNorm<Eigen::Infinity>(), errorBoundConstant(M) * (warm.residual + cold.residual) + 1e-14);
  // A wrong warm start (everything active) must not hurt the answer.
  expectSolvedWithin(this->solver.Solve(M, q, std::vector<bool>(8, true)), q);
}

TYPED_TEST(LcpContract, WorkspacesAreReusedAcrossSizes) {
  std::mt19937 rng(11);
  const Matrix M10 = randomSpd(10, rng), M3 = randomSpd(3, rng);
  const Vector q10 = randomQ(10, rng), q3 = randomQ(3, rng);
  const LcpResult a = this->solver.Solve(M10, q10);
  const LcpResult b = this->solver.Solve(M3, q3);
  const LcpResult c = this->solver.Solve(M10, q10);
  expectSolvedWithin(b, q3);
  EXPECT_EQ(a.v, c.v);  // bitwise: no state leaks between solves
  EXPECT_EQ(a.iterations, c.iterations);
  // The in-place overload gives the same answer.
  LcpResult d;
  this->solver.Solve(M10, q10, {}, d);
  EXPECT_EQ(d.v, a.v);
}

}  // namespace
}  // namespace abut::contact
