#pragma once
// The contract every contact::LcpSolver (contact/lcp_solver.hpp) passes, as a
// typed, parameterised GoogleTest suite that a user's own solver can instantiate:
//
//   struct MySolverCase {
//     static constexpr const char* kName = "mine";
//     static std::unique_ptr<abut::contact::LcpSolver> make() { return std::make_unique<MySolver>(); }
//     static constexpr bool kExactOnP = true;       // solves every P-matrix LCP (pivoting methods)
//     static constexpr bool kIsReference = false;   // true only for complete enumeration itself
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, LcpSolverContract, ::testing::Types<MySolverCase>);
//
// (in namespace abut::contracts, or with that namespace's names in scope). Every
// answer is checked by the complementarity conditions themselves (v >= 0,
// w = M v + q >= 0, v^T w = 0, recomputed here from M and q); a solver other than
// the reference is in addition compared with complete enumeration (the unique
// solution of a P-matrix LCP), with the error bound of Chen and Xiang. The checks
// are predicates (::testing::AssertionResult), so a test can show that a broken
// solver fails them (tests/contact/lcp_contract_test.cpp).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "contact/lcp_enumeration_solver.hpp"
#include "contact/lcp_solver.hpp"
#include "contact/p_matrix.hpp"

namespace abut::contracts {
namespace lcp {

using contact::LcpResult;
using contact::LcpSolver;
using contact::LcpStatus;

// The acceptance of every solved result: residual <= 1e-9 (1 + ||q||_inf).
inline double acceptance(const Vector& q) { return 1e-9 * (1.0 + q.lpNorm<Eigen::Infinity>()); }

// v solves LCP(M, q) within `tol`: finite, v >= -tol, w = M v + q >= -tol and
// |min(v_i, w_i)| <= tol, all recomputed from (M, q) (nothing of the solver's
// own bookkeeping is trusted).
inline ::testing::AssertionResult isSolution(const Matrix& M, const Vector& q, const Vector& v, double tol) {
  if (v.size() != q.size()) return ::testing::AssertionFailure() << "v has size " << v.size() << ", q " << q.size();
  if (!v.allFinite()) return ::testing::AssertionFailure() << "v is not finite: " << v.transpose();
  const Vector w = M * v + q;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (v[i] < -tol || w[i] < -tol || std::abs(std::min(v[i], w[i])) > tol)
      return ::testing::AssertionFailure() << "row " << i << ": v = " << v[i] << ", w = " << w[i]
                                           << " (tolerance " << tol << ")";
  }
  return ::testing::AssertionSuccess();
}

// A result claimed solved, whose v solves the LCP by the conditions above within
// the acceptance, with the reported w and residual consistent with v.
inline ::testing::AssertionResult solvedWithin(const LcpResult& r, const Matrix& M, const Vector& q) {
  if (r.status != LcpStatus::kSolved) return ::testing::AssertionFailure() << "status " << contact::toString(r.status);
  if (auto ok = isSolution(M, q, r.v, acceptance(q)); !ok) return ok;
  if (!(r.residual <= acceptance(q)))
    return ::testing::AssertionFailure() << "reported residual " << r.residual << " > " << acceptance(q);
  if (r.v.minCoeff() < 0.0) return ::testing::AssertionFailure() << "v has a negative entry: " << r.v.transpose();
  return ::testing::AssertionSuccess();
}

// A result is never a lie: either not solved, or solved within the acceptance.
inline ::testing::AssertionResult solvedOrSaysNot(const LcpResult& r, const Matrix& M, const Vector& q) {
  if (!r.solved()) return ::testing::AssertionSuccess();
  return solvedWithin(r, M, q);
}

// Error bound for comparing two approximate solutions of a P-matrix LCP: with
// F(x) = min(x, M x + q), F(x) - F(y) = (I - D + D M)(x - y) for a diagonal D with
// entries in [0, 1] (min is piecewise linear with slopes summing to 1), so
// ||x - y|| <= c(M) (||F(x)|| + ||F(y)||), c(M) = max_D ||(I - D + D M)^-1||_inf
// (Chen and Xiang, Math. Program. 106, 2006). We take the max over the 2^n
// vertices D and allow a factor 2 for interior D.
inline double errorBoundConstant(const Matrix& M) {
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

// The solver's answer solves the LCP and agrees with the unique solution found by
// complete enumeration (for a solver that is not enumeration itself).
inline ::testing::AssertionResult agreesWithEnumeration(const LcpSolver& s, const Matrix& M, const Vector& q) {
  const LcpResult ref = contact::EnumerationSolver().Solve(M, q);
  if (auto ok = solvedWithin(ref, M, q); !ok) return ::testing::AssertionFailure() << "enumeration: " << ok.message();
  const LcpResult r = s.Solve(M, q);
  if (auto ok = solvedWithin(r, M, q); !ok) return ok;
  const double bound = errorBoundConstant(M) * (r.residual + ref.residual) +
                       8 * 2.2e-16 * (1.0 + ref.v.lpNorm<Eigen::Infinity>());  // + rounding of v itself
  const double diff = (r.v - ref.v).lpNorm<Eigen::Infinity>();
  if (diff > bound) {
    std::ostringstream os;
    os << "|v - v_enum| = " << diff << " > " << bound << " (n = " << q.size() << ")\nM =\n" << M << "\nq = " << q.transpose();
    return ::testing::AssertionFailure() << os.str();
  }
  return ::testing::AssertionSuccess();
}

// The check of a random P-matrix case: the reference by the conditions alone, any
// other solver also against enumeration.
template <class Case>
::testing::AssertionResult solvesPCase(const LcpSolver& s, const Matrix& M, const Vector& q) {
  if constexpr (Case::kIsReference) return solvedWithin(s.Solve(M, q), M, q);
  else return agreesWithEnumeration(s, M, q);
}

inline Matrix randomMatrix(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = g(rng);
  return A;
}

inline Vector randomQ(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vector q(n);
  for (int i = 0; i < n; ++i) q[i] = g(rng);
  return q;
}

// Symmetric positive definite: A A^T / n + 0.1 I (eigenvalues >= 0.1).
inline Matrix randomSpd(int n, std::mt19937& rng) {
  const Matrix A = randomMatrix(n, rng);
  return A * A.transpose() / n + 0.1 * Matrix::Identity(n, n);
}

// Non-symmetric P-matrix whose symmetric part is in general NOT positive
// definite (so P is not implied by definiteness), built from operations that
// preserve P: a unit upper triangular U with entries up to 2 (every principal
// minor 1), a permutation similarity, positive diagonal scalings D1 U D2, and a
// principal pivot transform on a random index set (which makes it dense; the PPT
// of a P-matrix is P, CPS 2009, theorem 4.1.3).
inline Matrix randomNonsymmetricP(int n, std::mt19937& rng) {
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
inline Matrix randomDiagonallyDominant(int n, std::mt19937& rng) {
  Matrix M = randomMatrix(n, rng);
  for (int i = 0; i < n; ++i) M(i, i) = M.row(i).cwiseAbs().sum() + 0.5;
  return M;
}

}  // namespace lcp

template <class Case>
class LcpSolverContract : public ::testing::Test {
 protected:
  std::unique_ptr<contact::LcpSolver> owned_ = Case::make();
  const contact::LcpSolver& solver = *owned_;
};

TYPED_TEST_SUITE_P(LcpSolverContract);

TYPED_TEST_P(LcpSolverContract, OneByOne) {
  using namespace lcp;
  const Matrix M = Matrix::Constant(1, 1, 2.0);
  for (double q0 : {-3.0, 3.0, 0.0}) {
    const Vector q = Vector::Constant(1, q0);
    const LcpResult r = this->solver.Solve(M, q);
    EXPECT_TRUE(solvedWithin(r, M, q)) << "q = " << q0;
    if (!r.solved()) continue;
    if (q0 >= 0.0) {
      EXPECT_EQ(r.v[0], 0.0);  // v = 0 exactly: nothing to solve for
    } else {
      EXPECT_NEAR(r.v[0], -q0 / 2.0, 1e-10 * (1.0 + std::abs(q0)));  // the solve's tolerance
    }
  }
}

TYPED_TEST_P(LcpSolverContract, NoSolutionIsNeverSolved) {
  // w = -v - 1 < 0 for every v >= 0 (M = -1) and w = -1 (M = 0): infeasible.
  for (double m : {-1.0, 0.0}) {
    const contact::LcpResult r = this->solver.Solve(Matrix::Constant(1, 1, m), Vector::Constant(1, -1.0));
    EXPECT_NE(r.status, contact::LcpStatus::kSolved) << "m = " << m;
  }
  Matrix M(3, 3);
  M << 1, 0, 0, -1, 1, 0, 0, 0, 1;
  const Vector q = (Vector(3) << 1.0, -1.0, 1.0).finished();
  // M here is P (triangular, unit diagonal): the solution exists, v = (0, 1, 0).
  EXPECT_TRUE(lcp::solvedWithin(this->solver.Solve(M, q), M, q));
  M(1, 1) = 0.0;  // now w_1 = -v_0 - 1: no solution
  EXPECT_NE(this->solver.Solve(M, q).status, contact::LcpStatus::kSolved);
}

TYPED_TEST_P(LcpSolverContract, RandomSymmetricPositiveDefinite) {
  std::mt19937 rng(20260101);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Matrix M = lcp::randomSpd(n, rng);
      const Vector q = lcp::randomQ(n, rng);
      EXPECT_TRUE(lcp::solvesPCase<TypeParam>(this->solver, M, q));
    }
}

TYPED_TEST_P(LcpSolverContract, RandomNonsymmetricP) {
  std::mt19937 rng(424242);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Matrix M = lcp::randomNonsymmetricP(n, rng);
      ASSERT_TRUE(contact::isPMatrix(M).isP()) << M;  // the generator's claim, checked exactly
      const Vector q = lcp::randomQ(n, rng);
      if (TypeParam::kExactOnP) {
        EXPECT_TRUE(lcp::solvesPCase<TypeParam>(this->solver, M, q));
      } else {
        EXPECT_TRUE(lcp::solvedOrSaysNot(this->solver.Solve(M, q), M, q));  // entitled to fail, not to lie
      }
    }
}

