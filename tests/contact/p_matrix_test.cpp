#include "contact/p_matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace p_matrix_test {

TEST(PMatrix, SmallExactCases) {
  EXPECT_EQ(isPMatrix(Matrix::Identity(3, 3)).verdict, PMatrixVerdict::kYes);
  // Certified by the sufficient test, which goes first at every size.
  EXPECT_EQ(isPMatrix(Matrix::Identity(3, 3)).method, "positive definite symmetric part");
  // Non-symmetric P with a non-definite symmetric part: [[1, -3], [0, 1]] (minors 1, 1, 1).
  Matrix T(2, 2);
  T << 1, -3, 0, 1;
  EXPECT_TRUE(isPMatrix(T).isP());
  // [[1, 2], [2, 1]]: det = -3 < 0, set {0, 1}.
  Matrix A(2, 2);
  A << 1, 2, 2, 1;
  PMatrixReport r = isPMatrix(A);
  EXPECT_EQ(r.verdict, PMatrixVerdict::kNo);
  EXPECT_EQ(r.failing_set, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.failing_minor, -3.0);
  // A zero diagonal entry: the set {1}.
  Matrix Z = Matrix::Identity(3, 3);
  Z(1, 1) = 0.0;
  r = isPMatrix(Z);
  EXPECT_EQ(r.failing_set, (std::vector<int>{1}));
  EXPECT_EQ(r.failing_minor, 0.0);
}

TEST(PMatrix, SofteningPairMatrix) {
  // DESIGN.md section 2: one pair with the crushing law, M = I + w 1 k^T with slope
  // changes k = (k0, -k0 - ks, ks). Its principal minors are
  //   {0}: 1 + w k0, {1}: 1 - w (k0 + ks), {2}: 1 + w ks, {0,1}: 1 - w ks,
  //   {0,2}: 1 + w (k0 + ks), {1,2}: 1 - w k0, {0,1,2}: 1,
  // so M is P iff w (k0 + ks) < 1 (stricter than the 1 - w ks > 0 of the {0,1} minor).
  const double w = 0.01, k0 = 20.0;  // limit: ks < 1/w - k0 = 80
  for (double ks : {50.0, 79.0, 81.0, 200.0}) {
    Vector k(3);
    k << k0, -k0 - ks, ks;
    const Matrix M = Matrix::Identity(3, 3) + w * Vector::Ones(3) * k.transpose();
    const PMatrixReport r = isPMatrix(M);
    if (w * (k0 + ks) < 1.0) {
      EXPECT_EQ(r.verdict, PMatrixVerdict::kYes) << ks;
    } else {
      ASSERT_EQ(r.verdict, PMatrixVerdict::kNo) << ks;
      EXPECT_EQ(r.failing_set, (std::vector<int>{1})) << ks;  // order 1 is reported first
      EXPECT_NEAR(r.failing_minor, 1.0 - w * (k0 + ks), 1e-15 * 4) << ks;
    }
  }
  // A law that softens from the start, k = (0, -ks): M = I + w 1 k^T =
  // [[1, -w ks], [0, 1 - w ks]], not P iff w ks >= 1.
  Matrix M2(2, 2);
  const double ks = 150.0;
  M2 << 1.0, -w * ks, 0.0, 1.0 - w * ks;
  const PMatrixReport r2 = isPMatrix(M2);
  ASSERT_EQ(r2.verdict, PMatrixVerdict::kNo);
  EXPECT_EQ(r2.failing_set, (std::vector<int>{1}));
  EXPECT_NEAR(r2.failing_minor, 1.0 - w * ks, 1e-15 * 4);
}

TEST(PMatrix, FailingMinorOfOrderThreeIsFoundAndExact) {
  // Every diagonal entry and 2x2 minor positive, det < 0: M = [[1, a, 0], [0, 1, a], [a, 0, 1]]
  // has 2x2 minors 1 and det = 1 + a^3; a = -2 gives det = -7, the failing set {0,1,2}.
  Matrix M(3, 3);
  M << 1, -2, 0, 0, 1, -2, -2, 0, 1;
  const PMatrixReport r = isPMatrix(M);
  ASSERT_EQ(r.verdict, PMatrixVerdict::kNo);
  EXPECT_EQ(r.failing_set, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(r.failing_minor, -7.0, 1e-14 * 8);  // products of O(1) pivots: a few eps
  EXPECT_EQ(r.method, "all principal minors");
}

// The principal submatrix M(set, set).
Matrix principal(const Matrix& M, const std::vector<int>& set) {
  Matrix S(set.size(), set.size());
  for (size_t a = 0; a < set.size(); ++a)
    for (size_t b = 0; b < set.size(); ++b) S(a, b) = M(set[a], set[b]);
  return S;
}

// Brute force: every principal minor det M(alpha, alpha) > tol.
bool allPrincipalMinorsAbove(const Matrix& M, double tol) {
  const int n = static_cast<int>(M.rows());
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) idx.push_back(i);
    if (principal(M, idx).determinant() <= tol) return false;
  }
  return true;
}

TEST(PMatrix, ExactAgreesWithBruteForceDeterminants) {
  // Random small matrices: the recursive test against det of every principal submatrix.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int yes = 0, no = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 5;
    Matrix M(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) M(i, j) = u(rng) + (i == j ? 1.2 : 0.0);
    const bool brute = allPrincipalMinorsAbove(M, 1e-13);
    const PMatrixReport r = isPMatrix(M);
    EXPECT_EQ(r.isP(), brute) << M;
    (r.isP() ? yes : no)++;
    if (!r.isP()) {  // the reported minor is the determinant of the reported set
      EXPECT_NEAR(r.failing_minor, principal(M, r.failing_set).determinant(), 1e-12);
    }
  }
  EXPECT_GT(yes, 30);  // both outcomes exercised
  EXPECT_GT(no, 30);
}

