#include "contact/lcp_solver.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

const char* toString(LcpStatus status) {
  switch (status) {
    case LcpStatus::kSolved: return "solved";
    case LcpStatus::kRayTermination: return "ray termination";
    case LcpStatus::kNoConvergence: return "no convergence";
    case LcpStatus::kSingularPivot: return "singular pivot";
    case LcpStatus::kNotPMatrix: return "not P";
    case LcpStatus::kInfeasible: return "infeasible";
    case LcpStatus::kTooLarge: return "too large";
    case LcpStatus::kInaccurate: return "inaccurate";
  }
  return "unknown";
}

double complementarityResidual(const Vector& v, const Vector& w) {
  ABUT_ASSERT(v.size() == w.size(), "v has size {}, w has size {}", v.size(), w.size());
  double r = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double m = std::abs(std::min(v[i], w[i]));
    if (std::isnan(m) || std::isnan(v[i])) return std::numeric_limits<double>::quiet_NaN();
    r = std::max(r, m);
  }
  return r;
}

double complementarityResidual(const Matrix& M, const Vector& q, const Vector& v) {
  if (M.rows() != M.cols() || M.rows() != q.size() || q.size() != v.size())
    throw InputError("<api>", "complementarityResidual", fmt::format("M {}x{}, q {}, v {}", M.rows(), M.cols(), q.size(), v.size()),
                     "M square and q, v of its size");
  const Vector w = M * v + q;
  return complementarityResidual(v, w);
}

namespace {
// The message is only formatted on failure: this runs on every solve.
void CheckInputs(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, const LcpSolver& solver) {
  if (M.rows() == M.cols() && q.size() == M.rows() &&
      (warm_start.empty() || static_cast<Eigen::Index>(warm_start.size()) == q.size()) && M.allFinite() &&
      q.allFinite())
    return;
  const std::string source = fmt::format("<api> LcpSolver({})", solver.name());
  if (M.rows() != M.cols())
    throw InputError(source, "M", fmt::format("{}x{}", M.rows(), M.cols()), "a square matrix");
  if (q.size() != M.rows())
    throw InputError(source, "q", fmt::format("size {}", q.size()), fmt::format("size {} (the order of M)", M.rows()));
  if (!warm_start.empty() && static_cast<Eigen::Index>(warm_start.size()) != q.size())
    throw InputError(source, "warm_start", fmt::format("size {}", warm_start.size()),
                     fmt::format("empty or size {}", q.size()));
  if (!M.allFinite()) {
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      for (Eigen::Index i = 0; i < M.rows(); ++i)
        if (!std::isfinite(M(i, j)))
          throw InputError(source, fmt::format("M({},{})", i, j), fmt::format("{}", M(i, j)), "a finite number");
  }
  if (!q.allFinite()) {
    for (Eigen::Index i = 0; i < q.size(); ++i)
      if (!std::isfinite(q[i])) throw InputError(source, fmt::format("q({})", i), fmt::format("{}", q[i]), "a finite number");
  }
}
}  // namespace

void ValidateLcpSolution(const Matrix& M, const Vector& q, double tolerance, LcpResult& result) {
  const Eigen::Index n = q.size();
  ABUT_ASSERT(M.rows() == n && M.cols() == n && result.v.size() == n, "M {}x{}, q {}, v {}", M.rows(), M.cols(), n,
              result.v.size());
  result.w.resize(n);
  result.active.resize(static_cast<size_t>(n));
  const bool finite = result.v.allFinite();
  if (finite) {
    detail::Affine(M, q, result.v, result.w);
  } else {
    result.w.noalias() = M * result.v;  // propagates the non-finite entries
    result.w += q;
  }
  result.residual = finite ? complementarityResidual(result.v, result.w) : std::numeric_limits<double>::quiet_NaN();
  for (Eigen::Index i = 0; i < n; ++i) result.active[static_cast<size_t>(i)] = finite && result.v[i] > 0.0;
  if (result.status == LcpStatus::kSolved) {
    const double scale = 1.0 + q.lpNorm<Eigen::Infinity>();
    if (!finite || !(result.residual <= tolerance * scale)) result.status = LcpStatus::kInaccurate;
  }
}

LcpResult LcpSolver::Solve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start) const {
  LcpResult result;
  Solve(M, q, warm_start, result);
  return result;
}

void LcpSolver::Solve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
                      LcpResult& result) const {
  CheckInputs(M, q, warm_start, *this);
  const Eigen::Index n = q.size();
  result.v.resize(n);
  result.w.resize(n);
  result.active.resize(static_cast<size_t>(n));
  result.iterations = 0;
  result.status = LcpStatus::kNoConvergence;
  if (n == 0) {
    result.status = LcpStatus::kSolved;
    result.residual = 0.0;
    return;
  }
  DoSolve(M, q, warm_start, result);
  ABUT_ASSERT(result.v.size() == n, "{} returned v of size {} for n = {}", name(), result.v.size(), n);
  ValidateLcpSolution(M, q, tolerance(), result);
}

}  // namespace abut::contact