TYPED_TEST_P(LcpSolverContract, RandomDiagonallyDominant) {
  std::mt19937 rng(777);
  for (int n = 1; n <= 10; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Matrix M = lcp::randomDiagonallyDominant(n, rng);
      const Vector q = lcp::randomQ(n, rng);
      EXPECT_TRUE(lcp::solvesPCase<TypeParam>(this->solver, M, q));
    }
}

TYPED_TEST_P(LcpSolverContract, DegenerateTiesAndZerosInQ) {
  // M = I + 1 1^T: with q = -1 every ratio of Lemke's first pivot ties and every
  // component is alike; the solution is v = 1/(n+1) (1, ..., 1).
  const int n = 5;
  const Matrix M = Matrix::Identity(n, n) + Matrix::Ones(n, n);
  contact::LcpResult r = this->solver.Solve(M, -Vector::Ones(n));
  ASSERT_TRUE(lcp::solvedWithin(r, M, -Vector::Ones(n)));
  EXPECT_LE((r.v - Vector::Constant(n, 1.0 / (n + 1))).lpNorm<Eigen::Infinity>(), 1e-9);
  // q = 0: v = 0 (degenerate: w = 0 too).
  r = this->solver.Solve(M, Vector::Zero(n));
  ASSERT_TRUE(lcp::solvedWithin(r, M, Vector::Zero(n)));
  EXPECT_EQ(r.v.lpNorm<Eigen::Infinity>(), 0.0);
  // Zeros mixed with ties: q = (0, -1, 0, -1, -2).
  const Vector q = (Vector(n) << 0.0, -1.0, 0.0, -1.0, -2.0).finished();
  EXPECT_TRUE(lcp::solvesPCase<TypeParam>(this->solver, M, q));
  // A degenerate solution: M = I, q = (0, -1): v = (0, 1) with w = (0, 0).
  const Matrix I2 = Matrix::Identity(2, 2);
  const Vector q2 = (Vector(2) << 0.0, -1.0).finished();
  r = this->solver.Solve(I2, q2);
  ASSERT_TRUE(lcp::solvedWithin(r, I2, q2));
  EXPECT_NEAR(r.v[1], 1.0, 1e-10 * 2);
  EXPECT_EQ(r.v[0], 0.0);
}

