#pragma once
// Small dense kernels shared by the LCP solvers (an implementation detail, not
// part of the user API): LU with partial pivoting of a principal submatrix
// M(alpha, alpha), done in place in grow-only scratch storage so that repeated
// solves of the same size allocate nothing.
//
// Singularity test: a pivot |u_jj| <= pivot_tolerance * k * max|A| counts as zero
// (k the order of A). With pivot_tolerance a few machine epsilons this is the size
// of the rounding error of the elimination itself, so a matrix with condition
// number up to ~1 / (k * pivot_tolerance) is still factored.
#include <vector>

#include "lib/core/types.hpp"

namespace abut::contact::detail {

constexpr double kDefaultPivotTolerance = 4.0 * 2.220446049250313e-16;

// y += a x on raw columns (no aliasing, so the loop vectorises).
inline void Axpy(double a, const double* __restrict x, double* __restrict y, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) y[i] += a * x[i];
}

// Exchange pivot on the tableau  x_B + T x_N = t  (column-major, leading
// dimension ld, `rows` x `cols`, t being one of the columns): the basic variable of
// row r and the nonbasic one of column c trade places. With p = T(r, c):
//   T(i, j) -= T(i, c) T(r, j) / p   (i != r, j != c),   T(r, j) /= p   (j != c),
//   T(i, c) = -T(i, c) / p           (i != r),           T(r, c) = 1 / p.
// Columns with T(r, j) = 0 are skipped. Compiled also for AVX2 and picked at run
// time where the CPU has it (it is the inner loop of Lemke and Murty).
void ExchangePivot(double* T, Eigen::Index ld, int rows, int cols, int r, int c);

// w = M v + q by columns, skipping v_j = 0 (most of v, in contact problems).
inline void Affine(const Matrix& M, const Vector& q, const Vector& v, Vector& w) {
  w = q;
  const Eigen::Index n = q.size();
  for (Eigen::Index j = 0; j < n; ++j)
    if (v[j] != 0.0) Axpy(v[j], M.data() + j * M.rows(), w.data(), n);
}

// Grow-only workspace: capacity() >= every size used so far.
struct DenseScratch {
  Matrix A;               // k x k factor (top-left corner used)
  Vector b;               // right-hand side / solution
  Eigen::VectorXi perm;   // row interchanges of the LU
  Eigen::VectorXi index;  // the subset alpha
  void Reserve(Eigen::Index n) {
    if (A.rows() < n) {
      A.resize(n, n);
      b.resize(n);
      perm.resize(n);
      index.resize(n);
    }
  }
};

struct LuInfo {
  bool singular = false;
  int det_sign = 1;  // sign of det(A) when not singular
};

// In-place LU with partial pivoting of the k x k matrix A (k = A.rows()); perm[j]
// is the row swapped with row j at step j.
LuInfo LuFactor(Eigen::Ref<Matrix> A, Eigen::Ref<Eigen::VectorXi> perm, double pivot_tolerance);

// Solves A x = b in place with the factors of LuFactor.
void LuSolve(const Eigen::Ref<const Matrix>& LU, const Eigen::Ref<const Eigen::VectorXi>& perm, Eigen::Ref<Vector> b);

// Solves M(alpha, alpha) x = -q(alpha) for alpha = s.index.head(k); x is left in
// s.b.head(k). Returns the LU information (x is undefined when singular).
LuInfo SolvePrincipal(const Matrix& M, const Vector& q, DenseScratch& s, int k, double pivot_tolerance);

// Polishing of a pivoting method's answer: if the residual of v exceeds
// `threshold`, re-solves v on its support alpha = {i : v_i > 0} by a fresh LU with
// partial pivoting (backward stable, unlike a long sequence of tableau pivots),
// v(alpha) = -M(alpha,alpha)^-1 q(alpha), negative rounding clipped to 0, and keeps
// the new v only if its residual is smaller. Returns the residual of the v kept.
double PolishOnSupport(const Matrix& M, const Vector& q, Vector& v, double threshold, DenseScratch& s,
                       Vector& w_scratch, double pivot_tolerance);

}  // namespace abut::contact::detail
