#include "contact/active_set_cache.hpp"

namespace abut::contact {

void ActiveSetCache::Remember(const LcpResult& sol) {
  if (!sol.solved()) return;
  const auto n = static_cast<int>(sol.v.size());
  int count = 0;
  for (int i = 0; i < n; ++i) count += sol.v[i] > 0.0;
  bool same = valid_ && static_cast<int>(set_.size()) == count;
  for (int i = 0, k = 0; same && i < n; ++i)
    if (sol.v[i] > 0.0) same = set_[static_cast<size_t>(k++)] == i;
  if (!same) {
    set_.clear();
    for (int i = 0; i < n; ++i)
      if (sol.v[i] > 0.0) set_.push_back(i);
    lu_ready_ = false;
  }
  valid_ = true;
}

bool ActiveSetCache::Try(const Matrix& M, const Vector& q, double tolerance, LcpResult& sol) {
  if (!valid_) return false;
  const auto n = static_cast<int>(q.size());
  const int m = static_cast<int>(set_.size());
  if (!lu_ready_) {
    M_AA_.resize(m, m);
    for (int b = 0; b < m; ++b)
      for (int a = 0; a < m; ++a) M_AA_(a, b) = M(set_[static_cast<size_t>(a)], set_[static_cast<size_t>(b)]);
    if (m > 0) lu_.compute(M_AA_);
    lu_ready_ = true;
    if (m > 0 && !(lu_.rcond() > 1e-12)) {
      valid_ = false;  // a singular block: leave it to the solver
      return false;
    }
  }
  sol.v.setZero(n);
  if (m > 0) {
    q_A_.resize(m);
    for (int a = 0; a < m; ++a) q_A_[a] = -q[set_[static_cast<size_t>(a)]];
    v_A_.noalias() = lu_.solve(q_A_);
    for (int a = 0; a < m; ++a) {
      if (!(v_A_[a] >= 0.0)) return false;
      sol.v[set_[static_cast<size_t>(a)]] = v_A_[a];
    }
  }
  sol.status = LcpStatus::kSolved;
  ValidateLcpSolution(M, q, tolerance, sol);
  if (!sol.solved()) return false;
  sol.iterations = 0;
  // The basis is the set, zero-valued basic variables included (the warm start).
  sol.active.assign(static_cast<size_t>(n), false);
  for (int a = 0; a < m; ++a) sol.active[static_cast<size_t>(set_[static_cast<size_t>(a)])] = true;
  return true;
}

}  // namespace abut::contact
