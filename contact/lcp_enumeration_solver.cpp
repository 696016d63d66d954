#include "contact/lcp_enumeration_solver.hpp"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "contact/lcp_lemke_solver.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

namespace {

void CheckOptions(const EnumerationSolver::Options& o) {
  if (!(o.tolerance > 0.0))
    throw InputError("<api> EnumerationSolver", "tolerance", fmt::format("{}", o.tolerance), "> 0");
  if (o.max_size < 1 || o.max_size > 24)
    throw InputError("<api> EnumerationSolver", "max_size", fmt::format("{}", o.max_size), "1..24");
  if (!(o.pivot_tolerance >= 0.0))
    throw InputError("<api> EnumerationSolver", "pivot_tolerance", fmt::format("{}", o.pivot_tolerance), ">= 0");
}

struct EnumScratch {
  detail::DenseScratch dense;
  Vector v, w;
};

// Visits every subset alpha (as a bit mask, in increasing order) whose basic
// solution satisfies the residual tolerance; `visit(mask, v)` returns true to stop.
// Returns the number of singular subsets skipped; `tried` counts subsets examined.
template <class Visit>
int forEachBasicSolution(const Matrix& M, const Vector& q, const EnumerationSolver::Options& o, EnumScratch& s,
                         int& tried, Visit&& visit) {
  const int n = static_cast<int>(q.size());
  const double threshold = o.tolerance * (1.0 + q.lpNorm<Eigen::Infinity>());
  s.dense.Reserve(n);
  s.v.resize(n);
  s.w.resize(n);
  int singular = 0;
  tried = 0;
  const std::uint32_t count = std::uint32_t{1} << n;
  for (std::uint32_t mask = 0; mask < count; ++mask) {
    ++tried;
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (mask & (std::uint32_t{1} << i)) s.dense.index[k++] = i;
    s.v.setZero();
    if (k > 0) {
      const detail::LuInfo info = detail::SolvePrincipal(M, q, s.dense, k, o.pivot_tolerance);
      if (info.singular) {
        ++singular;
        continue;
      }
      bool sign_ok = true;
      for (int r = 0; r < k && sign_ok; ++r) sign_ok = s.dense.b[r] >= -threshold;
      if (!sign_ok) continue;
      for (int r = 0; r < k; ++r) s.v[s.dense.index[r]] = std::max(0.0, s.dense.b[r]);
    }
    // Cheap test on the complement before the full residual.
    bool rest_ok = true;
    for (int i = 0; i < n && rest_ok; ++i) {
      if (mask & (std::uint32_t{1} << i)) continue;
      rest_ok = q[i] + M.row(i).dot(s.v) >= -threshold;
    }
    if (!rest_ok) continue;
    s.w.noalias() = M * s.v;
    s.w += q;
    if (!(complementarityResidual(s.v, s.w) <= threshold)) continue;
    if (visit(mask, s.v)) break;
  }
  return singular;
}

}  // namespace

EnumerationSolver::EnumerationSolver() : EnumerationSolver(Options()) {}

std::unique_ptr<LcpSolver> EnumerationSolver::FromParameters(Parameters& p) {
  Options o;
  o.tolerance = p.number("tolerance", o.tolerance);
  p.Check(o.tolerance > 0.0, "tolerance", "a residual tolerance > 0");
  o.max_size = p.integer("max_size", o.max_size);
  p.Check(o.max_size >= 1 && o.max_size <= 24, "max_size", "an order limit in [1, 24]");
  o.pivot_tolerance = p.number("pivot_tolerance", o.pivot_tolerance);
  p.Check(o.pivot_tolerance >= 0.0 && o.pivot_tolerance <= 1e-3, "pivot_tolerance", "a relative pivot threshold in [0, 1e-3]");
  return std::make_unique<EnumerationSolver>(o);
}

EnumerationSolver::EnumerationSolver(const Options& options) : options_(options) { CheckOptions(options_); }

void EnumerationSolver::DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>&, LcpResult& result) const {
  const Eigen::Index n = q.size();
  result.v.setZero();
  if (n > options_.max_size) {
    result.status = LcpStatus::kTooLarge;
    return;
  }
  thread_local EnumScratch scratch;
  bool found = false;
  int tried = 0;
  const int singular = forEachBasicSolution(M, q, options_, scratch, tried, [&](std::uint32_t, const Vector& v) {
    result.v = v;
    found = true;
    return true;
  });
  result.iterations = tried;
  if (found) {
    result.status = LcpStatus::kSolved;
  } else if (singular == 0) {
    // Every support has a nonsingular principal submatrix, so every solution is basic.
    result.status = LcpStatus::kInfeasible;
  } else {
    result.status = isProvenInfeasible(M, q) ? LcpStatus::kInfeasible : LcpStatus::kSingularPivot;
  }
}

LcpEnumeration enumerateLcpSolutions(const Matrix& M, const Vector& q, const EnumerationSolver::Options& options) {
  CheckOptions(options);
  if (M.rows() != M.cols() || M.rows() != q.size())
    throw InputError("<api> enumerateLcpSolutions", "M, q", fmt::format("M {}x{}, q {}", M.rows(), M.cols(), q.size()),
                     "M square and q of its order");
  if (q.size() > options.max_size)
    throw InputError("<api> enumerateLcpSolutions", "n", fmt::format("{}", q.size()),
                     fmt::format("<= max_size = {}", options.max_size));
  LcpEnumeration out;
  EnumScratch scratch;
  const int n = static_cast<int>(q.size());
  out.singular_bases = forEachBasicSolution(M, q, options, scratch, out.bases_tried, [&](std::uint32_t mask, const Vector& v) {
    for (const Vector& s : out.solutions)
      if ((s - v).lpNorm<Eigen::Infinity>() <= 1e-9 * (1.0 + v.lpNorm<Eigen::Infinity>())) return false;
    out.solutions.push_back(v);
    std::vector<bool> basis(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) basis[static_cast<size_t>(i)] = (mask >> i) & 1u;
    out.bases.push_back(std::move(basis));
    return false;
  });
  return out;
}

}  // namespace abut::contact