TYPED_TEST_P(LcpSolverContract, MurtysCyclingExample) {
  // Murty's example (CPS 2009, section 4.2 / Murty 1988, chapter 4) of the
  // cyclic P-matrix M = [[1,2,0],[0,1,2],[2,0,1]] (det 9, all other minors 1), on
  // which simple principal pivoting rules can cycle; v = (1, 1, 1)/3.
  Matrix M(3, 3);
  M << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  const Vector q = -Vector::Ones(3);
  const contact::LcpResult r = this->solver.Solve(M, q);
  if (!TypeParam::kExactOnP) {  // neither symmetric nor an H-matrix: PGS may fail, not lie
    EXPECT_TRUE(lcp::solvedOrSaysNot(r, M, q));
    return;
  }
  ASSERT_TRUE(lcp::solvedWithin(r, M, q));
  EXPECT_LE((r.v - Vector::Constant(3, 1.0 / 3.0)).lpNorm<Eigen::Infinity>(), 1e-9);
}

TYPED_TEST_P(LcpSolverContract, IllConditionedCondition1e12) {
  // M = Q diag(1, 10^-12/7 ... 10^-12) Q^T, condition number 1e12 exactly (by construction).
  const int n = 8;
  std::mt19937 rng(99);
  const Eigen::HouseholderQR<Matrix> qr(lcp::randomMatrix(n, rng));
  const Matrix Q = qr.householderQ();
  Vector d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, -12.0 * i / (n - 1));
  const Matrix M = Q * d.asDiagonal() * Q.transpose();
  const Vector q = lcp::randomQ(n, rng);
  const contact::LcpResult r = this->solver.Solve(M, q);
  EXPECT_TRUE(lcp::solvedOrSaysNot(r, M, q));
  // Pivoting methods end with a backward-stable LU on the support.
  if (TypeParam::kExactOnP) {
    EXPECT_EQ(r.status, contact::LcpStatus::kSolved);
  }
}