// The sufficient tests run before the exact one at every size. The verdict must
// still be the exact one: "yes" only for P-matrices (including P-matrices that
// neither sufficient test certifies: then the exact test decides), "no" with an
// exact failing minor.
TEST(PMatrix, SufficientTestsFirstKeepTheExactVerdict) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int yes = 0, no = 0, by_sufficient = 0, by_exact_yes = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 10;
    Matrix M(n, n);
    // Diagonal shifts from 0.9 to 4: few P (small shift) to most P (large).
    const double shift = 0.9 + 3.1 * ((trial / 10) % 10) / 9.0;  // independent of n
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) M(i, j) = u(rng) * (i < j ? 1.6 : 0.5) + (i == j ? shift : 0.0);
    const bool brute = allPrincipalMinorsAbove(M, 1e-12);
    const PMatrixReport r = isPMatrix(M);
    ASSERT_EQ(r.isP(), brute) << M;
    (r.isP() ? yes : no)++;
    if (r.isP()) (r.method == "all principal minors" ? by_exact_yes : by_sufficient)++;
    if (!r.isP()) {
      EXPECT_NE(r.method.find("principal minors"), std::string::npos) << r.method;
      const Matrix S = principal(M, r.failing_set);
      EXPECT_NEAR(r.failing_minor, S.determinant(), 1e-10 * std::pow(M.cwiseAbs().maxCoeff(), S.rows()));
    }
  }
  EXPECT_GT(no, 10);  // every path exercised
  EXPECT_GT(by_sufficient, 10);
  EXPECT_GT(by_exact_yes, 2);
}

// A P-matrix only within rounding: a 3-cycle -(1 - delta) in the identity has every
// minor of order <= 2 equal to 1, but det of {0, 1, 2} = 1 - (1 - delta)^3 ~ 3 delta,
// below the exact test's threshold. The sufficient tests (tried first) must not
// certify it: the verdict may not depend on the size the block is padded to.
TEST(PMatrix, NearlySingularMinorIsNoAtEverySize) {
  const double delta = 2e-14;
  for (const int n : {3, 8, 9, 12, 16}) {
    Matrix M = Matrix::Identity(n, n);
    M(0, 1) = M(1, 2) = M(2, 0) = -(1.0 - delta);
    const PMatrixReport r = isPMatrix(M);
    ASSERT_EQ(r.verdict, PMatrixVerdict::kNo) << "n = " << n << ": " << r.method;
    EXPECT_EQ(r.failing_set, (std::vector<int>{0, 1, 2})) << "n = " << n;
  }
}

TEST(PMatrix, LargeMatricesBySufficientTests) {
  const int n = 40;
  std::mt19937 rng(8);
  std::normal_distribution<double> g;
  Matrix A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = g(rng);
  // Positive definite symmetric part: A A^T + I plus a skew part.
  const Matrix pd = A * A.transpose() + Matrix::Identity(n, n) + (A - A.transpose());
  PMatrixReport r = isPMatrix(pd);
  EXPECT_EQ(r.verdict, PMatrixVerdict::kYes);
  EXPECT_EQ(r.method, "positive definite symmetric part");
  // Strictly diagonally dominant but with a symmetric part that is not definite:
  // big one-sided off-diagonal entries balanced by the diagonal row-wise.
  // Column 0 carries 0.9 in every row: rows are dominant, but x = (1, -0.45, ...)
  // gives x^T M x = 1 + 39 (0.2025 - 0.405) < 0.
  Matrix dd = Matrix::Identity(n, n);
  for (int i = 1; i < n; ++i) dd(i, 0) = 0.9;
  r = isPMatrix(dd);
  EXPECT_EQ(r.verdict, PMatrixVerdict::kYes);
  EXPECT_EQ(r.method, "H-matrix with positive diagonal");
  // Not P, found by a 2x2 minor even for large n.
  Matrix bad = Matrix::Identity(n, n);
  bad(3, 7) = bad(7, 3) = 2.0;
  r = isPMatrix(bad);
  EXPECT_EQ(r.verdict, PMatrixVerdict::kNo);
  EXPECT_EQ(r.failing_set, (std::vector<int>{3, 7}));
  // Undecided: 13 diagonal copies of Murty's cyclic P-matrix [[1,2,0],[0,1,2],[2,0,1]]
  // (P: minors 1 and 9) whose symmetric part is only semidefinite (all ones per
  // block) and whose comparison matrix has det 1 - 8 < 0 (not an M-matrix): kUnknown.
  Matrix cyc(3, 3);
  cyc << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  Matrix blocks = Matrix::Zero(39, 39);
  for (int b = 0; b < 13; ++b) blocks.block(3 * b, 3 * b, 3, 3) = cyc;
  r = isPMatrix(blocks);
  EXPECT_EQ(r.verdict, PMatrixVerdict::kUnknown);
  PMatrixOptions big;
  big.exact_max_size = 0;
  EXPECT_EQ(isPMatrix(cyc, big).verdict, PMatrixVerdict::kUnknown);
  EXPECT_EQ(isPMatrix(cyc).verdict, PMatrixVerdict::kYes);
  PMatrixOptions exact;
  exact.exact_max_size = 0;
  EXPECT_EQ(isPMatrix(Matrix::Identity(2, 2), exact).method, "positive definite symmetric part");
}

TEST(PMatrix, BadInput) {
  EXPECT_THROW((void)isPMatrix(Matrix::Identity(2, 3)), InputError);
  PMatrixOptions o;
  o.exact_max_size = 30;
  EXPECT_THROW((void)isPMatrix(Matrix::Identity(2, 2), o), InputError);
}

}  // namespace p_matrix_test
}  // namespace abut::contact
