#include "contact/p_matrix.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::contact {

const char* toString(PMatrixVerdict verdict) {
  switch (verdict) {
    case PMatrixVerdict::kYes: return "yes";
    case PMatrixVerdict::kNo: return "no";
    case PMatrixVerdict::kUnknown: return "unknown";
  }
  return "unknown";
}

namespace {

// Depth-first Tsatsomeros-Li recursion. buffers[m] holds Schur complements of order m.
class ExactTest {
 public:
  ExactTest(int n, double threshold) : threshold_(threshold), buffers_(static_cast<size_t>(n + 1)) {
    for (int m = 1; m < n; ++m) buffers_[static_cast<size_t>(m)].resize(m, m);
  }

  // A: the current matrix of order m, rows/columns labelled by `labels` (original
  // indices); S the eliminated set, detS its minor. Returns false on a failure.
  bool run(const Eigen::Ref<const Matrix>& A, const std::vector<int>& labels, std::vector<int>& S, double detS) {
    const int m = static_cast<int>(A.rows());
    const double pivot = A(0, 0);
    if (!(pivot > threshold_)) {
      failing_ = S;
      failing_.push_back(labels[0]);
      std::sort(failing_.begin(), failing_.end());
      minor_ = detS * pivot;
      return false;
    }
    if (m == 1) return true;
    const std::vector<int> rest(labels.begin() + 1, labels.end());
    // Delete row/column 0 (a view; its subtree writes buffers of order < m - 1 only).
    if (!run(A.bottomRightCorner(m - 1, m - 1), rest, S, detS)) return false;
    Matrix& B = buffers_[static_cast<size_t>(m - 1)];
    B.noalias() = A.bottomRightCorner(m - 1, m - 1) - A.col(0).tail(m - 1) * (A.row(0).tail(m - 1) / pivot);
    S.push_back(labels[0]);
    const bool ok = run(B, rest, S, detS * pivot);
    S.pop_back();
    return ok;
  }

  std::vector<int> failing_;
  double minor_ = 0.0;

 private:
  double threshold_;
  std::vector<Matrix> buffers_;
};

// Both sufficient tests with a margin: every pivot the exact test would see must
// be above its threshold, or the verdict could differ from the exact one.
//  - Every pivot s = det M(S u r) / det M(S) is x^T M x for x = (-M_SS^-1 m_Sr, 1),
//    |x| >= 1, so s >= lambda_min((M + M^T)/2): factorize sym - threshold I.
//  - For an H-matrix with <M> x >= sigma x (x > 0), the pivots of M are at least
//    those of <M>, which are >= sigma: require sigma = min (<M> x)_i / x_i > threshold.
bool sufficientlyP(const Matrix& M, double threshold, std::string& method) {
  const auto n = M.rows();
  Matrix sym = 0.5 * (M + M.transpose());
  sym.diagonal().array() -= threshold;
  const Eigen::LLT<Matrix> llt(sym);
  if (llt.info() == Eigen::Success && llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0) {
    method = "positive definite symmetric part";
    return true;
  }
  Matrix Z = -M.cwiseAbs();
  Z.diagonal() = M.diagonal().cwiseAbs();
  const Vector x = Z.partialPivLu().solve(Vector::Ones(n));
  if (x.allFinite() && x.minCoeff() > 0.0 && ((Z * x).array() / x.array()).minCoeff() > threshold) {
    method = "H-matrix with positive diagonal";
    return true;
  }
  return false;
}

}  // namespace

PMatrixReport isPMatrix(const Matrix& M, const PMatrixOptions& options) {
  if (M.rows() != M.cols()) throw InputError("<api> isPMatrix", "M", fmt::format("{}x{}", M.rows(), M.cols()), "a square matrix");
  if (!M.allFinite()) throw InputError("<api> isPMatrix", "M", "non-finite entries", "finite entries");
  if (options.exact_max_size < 0 || options.exact_max_size > 24)
    throw InputError("<api> isPMatrix", "exact_max_size", fmt::format("{}", options.exact_max_size), "0..24");
  if (!(options.tolerance >= 0.0 && options.tolerance <= 1e-3))
    throw InputError("<api> isPMatrix", "tolerance", fmt::format("{}", options.tolerance), "in [0, 1e-3]");
  const int n = static_cast<int>(M.rows());
  PMatrixReport report;
  if (n == 0) {
    report.verdict = PMatrixVerdict::kYes;
    report.method = "empty matrix";
    return report;
  }
  const double scale = M.cwiseAbs().maxCoeff();
  const double threshold = options.tolerance * scale;
  const auto fail = [&](std::vector<int> set, double minor, std::string method) {
    report.verdict = PMatrixVerdict::kNo;
    report.failing_set = std::move(set);
    report.failing_minor = minor;
    report.method = std::move(method);
    return report;
  };

  // Order 1 and 2 minors first: the smallest failing set is the clearest diagnostic.
  for (int i = 0; i < n; ++i)
    if (!(M(i, i) > threshold)) return fail({i}, M(i, i), "principal minors of order 1");
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double d = M(i, i) * M(j, j) - M(i, j) * M(j, i);
      if (!(d > threshold * std::max(M(i, i), M(j, j)))) return fail({i, j}, d, "principal minors of order 2");
    }

  // The sufficient tests (O(n^3)) prove "yes" for the common case, a stable
  // structure with monotone laws, and go first: the exact test costs O(2^n n)
  // (about 11 k instructions at the paper scene's n <= 8, against 1-2 k for the
  // Cholesky factor), and a run with event location or adaptive steps asks it of
  // every new step size (1164 times in a 3000-step adaptive run of the paper
  // scene), a city block of every new component (up to 16 pairs: 2^16 nodes).
  // Their margin makes their "yes" the exact test's.
  const auto sufficient = [&] { return sufficientlyP(M, threshold, report.method); };

  if (n <= options.exact_max_size) {
    if (sufficient()) {
      report.verdict = PMatrixVerdict::kYes;
      return report;
    }
    ExactTest test(n, threshold);
    std::vector<int> labels(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) labels[static_cast<size_t>(i)] = i;
    std::vector<int> S;
    if (!test.run(M, labels, S, 1.0)) return fail(test.failing_, test.minor_, "all principal minors");
    report.verdict = PMatrixVerdict::kYes;
    report.method = "all principal minors";
    return report;
  }

  const Eigen::PartialPivLU<Matrix> lu(M);
  const double det = lu.determinant();
  std::vector<int> all(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<size_t>(i)] = i;
  if (!(det > 0.0)) return fail(all, det, "determinant of M");
  if (sufficient()) {
    report.verdict = PMatrixVerdict::kYes;
    return report;
  }
  report.verdict = PMatrixVerdict::kUnknown;
  report.method = fmt::format("n = {} > {}: minors of order <= 2 and det M > 0, but neither a positive definite "
                              "symmetric part nor an H-matrix",
                              n, options.exact_max_size);
  return report;
}

}  // namespace abut::contact
