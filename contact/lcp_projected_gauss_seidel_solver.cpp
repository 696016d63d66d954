#include "contact/lcp_projected_gauss_seidel_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

namespace {
struct PgsScratch {
  detail::DenseScratch dense;
  Vector w, inv_diag;
  void Reserve(Eigen::Index n) {
    dense.Reserve(n);
    if (w.size() < n) {
      w.resize(n);
      inv_diag.resize(n);
    }
  }
};
// The running w drifts from M v + q by rounding; recompute it this often.
constexpr int kRefreshSweeps = 64;
}  // namespace

ProjectedGaussSeidelSolver::ProjectedGaussSeidelSolver() : ProjectedGaussSeidelSolver(Options()) {}

std::unique_ptr<LcpSolver> ProjectedGaussSeidelSolver::FromParameters(Parameters& p) {
  Options o;
  o.relaxation = p.number("relaxation", o.relaxation);
  p.Check(o.relaxation > 0.0 && o.relaxation < 2.0, "relaxation", "a relaxation factor in (0, 2)");
  o.tolerance = p.number("tolerance", o.tolerance);
  p.Check(o.tolerance > 0.0, "tolerance", "a residual tolerance > 0");
  o.max_sweeps = p.integer("max_sweeps", o.max_sweeps);
  p.Check(o.max_sweeps >= 1, "max_sweeps", "a sweep limit >= 1");
  return std::make_unique<ProjectedGaussSeidelSolver>(o);
}

ProjectedGaussSeidelSolver::ProjectedGaussSeidelSolver(const Options& options) : options_(options) {
  const auto bad = [](const char* field, double value, const char* expected) {
    return InputError("<api> ProjectedGaussSeidelSolver", field, fmt::format("{}", value), expected);
  };
  if (!(options_.relaxation > 0.0 && options_.relaxation < 2.0))
    throw bad("relaxation", options_.relaxation, "in (0, 2)");
  if (!(options_.tolerance > 0.0)) throw bad("tolerance", options_.tolerance, "> 0");
  if (options_.max_sweeps < 1) throw bad("max_sweeps", options_.max_sweeps, ">= 1");
}

void ProjectedGaussSeidelSolver::DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
                                         LcpResult& result) const {
  const int n = static_cast<int>(q.size());
  thread_local PgsScratch s;
  s.Reserve(n);
  result.iterations = 0;
  Vector& v = result.v;
  auto w = s.w.head(n);
  auto inv_diag = s.inv_diag.head(n);
  for (int i = 0; i < n; ++i) {
    if (!(M(i, i) > 0.0)) {
      v.setZero();
      result.status = LcpStatus::kNotPMatrix;
      return;
    }
    inv_diag[i] = options_.relaxation / M(i, i);
  }

  v.setZero();
  int k = 0;
  for (int i = 0; i < static_cast<int>(warm_start.size()); ++i)
    if (warm_start[static_cast<size_t>(i)]) s.dense.index[k++] = i;
  if (k > 0 && !detail::SolvePrincipal(M, q, s.dense, k, detail::kDefaultPivotTolerance).singular)
    for (int r = 0; r < k; ++r) v[s.dense.index[r]] = std::max(0.0, s.dense.b[r]);
  if (!v.allFinite()) v.setZero();

  const double stop = 0.5 * options_.tolerance * (1.0 + q.lpNorm<Eigen::Infinity>());
  w.noalias() = M * v;
  w += q;
  if (complementarityResidual(v, w) <= stop) {
    result.status = LcpStatus::kSolved;
    return;
  }
  result.status = LcpStatus::kNoConvergence;
  while (result.iterations < options_.max_sweeps) {
    ++result.iterations;
    for (int i = 0; i < n; ++i) {
      const double vi = std::max(0.0, v[i] - inv_diag[i] * w[i]);
      const double dv = vi - v[i];
      if (dv != 0.0) {
        w += dv * M.col(i);
        v[i] = vi;
      }
    }
    if (result.iterations % kRefreshSweeps == 0) {
      w.noalias() = M * v;
      w += q;
    }
    const double r = complementarityResidual(v, w);
    if (!std::isfinite(r)) break;  // diverged
    if (r <= stop) {
      result.status = LcpStatus::kSolved;
      break;
    }
  }
}

}  // namespace abut::contact
