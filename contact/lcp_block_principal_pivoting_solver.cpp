#include "contact/lcp_block_principal_pivoting_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "contact/lcp_murty_pivoting_solver.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

namespace {

struct BppScratch {
  detail::DenseScratch dense;
  Vector v, w, polish_w;
  std::vector<char> in, previous;  // membership of alpha, and of the previous alpha
  std::vector<int> infeasible;
  std::vector<bool> guess;
  void Reserve(Eigen::Index n) {
    dense.Reserve(n);
    if (v.size() < n) {
      v.resize(n);
      w.resize(n);
      in.resize(static_cast<size_t>(n));
      previous.resize(static_cast<size_t>(n));
      infeasible.reserve(static_cast<size_t>(n));
    }
  }
};

}  // namespace

BlockPrincipalPivotingSolver::BlockPrincipalPivotingSolver() : BlockPrincipalPivotingSolver(Options()) {}

std::unique_ptr<LcpSolver> BlockPrincipalPivotingSolver::FromParameters(Parameters& p) {
  Options o;
  o.tolerance = p.number("tolerance", o.tolerance);
  p.Check(o.tolerance > 0.0, "tolerance", "a residual tolerance > 0");
  o.max_iterations = p.integer("max_iterations", o.max_iterations);
  p.Check(o.max_iterations >= 1, "max_iterations", "an iteration limit >= 1");
  o.max_block_tries = p.integer("max_block_tries", o.max_block_tries);
  p.Check(o.max_block_tries >= 0, "max_block_tries", "an integer >= 0");
  o.murty_fallback = p.boolean("murty_fallback", o.murty_fallback);
  o.pivot_tolerance = p.number("pivot_tolerance", o.pivot_tolerance);
  p.Check(o.pivot_tolerance >= 0.0 && o.pivot_tolerance <= 1e-3, "pivot_tolerance", "a relative pivot threshold in [0, 1e-3]");
  return std::make_unique<BlockPrincipalPivotingSolver>(o);
}

BlockPrincipalPivotingSolver::BlockPrincipalPivotingSolver(const Options& options) : options_(options) {
  const auto bad = [](const char* field, double value, const char* expected) {
    return InputError("<api> BlockPrincipalPivotingSolver", field, fmt::format("{}", value), expected);
  };
  if (!(options_.tolerance > 0.0)) throw bad("tolerance", options_.tolerance, "> 0");
  if (options_.max_iterations < 1) throw bad("max_iterations", options_.max_iterations, ">= 1");
  if (options_.max_block_tries < 0) throw bad("max_block_tries", options_.max_block_tries, ">= 0");
  if (!(options_.pivot_tolerance >= 0.0)) throw bad("pivot_tolerance", options_.pivot_tolerance, ">= 0");
}

namespace {

// v on the basis alpha = {i : s.in[i]} (M_aa v_a = -q_a, v = 0 elsewhere); false
// for a singular or negative-determinant M_aa (status in `bad`). k = |alpha|.
template <class V>
bool SolveBasis(const Matrix& M, const Vector& q, BppScratch& s, int n, double pivot_tolerance, V& v, int& k,
                LcpStatus& bad) {
  k = 0;
  for (int i = 0; i < n; ++i)
    if (s.in[static_cast<size_t>(i)]) s.dense.index[k++] = i;
  v.setZero();
  if (k == 0) return true;
  const detail::LuInfo info = detail::SolvePrincipal(M, q, s.dense, k, pivot_tolerance);
  if (info.singular || info.det_sign < 0) {
    bad = info.singular ? LcpStatus::kSingularPivot : LcpStatus::kNotPMatrix;
    return false;
  }
  for (int r = 0; r < k; ++r) v[s.dense.index[r]] = s.dense.b[r];
  return true;
}

// The indices whose basic value (v on alpha, w off it) is below -feasible (or NaN).
template <class V>
void CollectInfeasible(BppScratch& s, const V& v, const V& w, int n, double feasible) {
  s.infeasible.clear();
  for (int i = 0; i < n; ++i) {
    const double x = s.in[static_cast<size_t>(i)] ? v[i] : w[i];
    if (!(x >= -feasible)) s.infeasible.push_back(i);  // NaN counts as infeasible
  }
}

}  // namespace

