#include "contact/lcp_dense_lu.hpp"

#include <cmath>

#include "contact/lcp_solver.hpp"

namespace abut::contact::detail {

#if defined(__x86_64__) && defined(__GNUC__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
#define ABUT_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ABUT_KERNEL_CLONES
#endif

namespace {
// Small tableaus: the set-up of vector loops (alias checks, remainders) costs more
// than it saves below ~4 rows.
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-tree-vectorize")))
#endif
void exchangePivotSmall(double* T, Eigen::Index ld, int rows, int cols, int r, int c) {
  double* pc = T + c * ld;
  const double p = pc[r];
  for (int j = 0; j < cols; ++j) {
    if (j == c) continue;
    double* pj = T + j * ld;
    const double f = pj[r] / p;
    if (f == 0.0) continue;
    for (int i = 0; i < rows; ++i) pj[i] -= f * pc[i];
    pj[r] = f;
  }
  const double inv = 1.0 / p;
  for (int i = 0; i < rows; ++i) pc[i] *= -inv;
  pc[r] = inv;
}
}  // namespace

ABUT_KERNEL_CLONES void ExchangePivot(double* T, Eigen::Index ld, int rows, int cols, int r, int c) {
  if (rows <= 4) {
    exchangePivotSmall(T, ld, rows, cols, r, c);
    return;
  }
  double* __restrict pc = T + c * ld;
  const double p = pc[r];
  for (int j = 0; j < cols; ++j) {
    if (j == c) continue;
    double* __restrict pj = T + j * ld;
    const double f = pj[r] / p;
    if (f == 0.0) continue;
    for (int i = 0; i < rows; ++i) pj[i] -= f * pc[i];
    pj[r] = f;
  }
  const double inv = 1.0 / p;
  for (int i = 0; i < rows; ++i) pc[i] *= -inv;
  pc[r] = inv;
}

LuInfo LuFactor(Eigen::Ref<Matrix> A, Eigen::Ref<Eigen::VectorXi> perm, double pivot_tolerance) {
  LuInfo info;
  const Eigen::Index k = A.rows();
  const double scale = A.cwiseAbs().maxCoeff();
  const double threshold = pivot_tolerance * static_cast<double>(k) * scale;
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::Index p = 0;
    const double pivot_abs = A.col(j).tail(k - j).cwiseAbs().maxCoeff(&p);
    p += j;
    perm[j] = static_cast<int>(p);
    if (!(pivot_abs > threshold)) {  // also catches NaN
      info.singular = true;
      return info;
    }
    if (p != j) {
      A.row(j).swap(A.row(p));
      info.det_sign = -info.det_sign;
    }
    const double pivot = A(j, j);
    if (pivot < 0) info.det_sign = -info.det_sign;
    const Eigen::Index r = k - j - 1;
    if (r > 0) {
      A.col(j).tail(r) /= pivot;
      A.bottomRightCorner(r, r).noalias() -= A.col(j).tail(r) * A.row(j).tail(r);
    }
  }
  return info;
}

void LuSolve(const Eigen::Ref<const Matrix>& LU, const Eigen::Ref<const Eigen::VectorXi>& perm, Eigen::Ref<Vector> b) {
  const Eigen::Index k = LU.rows();
  for (Eigen::Index j = 0; j < k; ++j)
    if (perm[j] != j) std::swap(b[j], b[perm[j]]);
  LU.triangularView<Eigen::UnitLower>().solveInPlace(b);
  LU.triangularView<Eigen::Upper>().solveInPlace(b);
}

LuInfo SolvePrincipal(const Matrix& M, const Vector& q, DenseScratch& s, int k, double pivot_tolerance) {
  auto A = s.A.topLeftCorner(k, k);
  for (int c = 0; c < k; ++c) {
    const int jc = s.index[c];
    for (int r = 0; r < k; ++r) A(r, c) = M(s.index[r], jc);
  }
  for (int r = 0; r < k; ++r) s.b[r] = -q[s.index[r]];
  const LuInfo info = LuFactor(A, s.perm.head(k), pivot_tolerance);
  if (!info.singular) LuSolve(A, s.perm.head(k), s.b.head(k));
  return info;
}

double PolishOnSupport(const Matrix& M, const Vector& q, Vector& v, double threshold, DenseScratch& s,
                       Vector& w_scratch, double pivot_tolerance) {
  const Eigen::Index n = q.size();
  s.Reserve(n);
  w_scratch.resize(n);
  Affine(M, q, v, w_scratch);
  const double before = complementarityResidual(v, w_scratch);
  if (before <= threshold) return before;
  int k = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (v[i] > 0) s.index[k++] = static_cast<int>(i);
  if (k == 0) return before;
  const LuInfo info = SolvePrincipal(M, q, s, k, pivot_tolerance);
  if (info.singular || !s.b.head(k).allFinite()) return before;
  // Rare path (only when a pivoting answer misses the tolerance): a temporary is fine.
  Vector full = Vector::Zero(n);
  for (int r = 0; r < k; ++r) full[s.index[r]] = std::max(0.0, s.b[r]);
  Affine(M, q, full, w_scratch);
  const double after = complementarityResidual(full, w_scratch);
  if (after < before) {
    v = full;
    return after;
  }
  return before;
}

}  // namespace abut::contact::detail
