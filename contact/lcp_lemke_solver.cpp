#include "contact/lcp_lemke_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/lcp_dense_lu.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

namespace {

// Compact tableau x_B + T x_N = t: one column per NONBASIC variable (n + 1 of the
// 2n + 1) plus the right-hand side t, half the work per pivot of the full
// tableau. Variables: w_0..w_{n-1} = 0..n-1, z_0..z_{n-1} = n..2n-1, z0 = 2n.
// B^-1 (for the lexicographic rule) is read off the w columns: column j of B^-1 is
// e_k if w_j is basic in row k, else the tableau column of w_j.
struct LemkeScratch {
  Matrix T;                     // n x (n + 2): n + 1 nonbasic columns, then t
  Vector w;                     // polishing scratch
  std::vector<int> basic;       // row -> basic variable
  std::vector<int> nonbasic;    // column -> nonbasic variable
  std::vector<int> where;       // variable -> row (if basic) or column (if nonbasic)
  std::vector<char> is_basic;   // variable -> basic?
  std::vector<int> candidates;  // ratio-test ties
  detail::DenseScratch dense;
  void Reserve(Eigen::Index n) {
    if (T.rows() < n) {
      T.resize(n, n + 2);
      basic.resize(static_cast<size_t>(n));
      nonbasic.resize(static_cast<size_t>(n + 1));
      where.resize(static_cast<size_t>(2 * n + 1));
      is_basic.resize(static_cast<size_t>(2 * n + 1));
      candidates.reserve(static_cast<size_t>(n));
    }
  }
};

class Tableau {
 public:
  Tableau(LemkeScratch& s, int n, const LemkeSolver::Options& o)
      : s_(s), n_(n), rhs_(n + 1), T_(s.T.topLeftCorner(n, n + 2)), o_(o) {}

  void Init(const Matrix& M, const Vector& q) {
    const Eigen::Index ld = s_.T.rows();
    double* T = s_.T.data();
    for (int j = 0; j < n_; ++j) {
      const double* m = M.data() + j * n_;
      double* t = T + j * ld;
      for (int i = 0; i < n_; ++i) t[i] = -m[i];
    }
    for (int i = 0; i < n_; ++i) {
      T[n_ * ld + i] = -1.0;  // z0 with the covering vector d = 1
      T[rhs_ * ld + i] = q[i];
    }
    for (int i = 0; i < n_; ++i) {
      s_.basic[static_cast<size_t>(i)] = i;
      s_.where[static_cast<size_t>(i)] = i;
      s_.is_basic[static_cast<size_t>(i)] = 1;
    }
    for (int j = 0; j <= n_; ++j) {
      s_.nonbasic[static_cast<size_t>(j)] = n_ + j;
      s_.where[static_cast<size_t>(n_ + j)] = j;
      s_.is_basic[static_cast<size_t>(n_ + j)] = 0;
    }
  }

  // B^-1(i, j)
  double binv(int i, int j) const {
    if (s_.is_basic[static_cast<size_t>(j)]) return s_.where[static_cast<size_t>(j)] == i ? 1.0 : 0.0;
    return T_(i, s_.where[static_cast<size_t>(j)]);
  }

  // The leaving row for the entering variable's column c, or -1 if no entry of the
  // column is positive (a ray). `initial`: the first pivot of z0, whose column is -d < 0.
  int leavingRow(int c, bool initial) {
    const double sign = initial ? -1.0 : 1.0;
    const double* column = s_.T.data() + c * s_.T.rows();
    const double* t = s_.T.data() + rhs_ * s_.T.rows();
    double colmax = 0.0;
    for (int i = 0; i < n_; ++i) colmax = std::max(colmax, std::abs(column[i]));
    const double threshold = o_.pivot_tolerance * colmax;
    double theta = 0.0;
    int best = -1, ties = 0;
    for (int i = 0; i < n_; ++i) {
      const double a = sign * column[i];
      if (!(a > threshold)) continue;
      const double ratio = t[i] / a;
      if (best < 0 || ratio < theta - o_.tie_tolerance * (1.0 + std::abs(theta))) {
        theta = ratio;
        best = i;
        ties = 1;
      } else if (ratio <= theta + o_.tie_tolerance * (1.0 + std::abs(theta))) {
        ++ties;
        if (ratio < theta) theta = ratio;
      }
    }
    if (best < 0 || ties == 1 || !o_.lexicographic) return best;
    auto& cand = s_.candidates;
    cand.clear();
    for (int i = 0; i < n_; ++i) {
      const double a = sign * column[i];
      if (!(a > threshold)) continue;
      if (t[i] / a <= theta + o_.tie_tolerance * (1.0 + std::abs(theta))) cand.push_back(i);
    }
    if (cand.size() == 1) return cand.front();
    if (!initial)
      for (int i : cand)
        if (s_.basic[static_cast<size_t>(i)] == 2 * n_) return i;  // z0 leaves at once
    // Lexicographic minimum of the rows of B^-1 divided by the pivot entry.
    for (int j = 0; j < n_ && cand.size() > 1; ++j) {
      double lo = 0.0;
      bool first = true;
      for (int i : cand) {
        const double val = binv(i, j) / (sign * column[i]);
        if (first || val < lo) lo = val;
        first = false;
      }
      const double tie = o_.tie_tolerance * (1.0 + std::abs(lo));
      size_t kept = 0;
      for (int i : cand)
        if (binv(i, j) / (sign * column[i]) <= lo + tie) cand[kept++] = i;
      cand.resize(kept);
    }
    // Still tied (only possible through rounding): the largest pivot is the most stable.
    int pick = cand.front();
    for (int i : cand)
      if (std::abs(column[i]) > std::abs(column[pick])) pick = i;
    return pick;
  }