TYPED_TEST_P(LcpSolverContract, WarmStartFromTheSolutionSolves) {
  std::mt19937 rng(5);
  const Matrix M = lcp::randomSpd(8, rng);
  const Vector q = lcp::randomQ(8, rng);
  const contact::LcpResult cold = this->solver.Solve(M, q);
  ASSERT_TRUE(lcp::solvedWithin(cold, M, q));
  const contact::LcpResult warm = this->solver.Solve(M, q, cold.active);
  ASSERT_TRUE(lcp::solvedWithin(warm, M, q));
  EXPECT_LE((warm.v - cold.v).lpNorm<Eigen::Infinity>(),
            lcp::errorBoundConstant(M) * (warm.residual + cold.residual) + 1e-14);
  // A wrong warm start (everything active) must not hurt the answer.
  EXPECT_TRUE(lcp::solvedWithin(this->solver.Solve(M, q, std::vector<bool>(8, true)), M, q));
}

TYPED_TEST_P(LcpSolverContract, WorkspacesAreReusedAcrossSizes) {
  std::mt19937 rng(11);
  const Matrix M10 = lcp::randomSpd(10, rng), M3 = lcp::randomSpd(3, rng);
  const Vector q10 = lcp::randomQ(10, rng), q3 = lcp::randomQ(3, rng);
  const contact::LcpResult a = this->solver.Solve(M10, q10);
  const contact::LcpResult b = this->solver.Solve(M3, q3);
  const contact::LcpResult c = this->solver.Solve(M10, q10);
  EXPECT_TRUE(lcp::solvedWithin(b, M3, q3));
  EXPECT_EQ(a.v, c.v);  // bitwise: no state leaks between solves
  EXPECT_EQ(a.iterations, c.iterations);
  // The in-place overload gives the same answer.
  contact::LcpResult d;
  this->solver.Solve(M10, q10, {}, d);
  EXPECT_EQ(d.v, a.v);
}

REGISTER_TYPED_TEST_SUITE_P(LcpSolverContract, OneByOne, NoSolutionIsNeverSolved, RandomSymmetricPositiveDefinite,
                            RandomNonsymmetricP, RandomDiagonallyDominant, DegenerateTiesAndZerosInQ,
                            MurtysCyclingExample, IllConditionedCondition1e12, WarmStartFromTheSolutionSolves,
                            WorkspacesAreReusedAcrossSizes);

}  // namespace abut::contracts
