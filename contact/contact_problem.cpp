#include "contact/contact_problem.hpp"

#include "contact/p_matrix.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>

#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"

namespace abut::contact {

const char* toString(PMatrixCheck check) {
  switch (check) {
    case PMatrixCheck::kNotChecked: return "not checked";
    case PMatrixCheck::kPMatrix: return "P-matrix";
    case PMatrixCheck::kNotP: return "not P";
    case PMatrixCheck::kUnknown: return "unknown";
  }
  return "unknown";
}

namespace {

// Where pair j's unknowns live in one assembled LCP.
struct PairLayout {
  int pair = -1;     // pair index
  int col = -1;      // global column of b_N (tangents follow)
  int n_t = 0;       // tangential force unknowns (0 if frictionless)
  int lambda0 = -1;  // first lambda variable
  int kinks = 0;
  int mu = -1;       // damping variable, -1 if undamped
  int sigma0 = -1;   // first friction variable
  int faces = 0;
  int fN = -1;       // index of p_j in the unknown forces r_F
  int fT = -1;       // index of q_T,j in r_F
  double kappa = 1.0;  // stiffness scale of the law [kN/m]
  [[nodiscard]] int numVariables() const { return kinks + (mu >= 0 ? 1 : 0) + faces; }
};

bool frictional(const ContactPair& pair) {
  return pair.tangentialLaw() != nullptr && pair.tangentialLaw()->coefficient() > 0.0;
}

}  // namespace

double stabilityMargin(const materials::PiecewiseLinearForm& form, double w) {
  double margin = 1.0, s = 0.0;
  for (double k : form.slope_changes) {
    s += k;
    if (s < 0.0) margin = std::min(margin, 1.0 + w * s);
  }
  return margin;
}

// The assembled LCP of one set of pairs, split into the part that depends only
// on W, the layout and the laws' committed forms (cached: `key`) and the part
// that changes every step (q). All members keep their storage between steps.
struct ContactProblem::Workspace {
  // Per-step flags (per pair).
  std::vector<bool> eligible, in_lcp, damped;
  // Layout of the current set.
  std::vector<PairLayout> layout;
  std::vector<int> F;        // global columns of the unknown forces r_F
  std::vector<int> T;        // tangential rows of r_F
  int n = 0;                 // LCP order
  // Cache key: everything the structure below is a function of, bitwise.
  std::vector<double> key, cached_key;
  bool cached = false;
  // Structure (q-independent): r_F = R v + r0, z_F = z0 + Z v, scaled M' = Dr M Dc.
  Matrix WFF, P, ES, A, rhs, WP, R, Z, M, Ms, block;
  Eigen::PartialPivLU<Matrix> lu;  // of the stick system C_T + W_TT
  Vector c_t, row_scale, col_scale;
  std::vector<int> normal_vars;  // lambda and mu variables (the normal block)
  PMatrixCheck check = PMatrixCheck::kNotChecked;
  std::vector<int> failing;      // the failing minor's rows when check == kNotP
  // Per step.
  Vector zF, rhs0, r0T, r0, z0, q, qs, v, rF, r, z;
  double L = 1.0;
  std::vector<bool> warm;
  LcpResult sol;
  long assemblies = 0;
  // The last solution's active set within the cached structure and the LU of its
  // principal block of Ms (valid while the structure and the set are unchanged).
  std::vector<int> guess;
  bool guess_valid = false, guess_lu_ready = false;
  Matrix M_AA;
  Eigen::PartialPivLU<Matrix> guess_lu;
  Vector q_A, v_A;
};

ContactProblem::ContactProblem(Interface& interface) : ContactProblem(interface, Options()) {}

ContactProblem::ContactProblem(Interface& interface, const Options& options)
    : interface_(interface),
      options_(options),
      committed_status_(static_cast<size_t>(interface.numPairs())),
      trial_status_(committed_status_),
      warm_(static_cast<size_t>(interface.numPairs())),
      ws_(std::make_unique<Workspace>()) {
  if (options.p_exact_max < 0 || options.p_exact_max > 20)
    throw InputError("<api>", "ContactProblem::Options::p_exact_max", fmt::format("{}", options.p_exact_max), "0..20");
  if (!(options.status_tolerance >= 0.0) || !std::isfinite(options.status_tolerance))
    throw InputError("<api>", "ContactProblem::Options::status_tolerance", fmt::format("{}", options.status_tolerance),
                     "a finite length >= 0 [m]");
}

ContactProblem::~ContactProblem() = default;

long ContactProblem::structureAssemblies() const { return ws_->assemblies; }
ContactProblem::ContactProblem(ContactProblem&&) noexcept = default;

void ContactProblem::assembleStructure(double time, const Matrix& W) {
  Workspace& ws = *ws_;
  const int n = ws.n;
  const int nF = static_cast<int>(ws.F.size());
  const Matrix& WFF = ws.WFF;

  // ---- p = P v (normal rows of r_F) and the slip directions E sigma (tangential rows).
  ws.P.setZero(nF, n);
  ws.ES.setZero(nF, n);
  ws.T.clear();
  ws.c_t.resize(nF);
  int nT = 0;
  for (const PairLayout& pl : ws.layout) {
    const ContactPair& pair = interface_.pair(PairId(pl.pair));
    const auto& form = pair.normalLaw().piecewise();
    if (pl.mu >= 0)
      ws.P(pl.fN, pl.mu) = 1.0;
    else
      for (int i = 0; i < pl.kinks; ++i) ws.P(pl.fN, pl.lambda0 + i) = form.slope_changes[static_cast<size_t>(i)];
    if (pl.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      const Matrix& E = law.directions();
      for (int t = 0; t < pl.n_t; ++t) {
        ws.T.push_back(pl.fT + t);
        ws.c_t[nT++] = law.stickCompliance();
        for (int k = 0; k < pl.faces; ++k) ws.ES(pl.fT + t, pl.sigma0 + k) = E(t, k);
      }
    }
  }

  // ---- r_F = R v + r0: normal rows explicit, tangential rows from the stick equations
  //      (C_T + W_TT) q_T = z_hat_T - s_n - W_TN p - E sigma  (r0 is formed per step).
  ws.R = ws.P;
  if (nT > 0) {
    ws.A.resize(nT, nT);
    ws.rhs.resize(nT, n);
    ws.WP.noalias() = WFF * ws.P;  // only the normal columns of W act on P
    for (int a = 0; a < nT; ++a) {
      const int ta = ws.T[static_cast<size_t>(a)];
      for (int b = 0; b < nT; ++b) ws.A(a, b) = WFF(ta, ws.T[static_cast<size_t>(b)]);
      ws.A(a, a) += ws.c_t[a];
      ws.rhs.row(a) = -(ws.WP.row(ta) + ws.ES.row(ta));
    }
    ws.lu.compute(ws.A);
    const double rcond = ws.lu.rcond();
    if (!(rcond > 1e-13))
      throw NumericalError(fmt::format(
          "t = {:.6g} s: the stick equations (C_T + W_TT) q_T = ... of the frictional pairs are singular "
          "(reciprocal condition {:.3g}); with rigid stick the tangential rows of B must be independent",
          time, rcond));
    ws.Z.noalias() = ws.lu.solve(ws.rhs);  // RT, reusing Z's storage
    for (int a = 0; a < nT; ++a) ws.R.row(ws.T[static_cast<size_t>(a)]) = ws.Z.row(a);
  }
  // z_F = z0 + Z v
  ws.Z.noalias() = -WFF * ws.R;

  // ---- rows (physical units: lambda rows in m, mu and sigma rows in kN)
  ws.M.setZero(n, n);
  ws.row_scale.setOnes(n);
  ws.col_scale.setOnes(n);
  ws.normal_vars.clear();
  for (const PairLayout& pl : ws.layout) {
    const ContactPair& pair = interface_.pair(PairId(pl.pair));
    const auto& form = pair.normalLaw().piecewise();
    const int l0 = pl.lambda0;
    // lambda_0 - (z_N - g)
    ws.M(l0, l0) += 1.0;
    ws.M.row(l0) -= ws.Z.row(pl.fN);
    // lambda_i - lambda_{i-1} + (d_i - d_{i-1})
    for (int i = 1; i < pl.kinks; ++i) {
      ws.M(l0 + i, l0 + i) = 1.0;
      ws.M(l0 + i, l0 + i - 1) = -1.0;
    }
    for (int i = 0; i < pl.kinks; ++i) ws.normal_vars.push_back(l0 + i);
    if (pl.mu >= 0) {
      // mu - (sum k lambda + c (a1 z_N + o)); a1 is part of the cache key.
      const double c = pair.normalLaw().dampingCoefficient();
      const double a1 = ws.key[0];
      ws.M(pl.mu, pl.mu) += 1.0;
      for (int i = 0; i < pl.kinks; ++i) ws.M(pl.mu, l0 + i) -= form.slope_changes[static_cast<size_t>(i)];
      ws.M.row(pl.mu) -= c * a1 * ws.Z.row(pl.fN);
      ws.row_scale[pl.mu] = 1.0 / pl.kappa;
      ws.col_scale[pl.mu] = pl.kappa;
      ws.normal_vars.push_back(pl.mu);
    }
    if (pl.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      const double hf = law.boundFactor() * law.coefficient();
      const Matrix& E = law.directions();
      for (int k = 0; k < pl.faces; ++k) {
        const int row = pl.sigma0 + k;
        // h f p - e_k^T q_T
        ws.M.row(row) = hf * ws.R.row(pl.fN) - E.col(k).transpose() * ws.R.middleRows(pl.fT, pl.n_t);
        ws.row_scale[row] = 1.0 / pl.kappa;
      }
    }
  }
  std::sort(ws.normal_vars.begin(), ws.normal_vars.end());
  // Scaling: M' = Dr M Dc (q' = Dr q / L per step; v = L Dc v').
  ws.Ms.noalias() = ws.row_scale.asDiagonal() * ws.M * ws.col_scale.asDiagonal();

  // ---- uniqueness of the normal block (cached with the structure)
  ws.check = PMatrixCheck::kNotChecked;
  ws.failing.clear();
  if (options_.check_p_matrix) {
    const int nb = static_cast<int>(ws.normal_vars.size());
    ws.block.resize(nb, nb);
    for (int a = 0; a < nb; ++a)
      for (int b = 0; b < nb; ++b)
        ws.block(a, b) = ws.Ms(ws.normal_vars[static_cast<size_t>(a)], ws.normal_vars[static_cast<size_t>(b)]);
    PMatrixOptions po;
    po.exact_max_size = options_.p_exact_max;
    const PMatrixReport report = isPMatrix(ws.block, po);
    ws.check = report.verdict == PMatrixVerdict::kNo        ? PMatrixCheck::kNotP
               : report.verdict == PMatrixVerdict::kUnknown ? PMatrixCheck::kUnknown
                                                            : PMatrixCheck::kPMatrix;
    if (ws.check == PMatrixCheck::kNotP) ws.failing = report.failing_set;
  }
  (void)W;
}

// The failing minor of a non-P normal block: blame the pair with the smallest
// margin 1 + w S_r, then throw NotPMatrixError or (continue_on_non_p) warn.
void ContactProblem::reportNotP(double time, const Matrix& W) {
  Workspace& ws = *ws_;
  const int nb = static_cast<int>(ws.normal_vars.size());
  int blamed = -1;
  double worst = std::numeric_limits<double>::infinity();
  std::string rows;
  for (int a : ws.failing) {
    const int var = ws.normal_vars[static_cast<size_t>(a)];
    for (const PairLayout& pl : ws.layout) {
      if (var < pl.lambda0 || var >= pl.lambda0 + pl.numVariables()) continue;
      const ContactPair& pair = interface_.pair(PairId(pl.pair));
      const double w = W(pl.col, pl.col);
      const double margin = stabilityMargin(pair.normalLaw().piecewise(), w);
      rows += fmt::format("{}{}:{}", rows.empty() ? "" : ", ", pair.name(),
                          var == pl.mu ? std::string("mu") : fmt::format("lambda{}", var - pl.lambda0));
      if (margin < worst) {
        worst = margin;
        blamed = pl.pair;
      }
    }
  }
  const ContactPair& bp = interface_.pair(PairId(blamed));
  const double w = W(interface_.column(PairId(blamed)), interface_.column(PairId(blamed)));
  const double ks = -bp.normalLaw().piecewise().minSlope();
  result_.critical_pair = blamed;
  const std::string detail = fmt::format(
      "normal block of order {} has a non-positive principal minor on rows {{{}}}; pair '{}': "
      "1 - w k_s = {:.6g} (w = W_NN = {:.6g} m/kN, softening slope k_s = {:.6g} kN/m, 1/w = {:.6g} kN/m). "
      "The softening is steeper than the structure can follow (snap-back): reduce dt, or make the law's "
      "softening gentler than 1/w",
      nb, rows, bp.name(), 1.0 - w * ks, w, ks, w > 0.0 ? 1.0 / w : std::numeric_limits<double>::infinity());
  if (!options_.continue_on_non_p) throw NotPMatrixError(time, blamed, detail);
  log().warn("t = {:.6g} s: interface '{}': LCP not a P-matrix, continuing with the solver's answer: {}", time,
             interface_.name(), detail);
}

// v_A = -M_AA^-1 q_A on the remembered active set A, v = 0 elsewhere: accepted
// into ws.sol if v >= 0 and w = M v + q >= 0 within the solver's tolerance.
bool ContactProblem::TryActiveSet(const LcpSolver& solver) {
  Workspace& ws = *ws_;
  const int n = ws.n, m = static_cast<int>(ws.guess.size());
  if (!ws.guess_lu_ready) {
    ws.M_AA.resize(m, m);
    for (int b = 0; b < m; ++b)
      for (int a = 0; a < m; ++a) ws.M_AA(a, b) = ws.Ms(ws.guess[static_cast<size_t>(a)], ws.guess[static_cast<size_t>(b)]);
    if (m > 0) ws.guess_lu.compute(ws.M_AA);
    ws.guess_lu_ready = true;
    if (m > 0 && !(ws.guess_lu.rcond() > 1e-12)) {
      ws.guess_valid = false;  // a singular block: leave it to the solver
      return false;
    }
  }
  LcpResult& sol = ws.sol;
  sol.v.setZero(n);
  if (m > 0) {
    ws.q_A.resize(m);
    for (int a = 0; a < m; ++a) ws.q_A[a] = -ws.qs[ws.guess[static_cast<size_t>(a)]];
    ws.v_A.noalias() = ws.guess_lu.solve(ws.q_A);
    for (int a = 0; a < m; ++a) {
      if (!(ws.v_A[a] >= 0.0)) return false;
      sol.v[ws.guess[static_cast<size_t>(a)]] = ws.v_A[a];
    }
  }
  sol.w = ws.qs;
  sol.w.noalias() += ws.Ms * sol.v;
  const double residual = complementarityResidual(sol.v, sol.w);
  if (!(residual <= solver.tolerance() * (1.0 + ws.qs.lpNorm<Eigen::Infinity>()))) return false;
  sol.status = LcpStatus::kSolved;
  sol.residual = residual;
  sol.iterations = 0;
  sol.active.assign(static_cast<size_t>(n), false);
  for (int a = 0; a < m; ++a) sol.active[static_cast<size_t>(ws.guess[static_cast<size_t>(a)])] = true;
  return true;
}

void ContactProblem::solveSet(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                              const RateMap* rate) {
  Workspace& ws = *ws_;
  Result& result = result_;
  const int np = interface_.numPairs();
  ws.r.setZero(interface_.numColumns());

  // ---- layout: variables [lambda (kinks), mu (if damped), sigma (faces)] per pair, pairs in id order.
  ws.layout.clear();
  ws.F.clear();
  int n = 0;
  bool any_mu = false;
  for (int j = 0; j < np; ++j) {
    if (!ws.in_lcp[static_cast<size_t>(j)]) continue;
    const ContactPair& pair = interface_.pair(PairId(j));
    const auto& form = pair.normalLaw().piecewise();
    PairLayout pl;
    pl.pair = j;
    pl.col = interface_.column(PairId(j));
    pl.kinks = form.numKinks();
    pl.kappa = std::max(form.maxAbsSlope(), std::numeric_limits<double>::min());
    pl.lambda0 = n;
    n += pl.kinks;
    if (ws.damped[static_cast<size_t>(j)]) {
      pl.mu = n++;
      any_mu = true;
    }
    if (frictional(pair)) {
      pl.n_t = pair.numTangents();
      pl.faces = static_cast<int>(pair.tangentialLaw()->directions().cols());
      pl.sigma0 = n;
      n += pl.faces;
    }
    pl.fN = static_cast<int>(ws.F.size());
    ws.F.push_back(pl.col);
    if (pl.n_t > 0) {
      pl.fT = static_cast<int>(ws.F.size());
      for (int t = 0; t < pl.n_t; ++t) ws.F.push_back(pl.col + 1 + t);
    }
    ws.layout.push_back(pl);
  }
  const int nF = static_cast<int>(ws.F.size());
  ws.n = n;
  if (n == 0) {
    result.lcp_size = 0;
    return;
  }

  ws.WFF.resize(nF, nF);
  for (int b = 0; b < nF; ++b)
    for (int a = 0; a < nF; ++a) ws.WFF(a, b) = W(ws.F[static_cast<size_t>(a)], ws.F[static_cast<size_t>(b)]);
  ws.zF.resize(nF);
  for (int a = 0; a < nF; ++a) ws.zF[a] = z_hat[ws.F[static_cast<size_t>(a)]];

  // ---- cache key: a1 (damped rows), the layout, the laws' committed forms and
  //      friction constants, W_FF. Equal key => equal structure, bit for bit.
  auto& key = ws.key;
  key.clear();
  key.push_back(any_mu ? rate->a1 : 0.0);
  key.push_back(static_cast<double>(n));
  for (const PairLayout& pl : ws.layout) {
    const ContactPair& pair = interface_.pair(PairId(pl.pair));
    const auto& form = pair.normalLaw().piecewise();
    key.push_back(static_cast<double>(pl.pair));
    key.push_back(pl.mu >= 0 ? pair.normalLaw().dampingCoefficient() : -1.0);
    key.insert(key.end(), form.kinks.begin(), form.kinks.end());
    key.insert(key.end(), form.slope_changes.begin(), form.slope_changes.end());
    if (pl.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      key.push_back(law.stickCompliance());
      key.push_back(law.boundFactor() * law.coefficient());
      const Matrix& E = law.directions();
      key.insert(key.end(), E.data(), E.data() + E.size());
    }
  }
  key.insert(key.end(), ws.WFF.data(), ws.WFF.data() + ws.WFF.size());
  const bool hit = ws.cached && key.size() == ws.cached_key.size() &&
                   std::equal(key.begin(), key.end(), ws.cached_key.begin(),
                              [](double a, double b) { return std::bit_cast<std::uint64_t>(a) ==
                                                              std::bit_cast<std::uint64_t>(b); });
  if (!hit) {
    ws.guess_valid = ws.guess_lu_ready = false;
    ws.cached = false;
    assembleStructure(time, W);
    ++ws.assemblies;
    ws.cached_key.assign(key.begin(), key.end());
    ws.cached = true;
  }

  // ---- the per-step part: r0 (stick elimination of the committed slips), z0, q.
  ws.r0.setZero(nF);
  const int nT = static_cast<int>(ws.T.size());
  if (nT > 0) {
    ws.rhs0.resize(nT);
    int a = 0;
    for (const PairLayout& pl : ws.layout) {
      if (pl.n_t == 0) continue;
      const Vector& slip = interface_.pair(PairId(pl.pair)).tangentialLaw()->slip();
      for (int t = 0; t < pl.n_t; ++t, ++a) ws.rhs0[a] = ws.zF[pl.fT + t] - slip[t];
    }
    ws.r0T.noalias() = ws.lu.solve(ws.rhs0);
    for (int b = 0; b < nT; ++b) ws.r0[ws.T[static_cast<size_t>(b)]] = ws.r0T[b];
  }
  ws.z0 = ws.zF;
  ws.z0.noalias() -= ws.WFF * ws.r0;
  ws.q.setZero(n);
  for (const PairLayout& pl : ws.layout) {
    const ContactPair& pair = interface_.pair(PairId(pl.pair));
    const auto& form = pair.normalLaw().piecewise();
    const int l0 = pl.lambda0;
    ws.q[l0] = -(ws.z0[pl.fN] - pair.gap());
    for (int i = 1; i < pl.kinks; ++i)
      ws.q[l0 + i] = form.kinks[static_cast<size_t>(i)] - form.kinks[static_cast<size_t>(i) - 1];
    if (pl.mu >= 0) {
      const double c = pair.normalLaw().dampingCoefficient();
      ws.q[pl.mu] = -c * (rate->a1 * ws.z0[pl.fN] + rate->zdot_offset[pl.col]);
    }
    if (pl.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      const double hf = law.boundFactor() * law.coefficient();
      const Matrix& E = law.directions();
      for (int k = 0; k < pl.faces; ++k)
        ws.q[pl.sigma0 + k] = hf * ws.r0[pl.fN] - E.col(k).dot(ws.r0.segment(pl.fT, pl.n_t));
    }
  }
  ws.qs = ws.row_scale.cwiseProduct(ws.q);
  const double qmax = ws.qs.lpNorm<Eigen::Infinity>();
  ws.L = qmax > 0.0 ? qmax : 1.0;
  ws.qs /= ws.L;
  result.lcp_size = n;

  // ---- uniqueness of the normal block (verdict cached with the structure)
  if (options_.check_p_matrix) {
    const auto rank = [](PMatrixCheck c) {
      return c == PMatrixCheck::kNotP ? 3 : c == PMatrixCheck::kUnknown ? 2 : c == PMatrixCheck::kPMatrix ? 1 : 0;
    };
    if (rank(ws.check) > rank(result.p_matrix)) result.p_matrix = ws.check;
    if (ws.check == PMatrixCheck::kUnknown && !hit)
      log().debug("t = {:.6g} s: normal block of order {} not proven P (sufficient test failed)", time,
                  ws.normal_vars.size());
    if (ws.check == PMatrixCheck::kNotP) reportNotP(time, W);
  }

  // ---- solve
  ws.warm.clear();
  if (options_.warm_start) {
    ws.warm.assign(static_cast<size_t>(n), false);
    for (const PairLayout& pl : ws.layout) {
      const auto& flags = warm_[static_cast<size_t>(pl.pair)];
      if (static_cast<int>(flags.size()) == pl.numVariables())
        for (int i = 0; i < pl.numVariables(); ++i)
          ws.warm[static_cast<size_t>(pl.lambda0 + i)] = flags[static_cast<size_t>(i)];
    }
  }
  LcpResult& sol = ws.sol;
  if (options_.reuse_active_set && ws.guess_valid && TryActiveSet(solver)) {
    ++result.reused_active_sets;
  } else {
    solver.Solve(ws.Ms, ws.qs, ws.warm, sol);
    if (sol.solved()) {
      // Remember the active set for the next step.
      int count = 0;
      for (int i = 0; i < n; ++i) count += sol.v[i] > 0.0;
      bool same = ws.guess_valid && static_cast<int>(ws.guess.size()) == count;
      for (int i = 0, k = 0; same && i < n; ++i)
        if (sol.v[i] > 0.0) same = ws.guess[static_cast<size_t>(k++)] == i;
      if (!same) {
        ws.guess.clear();
        for (int i = 0; i < n; ++i)
          if (sol.v[i] > 0.0) ws.guess.push_back(i);
        ws.guess_lu_ready = false;
      }
      ws.guess_valid = true;
    }
  }
  ++result.lcp_solves;
  result.iterations += sol.iterations;
  result.solver_status = sol.status;
  result.residual = sol.residual;
  if (!sol.solved())
    throw DivergenceError(time, fmt::format("interface '{}': LCP of order {} ({} pairs) not solved by '{}': {} "
                                            "(residual {:.3g})",
                                            interface_.name(), n, ws.layout.size(), solver.name(),
                                            toString(sol.status), sol.residual));
  for (const PairLayout& pl : ws.layout) {
    auto& flags = warm_[static_cast<size_t>(pl.pair)];
    flags.assign(static_cast<size_t>(pl.numVariables()), false);
    for (int i = 0; i < pl.numVariables(); ++i)
      flags[static_cast<size_t>(i)] = sol.active.empty() ? sol.v[pl.lambda0 + i] > 0.0
                                                         : static_cast<bool>(sol.active[static_cast<size_t>(pl.lambda0 + i)]);
  }

  // ---- back to physical unknowns
  ws.v = ws.L * ws.col_scale.cwiseProduct(sol.v);
  ws.rF = ws.r0;
  ws.rF.noalias() += ws.R * ws.v;
  for (int a = 0; a < nF; ++a) ws.r[ws.F[static_cast<size_t>(a)]] = ws.rF[a];
}

const ContactProblem::Result& ContactProblem::Solve(double time, const Vector& z_hat, const Matrix& W,
                                                    const LcpSolver& solver, const RateMap* rate) {
  const int np = interface_.numPairs();
  const int nc = interface_.numColumns();
  // Formatted only on error (this is the per-step hot path).
  struct Source {
    const Interface& iface;
    operator std::string() const { return fmt::format("<api> ContactProblem({})", iface.name()); }
  } const source{interface_};
  if (!std::isfinite(time)) throw InputError(source, "time", fmt::format("{}", time), "a finite time [s]");
  if (z_hat.size() != nc)
    throw InputError(source, "z_hat", fmt::format("size {}", z_hat.size()), fmt::format("size {} (numColumns)", nc));
  if (!z_hat.allFinite()) throw InputError(source, "z_hat", "non-finite entries", "finite kinematics [m]");
  if (W.rows() != nc || W.cols() != nc)
    throw InputError(source, "W", fmt::format("{}x{}", W.rows(), W.cols()), fmt::format("{0}x{0} (numColumns)", nc));
  if (!W.allFinite()) throw InputError(source, "W", "non-finite entries", "a finite compliance [m/kN]");
  double wmax = 0.0, asym = 0.0;
  for (int b = 0; b < nc; ++b)
    for (int a = 0; a <= b; ++a) {
      wmax = std::max({wmax, std::abs(W(a, b)), std::abs(W(b, a))});
      asym = std::max(asym, std::abs(W(a, b) - W(b, a)));
    }
  if (asym > 1e-8 * wmax)
    throw InputError(source, "W", fmt::format("max |W - W^T| = {:.3g} (max |W| = {:.3g})", asym, wmax),
                     "a symmetric compliance B^T K_hat^-1 B");
  for (int j = 0; j < nc; ++j)
    if (W(j, j) < 0.0)
      throw InputError(source, fmt::format("W({0},{0})", j), fmt::format("{}", W(j, j)),
                       "a positive semidefinite compliance (diagonal >= 0)");
  if (rate != nullptr) {
    if (!std::isfinite(rate->a1) || rate->a1 < 0.0)
      throw InputError(source, "rate.a1", fmt::format("{}", rate->a1), "a finite coefficient >= 0 [1/s]");
    if (rate->zdot_offset.size() != nc || !rate->zdot_offset.allFinite())
      throw InputError(source, "rate.zdot_offset", fmt::format("size {}", rate->zdot_offset.size()),
                       fmt::format("{} finite rates [m/s]", nc));
  }

  Result& result = result_;
  result.pairs.resize(static_cast<size_t>(np));
  result.lcp_size = result.lcp_solves = result.pairs_in_lcp = result.iterations = result.reused_active_sets = 0;
  result.solver_status = LcpStatus::kSolved;
  result.residual = 0.0;
  result.p_matrix = PMatrixCheck::kNotChecked;
  result.critical_pair.reset();

  // Pairs that can enter at all: unbroken, with a nonzero law.
  Workspace& ws = *ws_;
  auto& eligible = ws.eligible;
  auto& in_lcp = ws.in_lcp;
  auto& damped = ws.damped;
  eligible.assign(static_cast<size_t>(np), false);
  in_lcp.assign(static_cast<size_t>(np), false);
  damped.assign(static_cast<size_t>(np), false);
  bool any_damping = false;
  for (int j = 0; j < np; ++j) {
    const ContactPair& pair = interface_.pair(PairId(j));
    const auto& law = pair.normalLaw();
    eligible[static_cast<size_t>(j)] = !law.broken() && law.piecewise().numKinks() > 0;
    if (!eligible[static_cast<size_t>(j)]) continue;
    if (law.dampingCoefficient() > 0.0) {
      if (rate == nullptr)
        throw InputError(source, fmt::format("pair {}: rate", pair.name()), "none",
                         fmt::format("a RateMap: the law '{}' has contact damping c_n = {}", law.name(),
                                     law.dampingCoefficient()));
      any_damping = true;
    }
    const int c = interface_.column(PairId(j));
    const bool was_contact = committed_status_[static_cast<size_t>(j)].normal == NormalState::kContact;
    in_lcp[static_cast<size_t>(j)] = !options_.screen_pairs || was_contact || z_hat[c] - pair.gap() > 0.0;
  }

  // Screening by inclusion: solve, add the excluded pairs that would penetrate, repeat.
  const Vector& r = ws.r;
  Vector& z = ws.z;
  const auto solveScreened = [&] {
    for (;;) {
      solveSet(time, z_hat, W, solver, rate);
      z = z_hat;
      z.noalias() -= W * r;
      bool added = false;
      for (int j = 0; j < np; ++j) {
        if (!eligible[static_cast<size_t>(j)] || in_lcp[static_cast<size_t>(j)]) continue;
        const int c = interface_.column(PairId(j));
        if (z[c] - interface_.pair(PairId(j)).gap() > 0.0) {
          in_lcp[static_cast<size_t>(j)] = true;
          added = true;
        }
      }
      if (!added) return;
    }
  };
  solveScreened();

  // Contact damping: predictor without damping (above), then damp the loaded pairs,
  // then drop the damping of pairs that leave the loaded range while pushed by it.
  const auto elasticForce = [&](int j) {
    const int c = interface_.column(PairId(j));
    return interface_.pair(PairId(j)).normalLaw().piecewise().force(z[c] - interface_.pair(PairId(j)).gap());
  };
  if (any_damping) {
    bool any = false;
    for (int j = 0; j < np; ++j) {
      if (!in_lcp[static_cast<size_t>(j)] || interface_.pair(PairId(j)).normalLaw().dampingCoefficient() <= 0.0)
        continue;
      if (elasticForce(j) > 0.0) damped[static_cast<size_t>(j)] = any = true;
    }
    while (any) {
      solveScreened();
      any = false;
      for (int j = 0; j < np; ++j) {
        if (damped[static_cast<size_t>(j)] && elasticForce(j) <= 0.0 && r[interface_.column(PairId(j))] > 0.0) {
          damped[static_cast<size_t>(j)] = false;
          any = true;
        }
      }
    }
  }

  // ---- per-pair results, trial states, status
  result.r = r;
  result.z = z;
  result.status.resize(static_cast<size_t>(np));
  for (int j = 0; j < np; ++j) {
    ContactPair& pair = interface_.pair(PairId(j));
    PairResult& pr = result.pairs[static_cast<size_t>(j)];
    const int c = interface_.column(PairId(j));
    const int nt = pair.numTangents();
    pr.p = r[c];
    pr.q_t = r.segment(c + 1, nt);
    pr.penetration = z[c] - pair.gap();
    pr.z_t = z.segment(c + 1, nt);
    pr.in_lcp = in_lcp[static_cast<size_t>(j)];
    pr.damped = damped[static_cast<size_t>(j)];
    pr.stability_margin = stabilityMargin(pair.normalLaw().piecewise(), W(c, c));
    if (pr.in_lcp) ++result.pairs_in_lcp;

    auto& law = pair.normalLaw();
    if (!law.broken()) law.SetTrialPenetration(pr.penetration);
    if (auto* tl = pair.tangentialLaw()) {
      // s = z_T - C_T q_T: the stick equation (q_T = 0 when open: the slip follows z_T).
      pr.slip = pr.z_t - tl->stickCompliance() * pr.q_t;
      tl->SetTrialSlip(pr.slip);
    }

    PairStatus& st = pr.status;
    st = PairStatus{};
    if (law.broken() || law.trialBroken()) {
      st.normal = NormalState::kBroken;
    } else if (pr.penetration <= 0.0) {
      st.normal = NormalState::kOpen;
    } else {
      st.normal = NormalState::kContact;
      st.segment = law.piecewise().segment(pr.penetration);
      if (frictional(pair) && pr.p > 0.0) {
        const auto& tl = *pair.tangentialLaw();
        const Vector ds = pr.slip - tl.slip();
        if (ds.lpNorm<Eigen::Infinity>() > options_.status_tolerance) {
          st.tangential = TangentialState::kSlip;
          Eigen::Index face = 0;
          (tl.directions().transpose() * ds).maxCoeff(&face);
          st.slip_face = static_cast<int>(face);
        } else {
          st.tangential = TangentialState::kStick;
        }
      }
    }
    result.status[static_cast<size_t>(j)] = st;
  }
  trial_status_ = result.status;
  return result;
}

void ContactProblem::Commit() {
  for (int j = 0; j < interface_.numPairs(); ++j) {
    ContactPair& pair = interface_.pair(PairId(j));
    pair.normalLaw().Commit();
    if (auto* tl = pair.tangentialLaw()) tl->Commit();
  }
  committed_status_ = trial_status_;
}

void ContactProblem::Revert() {
  for (int j = 0; j < interface_.numPairs(); ++j) {
    ContactPair& pair = interface_.pair(PairId(j));
    pair.normalLaw().Revert();
    if (auto* tl = pair.tangentialLaw()) tl->Revert();
  }
  trial_status_ = committed_status_;
}

}  // namespace abut::contact