void BlockPrincipalPivotingSolver::DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
                                           LcpResult& result) const {
  const int n = static_cast<int>(q.size());
  thread_local BppScratch s;
  s.Reserve(n);
  auto v = s.v.head(n);
  auto w = s.w.head(n);
  const double threshold = options_.tolerance * (1.0 + q.lpNorm<Eigen::Infinity>());
  const double feasible = 0.5 * threshold;  // values above -feasible count as >= 0

  for (int i = 0; i < n; ++i) s.in[static_cast<size_t>(i)] = !warm_start.empty() && warm_start[static_cast<size_t>(i)];
  int best = n + 1;
  int tries = options_.max_block_tries;
  bool last_was_block = false;
  int cursor = 0;  // position in `infeasible` of the index flipped by the last single step
  LcpStatus status = LcpStatus::kNoConvergence;
  result.iterations = 0;

  while (result.iterations < options_.max_iterations) {
    ++result.iterations;
    int k = 0;
    LcpStatus bad_status = LcpStatus::kSingularPivot;
    const bool bad_basis = !SolveBasis(M, q, s, n, options_.pivot_tolerance, v, k, bad_status);
    if (bad_basis) {
      if (result.iterations == 1 && k > 0 && !warm_start.empty()) {
        std::fill(s.in.begin(), s.in.begin() + n, 0);  // a useless warm start: start cold
        continue;
      }
      if (result.iterations == 1 || cursor <= 0) {  // no alternative step left
        status = bad_status;
        break;
      }
      // Undo the step; flip the next candidate of the previous infeasible set alone
      // (after a block step: its largest index; then the next ones down).
      s.in = s.previous;
      cursor = last_was_block ? static_cast<int>(s.infeasible.size()) - 1 : cursor - 1;
      s.in[static_cast<size_t>(s.infeasible[static_cast<size_t>(cursor)])] ^= 1;
      last_was_block = false;
      tries = 0;
      continue;
    }
    w.noalias() = M * v;
    w += q;
    CollectInfeasible(s, v, w, n, feasible);
    const int ninf = static_cast<int>(s.infeasible.size());
    if (ninf == 0) {
      status = LcpStatus::kSolved;
      break;
    }
    if (!v.allFinite()) {
      status = LcpStatus::kSingularPivot;
      break;
    }
    s.previous = s.in;
    if (ninf < best) {
      best = ninf;
      tries = options_.max_block_tries;
      for (int i : s.infeasible) s.in[static_cast<size_t>(i)] ^= 1;
      last_was_block = true;
    } else if (tries > 0) {
      --tries;
      for (int i : s.infeasible) s.in[static_cast<size_t>(i)] ^= 1;
      last_was_block = true;
    } else if (options_.murty_fallback) {
      // Too many block steps without progress: Murty's method (O(n^2) per pivot on its
      // tableau, instead of an LU per single flip here), warm-started from alpha.
      std::vector<bool>& guess = s.guess;
      guess.assign(static_cast<size_t>(n), false);
      for (int i = 0; i < n; ++i) guess[static_cast<size_t>(i)] = s.in[static_cast<size_t>(i)];
      MurtyPivotingSolver::Options mo;
      mo.tolerance = options_.tolerance;
      const int used = result.iterations;
      MurtyPivotingSolver(mo).Solve(M, q, guess, result);
      result.iterations += used;
      return;
    } else {
      cursor = ninf - 1;
      s.in[static_cast<size_t>(s.infeasible[static_cast<size_t>(cursor)])] ^= 1;  // Murty step, largest index
      last_was_block = false;
    }
    if (last_was_block) cursor = ninf;  // a failed block step retries from the largest index
  }
  for (int i = 0; i < n; ++i) result.v[i] = std::max(0.0, v[i]);
  result.status = status;
  if (status == LcpStatus::kSolved)
    detail::PolishOnSupport(M, q, result.v, threshold, s.dense, s.polish_w, detail::kDefaultPivotTolerance);
}

}  // namespace abut::contact
