#include "contact/lcp_murty_pivoting_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

namespace {

// The tableau is stored as  y + U x = t  with U = -T (the convention of
// detail::ExchangePivot), t in column n: n x (n + 1).
struct MurtyScratch {
  Matrix U;
  Vector w;
  std::vector<char> v_basic;  // v_i (not w_i) is basic
  detail::DenseScratch dense;
  void Reserve(Eigen::Index n) {
    if (U.rows() < n) {
      U.resize(n, n + 1);
      v_basic.resize(static_cast<size_t>(n));
    }
  }
};

enum class PivotOutcome { kDone, kNegative, kZero };

// Principal pivot on (i, i): T_ii = -U_ii must be positive for a P-matrix.
PivotOutcome PrincipalPivot(MurtyScratch& s, int n, int i, double zero) {
  const double tii = -s.U(i, i);
  if (std::abs(tii) <= zero || !std::isfinite(tii)) return PivotOutcome::kZero;
  if (tii < 0) return PivotOutcome::kNegative;
  detail::ExchangePivot(s.U.data(), s.U.rows(), n, n + 1, i, i);
  s.v_basic[static_cast<size_t>(i)] ^= 1;
  return PivotOutcome::kDone;
}

}  // namespace

MurtyPivotingSolver::MurtyPivotingSolver() : MurtyPivotingSolver(Options()) {}

std::unique_ptr<LcpSolver> MurtyPivotingSolver::FromParameters(Parameters& p) {
  Options o;
  o.tolerance = p.number("tolerance", o.tolerance);
  p.Check(o.tolerance > 0.0, "tolerance", "a residual tolerance > 0");
  o.max_pivots = p.integer("max_pivots", o.max_pivots);
  p.Check(o.max_pivots >= 1, "max_pivots", "a pivot limit >= 1");
  o.pivot_tolerance = p.number("pivot_tolerance", o.pivot_tolerance);
  p.Check(o.pivot_tolerance >= 0.0 && o.pivot_tolerance <= 1e-3, "pivot_tolerance", "a relative pivot threshold in [0, 1e-3]");
  return std::make_unique<MurtyPivotingSolver>(o);
}

MurtyPivotingSolver::MurtyPivotingSolver(const Options& options) : options_(options) {
  const auto bad = [](const char* field, double value, const char* expected) {
    return InputError("<api> MurtyPivotingSolver", field, fmt::format("{}", value), expected);
  };
  if (!(options_.tolerance > 0.0)) throw bad("tolerance", options_.tolerance, "> 0");
  if (options_.max_pivots < 1) throw bad("max_pivots", options_.max_pivots, ">= 1");
  if (!(options_.pivot_tolerance >= 0.0 && options_.pivot_tolerance <= 1e-3))
    throw bad("pivot_tolerance", options_.pivot_tolerance, "in [0, 1e-3]");
}

void MurtyPivotingSolver::DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
                                  LcpResult& result) const {
  const int n = static_cast<int>(q.size());
  thread_local MurtyScratch s;
  s.Reserve(n);
  auto U = s.U.topLeftCorner(n, n);
  auto t = s.U.col(n).head(n);
  const double zero = options_.pivot_tolerance * std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  const double threshold = options_.tolerance * (1.0 + q.lpNorm<Eigen::Infinity>());
  // Basic values above -feasible count as nonnegative: half the acceptance residual.
  const double feasible = 0.5 * threshold;

  const auto coldStart = [&] {
    U = -M;
    t = q;
    std::fill(s.v_basic.begin(), s.v_basic.begin() + n, 0);
  };
  coldStart();
  result.iterations = 0;
  if (!warm_start.empty()) {
    for (int i = 0; i < n; ++i) {
      if (!warm_start[static_cast<size_t>(i)]) continue;
      ++result.iterations;
      if (PrincipalPivot(s, n, i, zero) != PivotOutcome::kDone) {
        coldStart();
        break;
      }
    }
  }

  LcpStatus status = LcpStatus::kNoConvergence;
  while (true) {
    int i = 0;
    while (i < n && t[i] >= -feasible) ++i;
    if (i == n) {
      status = LcpStatus::kSolved;
      break;
    }
    if (!std::isfinite(t[i])) {
      status = LcpStatus::kSingularPivot;
      break;
    }
    if (result.iterations >= options_.max_pivots) break;
    ++result.iterations;
    const PivotOutcome o = PrincipalPivot(s, n, i, zero);
    if (o == PivotOutcome::kNegative) {
      status = LcpStatus::kNotPMatrix;
      break;
    }
    if (o == PivotOutcome::kZero) {
      status = LcpStatus::kSingularPivot;
      break;
    }
  }
  for (int i = 0; i < n; ++i) result.v[i] = s.v_basic[static_cast<size_t>(i)] ? std::max(0.0, t[i]) : 0.0;
  if (status == LcpStatus::kSolved)
    detail::PolishOnSupport(M, q, result.v, threshold, s.dense, s.w, detail::kDefaultPivotTolerance);
  result.status = status;
}

}  // namespace abut::contact