  // Exchange the basic variable of row r with the nonbasic one of column c;
  // returns the variable that left the basis.
  int Pivot(int r, int c) {
    detail::ExchangePivot(s_.T.data(), s_.T.rows(), n_, n_ + 2, r, c);
    const int entering = s_.nonbasic[static_cast<size_t>(c)];
    const int left = s_.basic[static_cast<size_t>(r)];
    s_.basic[static_cast<size_t>(r)] = entering;
    s_.nonbasic[static_cast<size_t>(c)] = left;
    s_.where[static_cast<size_t>(entering)] = r;
    s_.is_basic[static_cast<size_t>(entering)] = 1;
    s_.where[static_cast<size_t>(left)] = c;
    s_.is_basic[static_cast<size_t>(left)] = 0;
    return left;
  }

  void Extract(Vector& v) const {
    v.setZero();
    for (int i = 0; i < n_; ++i) {
      const int var = s_.basic[static_cast<size_t>(i)];
      if (var >= n_ && var < 2 * n_) v[var - n_] = std::max(0.0, T_(i, rhs_));
    }
  }

  // Column of a nonbasic variable.
  int columnOf(int var) const { return s_.where[static_cast<size_t>(var)]; }
  int complement(int var) const { return var < n_ ? var + n_ : var - n_; }
  int z0() const { return 2 * n_; }

 private:
  LemkeScratch& s_;
  int n_, rhs_;
  Eigen::Block<Matrix> T_;
  const LemkeSolver::Options& o_;
};

}  // namespace

LemkeSolver::LemkeSolver() : LemkeSolver(Options()) {}

std::unique_ptr<LcpSolver> LemkeSolver::FromParameters(Parameters& p) {
  Options o;
  o.tolerance = p.number("tolerance", o.tolerance);
  p.Check(o.tolerance > 0.0, "tolerance", "a residual tolerance > 0");
  o.max_pivots = p.integer("max_pivots", o.max_pivots);
  p.Check(o.max_pivots >= 1, "max_pivots", "a pivot limit >= 1");
  o.pivot_tolerance = p.number("pivot_tolerance", o.pivot_tolerance);
  p.Check(o.pivot_tolerance >= 0.0 && o.pivot_tolerance <= 1e-3, "pivot_tolerance", "a relative pivot threshold in [0, 1e-3]");
  o.tie_tolerance = p.number("tie_tolerance", o.tie_tolerance);
  p.Check(o.tie_tolerance >= 0.0 && o.tie_tolerance <= 1e-3, "tie_tolerance", "a relative tie tolerance in [0, 1e-3]");
  return std::make_unique<LemkeSolver>(o);
}

LemkeSolver::LemkeSolver(const Options& options) : options_(options) {
  const auto bad = [](const char* field, double value, const char* expected) {
    return InputError("<api> LemkeSolver", field, fmt::format("{}", value), expected);
  };
  if (!(options_.tolerance > 0.0)) throw bad("tolerance", options_.tolerance, "> 0");
  if (options_.max_pivots < 1) throw bad("max_pivots", options_.max_pivots, ">= 1");
  if (!(options_.pivot_tolerance >= 0.0 && options_.pivot_tolerance <= 1e-3))
    throw bad("pivot_tolerance", options_.pivot_tolerance, "in [0, 1e-3]");
  if (!(options_.tie_tolerance >= 0.0 && options_.tie_tolerance <= 1e-3))
    throw bad("tie_tolerance", options_.tie_tolerance, "in [0, 1e-3]");
}

void LemkeSolver::DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>&, LcpResult& result) const {
  const int n = static_cast<int>(q.size());
  result.iterations = 0;
  if (q.minCoeff() >= 0.0) {  // v = 0 solves it
    result.v.setZero();
    result.status = LcpStatus::kSolved;
    return;
  }
  thread_local LemkeScratch scratch;
  scratch.Reserve(n);
  Tableau tab(scratch, n, options_);
  tab.Init(M, q);

  int c = tab.columnOf(tab.z0());
  int r = tab.leavingRow(c, /*initial=*/true);
  LcpStatus status = LcpStatus::kNoConvergence;
  while (result.iterations < options_.max_pivots) {
    const int left = tab.Pivot(r, c);
    ++result.iterations;
    if (left == tab.z0()) {
      status = LcpStatus::kSolved;
      break;
    }
    c = tab.columnOf(tab.complement(left));
    r = tab.leavingRow(c, /*initial=*/false);
    if (r < 0) {
      status = LcpStatus::kRayTermination;
      break;
    }
  }
  tab.Extract(result.v);
  if (status == LcpStatus::kSolved) {
    const double threshold = options_.tolerance * (1.0 + q.lpNorm<Eigen::Infinity>());
    detail::PolishOnSupport(M, q, result.v, threshold, scratch.dense, scratch.w, detail::kDefaultPivotTolerance);
  }
  result.status = status;
}

bool isProvenInfeasible(const Matrix& M, const Vector& q) {
  const Eigen::Index n = q.size();
  if (n == 0 || q.minCoeff() >= 0.0) return false;
  Matrix S = Matrix::Zero(2 * n, 2 * n);
  S.topRightCorner(n, n) = -M.transpose();
  S.bottomLeftCorner(n, n) = M;
  Vector s(2 * n);
  s << Vector::Zero(n), q;
  LemkeSolver::Options o;
  o.max_pivots = 100000;
  const LcpResult r = LemkeSolver(o).Solve(S, s);
  return r.status == LcpStatus::kRayTermination;
}

}  // namespace abut::contact
