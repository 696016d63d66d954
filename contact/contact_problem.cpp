#include "contact/contact_problem.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "contact/active_set_cache.hpp"
#include "contact/lcp_builder.hpp"
#include "contact/pair_classifier.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"

namespace abut::contact {

// The assembled LCP of one set of pairs and everything kept between steps. All
// members keep their storage between steps.
struct ContactProblem::Workspace {
  Workspace(const Interface& interface, const LcpFallbackChain::Options& fallback) : lcp(interface), chain(fallback) {}
  // Per-step flags (per pair).
  std::vector<bool> eligible, in_lcp, damped;
  // Tension (laws that allow it, c_n > 0): such pairs, the engaged ones (normal force
  // free, eliminated), the released ones (engaged, then d <= 0: never engaged again this step).
  std::vector<bool> pulls, engaged, released;
  bool any_tension = false;
  LcpBuilder lcp;
  NormalBlockCheck check;  // verdict of the current structure (cached with it)
  ActiveSetCache active_set;
  LcpFallbackChain chain;
  LcpFallbackChain::Outcome outcome;
  std::vector<bool> warm;
  LcpResult sol;
  Vector r, z;
};

ContactProblem::ContactProblem(Interface& interface) : ContactProblem(interface, Options()) {}

ContactProblem::ContactProblem(Interface& interface, const Options& options)
    : interface_(interface),
      options_(options),
      committed_status_(static_cast<size_t>(interface.numPairs())),
      trial_status_(committed_status_),
      warm_(static_cast<size_t>(interface.numPairs())),
      ws_(std::make_unique<Workspace>(interface, options.fallback)) {
  if (options.p_exact_max < 0 || options.p_exact_max > 20)
    throw InputError("<api>", "ContactProblem::Options::p_exact_max", fmt::format("{}", options.p_exact_max), "0..20");
  if (!(options.status_tolerance >= 0.0) || !std::isfinite(options.status_tolerance))
    throw InputError("<api>", "ContactProblem::Options::status_tolerance", fmt::format("{}", options.status_tolerance),
                     "a finite length >= 0 [m]");
}

ContactProblem::~ContactProblem() = default;

long ContactProblem::structureAssemblies() const { return ws_->lcp.assemblies(); }
ContactProblem::ContactProblem(ContactProblem&&) noexcept = default;

// ---- one LCP

void ContactProblem::SolveSet(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                              const RateMap* rate) {
  Workspace& ws = *ws_;
  ws.r.setZero(interface_.numColumns());
  if (ws.any_tension)
    ws.lcp.Collect(ws.in_lcp, ws.damped, ws.engaged);
  else
    ws.lcp.Collect(ws.in_lcp, ws.damped);
  const int n = ws.lcp.order();
  if (n == 0 && !ws.lcp.anyEngaged()) {
    result_.lcp_size = 0;
    return;
  }
  const double a1 = (ws.lcp.anyDamped() || ws.lcp.anyEngaged()) && rate != nullptr ? rate->a1 : 0.0;
  const bool rebuilt = ws.lcp.Gather(time, z_hat, W, a1);
  if (rebuilt) {
    ws.active_set.Invalidate();
    ws.check = options_.check_p_matrix && n > 0 ? checkNormalBlock(ws.lcp, options_.p_exact_max) : NormalBlockCheck{};
  }
  ws.lcp.FormQ(a1, rate != nullptr ? &rate->zdot_offset : nullptr);
  result_.lcp_size = n;
  if (n > 0) {
    CheckUniqueness(time, W, rebuilt);
    SetWarmStart();
    SolveLcp(time, solver);
    KeepWarmStart();
  } else {
    ws.sol.v.resize(0);  // only engaged pairs: their forces are the elimination's (no LCP)
  }
  ws.lcp.Forces(ws.sol.v, ws.r);
}

// The verdict of the normal block (cached with the structure): the worst of the
// step is reported; a non-P block throws NotPMatrixError or (continue_on_non_p) warns.
void ContactProblem::CheckUniqueness(double time, const Matrix& W, bool rebuilt) {
  if (!options_.check_p_matrix) return;
  Workspace& ws = *ws_;
  if (severity(ws.check.verdict) > severity(result_.p_matrix)) result_.p_matrix = ws.check.verdict;
  if (ws.check.verdict == PMatrixCheck::kUnknown && rebuilt)
    log().debug("t = {:.6g} s: normal block of order {} not proven P (sufficient test failed)", time,
                ws.lcp.normalVariables().size());
  if (ws.check.verdict != PMatrixCheck::kNotP) return;
  const int enumerate = options_.continue_on_non_p ? 0 : options_.fallback.enumeration_max_order;
  NotPMatrixInfo info = DiagnoseNotP(interface_, ws.lcp, W, ws.check, enumerate);
  result_.critical_pair = info.pair;
  if (!options_.continue_on_non_p) throw NotPMatrixError(time, std::move(info));
  log().warn("t = {:.6g} s: LCP not a P-matrix, continuing with the solver's answer: pair '{}': 1 - w k_s = {:.6g} "
             "(rows {{{}}})",
             time, info.pair_name, info.criterion, info.rows);
}

void ContactProblem::SetWarmStart() {
  Workspace& ws = *ws_;
  ws.warm.clear();
  if (!options_.warm_start) return;
  ws.warm.assign(static_cast<size_t>(ws.lcp.order()), false);
  for (const PairBlock& b : ws.lcp.blocks()) {
    const auto& flags = warm_[static_cast<size_t>(b.pair)];
    if (static_cast<int>(flags.size()) == b.numVariables())
      for (int i = 0; i < b.numVariables(); ++i)
        ws.warm[static_cast<size_t>(b.lambda0 + i)] = flags[static_cast<size_t>(i)];
  }
}

// The last active set, else the fallback chain (configured solver first).
void ContactProblem::SolveLcp(double time, const LcpSolver& solver) {
  Workspace& ws = *ws_;
  LcpResult& sol = ws.sol;
  const Matrix& M = ws.lcp.M();
  const Vector& q = ws.lcp.q();
  if (options_.reuse_active_set && ws.active_set.Try(M, q, solver.tolerance(), sol)) {
    ++result_.reused_active_sets;
  } else {
    const bool solved = ws.chain.Solve(solver, M, q, ws.warm, sol, ws.outcome);
    if (solved) ws.active_set.Remember(sol);
    if (ws.outcome.rescuer >= 0) ++result_.rescues.by_method[static_cast<size_t>(ws.outcome.rescuer)];
  }
  ++result_.lcp_solves;
  result_.iterations += sol.iterations;
  result_.solver_status = sol.status;
  result_.residual = sol.residual;
  if (sol.solved()) return;
  std::string names;
  for (const PairBlock& b : ws.lcp.blocks())
    names += fmt::format("{}'{}'", names.empty() ? "" : ", ", interface_.pair(PairId(b.pair)).name());
  throw LcpNotSolvedError(time,
                          fmt::format("LCP of order {} ({} of the {} pairs in the LCP: {}) not solved by {}",
                                      ws.lcp.order(), ws.lcp.blocks().size(), interface_.numPairs(), names,
                                      ws.outcome.attempts),
                          ws.lcp.order());
}

void ContactProblem::KeepWarmStart() {
  Workspace& ws = *ws_;
  const LcpResult& sol = ws.sol;
  for (const PairBlock& b : ws.lcp.blocks()) {
    auto& flags = warm_[static_cast<size_t>(b.pair)];
    flags.assign(static_cast<size_t>(b.numVariables()), false);
    for (int i = 0; i < b.numVariables(); ++i)
      flags[static_cast<size_t>(i)] = sol.active.empty() ? sol.v[b.lambda0 + i] > 0.0
                                                         : static_cast<bool>(sol.active[static_cast<size_t>(b.lambda0 + i)]);
  }
}

// ---- one step

void ContactProblem::CheckInputs(double time, const Vector& z_hat, const Matrix& W, const RateMap* rate) const {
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
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto& law = interface_.pair(PairId(j)).normalLaw();
    if (rate == nullptr && !law.broken() && law.piecewise().numKinks() > 0 && law.hasDamping())
      throw InputError(source, fmt::format("pair {}: rate", interface_.pair(PairId(j)).name()), "none",
                       fmt::format("a RateMap: the law '{}' has contact damping (c_n = {} this step)", law.name(),
                                   law.dampingCoefficient()));
  }
  if (rate == nullptr) return;
  if (!std::isfinite(rate->a1) || rate->a1 < 0.0)
    throw InputError(source, "rate.a1", fmt::format("{}", rate->a1), "a finite coefficient >= 0 [1/s]");
  if (rate->zdot_offset.size() != nc || !rate->zdot_offset.allFinite())
    throw InputError(source, "rate.zdot_offset", fmt::format("size {}", rate->zdot_offset.size()),
                     fmt::format("{} finite rates [m/s]", nc));
}

void ContactProblem::ResetResult() {
  Result& result = result_;
  result.pairs.resize(static_cast<size_t>(interface_.numPairs()));
  result.lcp_size = result.lcp_solves = result.pairs_in_lcp = result.iterations = result.reused_active_sets = 0;
  result.rescues = {};
  result.solver_status = LcpStatus::kSolved;
  result.residual = 0.0;
  result.p_matrix = PMatrixCheck::kNotChecked;
  result.critical_pair.reset();
}

// Pairs that can enter at all: unbroken, with a nonzero law; of those the ones
// that start in the LCP (screening: in contact at the last commit or penetrating freely).
bool ContactProblem::SelectPairs(const Vector& z_hat, const RateMap* rate) {
  Workspace& ws = *ws_;
  const auto np = static_cast<size_t>(interface_.numPairs());
  ws.eligible.assign(np, false);
  ws.in_lcp.assign(np, false);
  ws.damped.assign(np, false);
  ws.any_tension = false;
  bool any_damping = false;
  for (size_t j = 0; j < np; ++j) {
    const ContactPair& pair = interface_.pair(PairId(static_cast<int>(j)));
    const auto& law = pair.normalLaw();
    ws.eligible[j] = !law.broken() && law.piecewise().numKinks() > 0;
    if (!ws.eligible[j]) continue;
    const int c = interface_.column(PairId(static_cast<int>(j)));
    const bool was_contact = committed_status_[j].normal == NormalState::kContact;
    ws.in_lcp[j] = !options_.screen_pairs || was_contact || z_hat[c] - pair.gap() > 0.0;
    if (rate == nullptr || !(law.dampingCoefficient() > 0.0)) continue;
    if (!law.allowsTension()) {
      any_damping = true;
    } else {
      if (!ws.any_tension) {
        ws.pulls.assign(np, false);
        ws.engaged.assign(np, false);
        ws.released.assign(np, false);
        ws.any_tension = true;
      }
      CheckTensionLaw(PairId(static_cast<int>(j)));
      ws.pulls[j] = true;
      ws.engaged[j] = was_contact;  // (in the LCP: was_contact)
    }
  }
  return any_damping;
}

// Screening by inclusion: solve, add the excluded pairs that would penetrate, repeat.
void ContactProblem::SolveScreened(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                                   const RateMap* rate) {
  Workspace& ws = *ws_;
  for (;;) {
    SolveSet(time, z_hat, W, solver, rate);
    ws.z = z_hat;
    ws.z.noalias() -= W * ws.r;
    bool added = false;
    for (int j = 0; j < interface_.numPairs(); ++j) {
      if (!ws.eligible[static_cast<size_t>(j)] || ws.in_lcp[static_cast<size_t>(j)]) continue;
      if (ws.z[interface_.column(PairId(j))] - interface_.pair(PairId(j)).gap() > 0.0) {
        ws.in_lcp[static_cast<size_t>(j)] = true;
        added = true;
      }
    }
    if (!added) return;
  }
}

// Contact damping: after the predictor without damping, damp the loaded pairs,
// then drop the damping of pairs that leave the loaded range while pushed by it.
void ContactProblem::SolveDamped(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                                 const RateMap* rate) {
  Workspace& ws = *ws_;
  const auto elasticForce = [&](int j) {
    const ContactPair& pair = interface_.pair(PairId(j));
    return pair.normalLaw().piecewise().force(ws.z[interface_.column(PairId(j))] - pair.gap());
  };
  bool any = false;
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto& law = interface_.pair(PairId(j)).normalLaw();
    if (!ws.in_lcp[static_cast<size_t>(j)] || law.dampingCoefficient() <= 0.0 || law.allowsTension()) continue;
    if (elasticForce(j) > 0.0) ws.damped[static_cast<size_t>(j)] = any = true;
  }
  while (any) {
    SolveScreened(time, z_hat, W, solver, rate);
    any = false;
    for (int j = 0; j < interface_.numPairs(); ++j) {
      if (ws.damped[static_cast<size_t>(j)] && elasticForce(j) <= 0.0 && ws.r[interface_.column(PairId(j))] > 0.0) {
        ws.damped[static_cast<size_t>(j)] = false;
        any = true;
      }
    }
  }
}

// The engaged set of the tension pairs: release the engaged ones that end with
// d <= 0, engage the others (not released this step) that end with d > 0, re-solve
// while it changes. Each pair enters at most once and leaves at most once, so at most
// 2 x #tension pairs + 1 solves of the step (each the screened, damped solve).
void ContactProblem::SolveTension(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                                  const RateMap* rate, bool any_damping) {
  Workspace& ws = *ws_;
  const int np = interface_.numPairs();
  for (int round = 0;; ++round) {
    bool changed = false;
    for (int j = 0; j < np; ++j) {
      const auto k = static_cast<size_t>(j);
      if (!ws.pulls[k] || !ws.in_lcp[k]) continue;
      const double d = ws.z[interface_.column(PairId(j))] - interface_.pair(PairId(j)).gap();
      if (ws.engaged[k] && !(d > 0.0)) {
        ws.engaged[k] = false;
        ws.released[k] = changed = true;
      } else if (!ws.engaged[k] && !ws.released[k] && d > 0.0) {
        ws.engaged[k] = changed = true;
      }
    }
    if (!changed) return;
    if (round > 2 * np)  // internal invariant (see above); never silently
      throw NumericalError(fmt::format("t = {:.6g} s: interface '{}': the engaged set of the tension pairs did not "
                                       "settle in {} solves",
                                       time, interface_.name(), round + 1));
    std::fill(ws.damped.begin(), ws.damped.end(), false);
    SolveScreened(time, z_hat, W, solver, rate);
    if (any_damping) SolveDamped(time, z_hat, W, solver, rate);
  }
}

// A law allowing tension must be a linear spring (one kink at 0, slope > 0): the
// elimination uses p = S_0 d + c_n zdot_N.
void ContactProblem::CheckTensionLaw(PairId id) const {
  const ContactPair& pair = interface_.pair(id);
  const auto& form = pair.normalLaw().piecewise();
  if (form.numKinks() != 1 || form.kinks[0] != 0.0 || !(form.slope_changes[0] > 0.0))
    throw InputError(fmt::format("<api> ContactProblem({})", interface_.name()),
                     fmt::format("pair {}: normal_law", pair.name()),
                     fmt::format("'{}' allowing tension with {} kinks", pair.normalLaw().name(), form.numKinks()),
                     "a law allowing tension with one kink at d = 0 and a slope > 0 (a linear spring)");
}

// Per-pair results, the laws' trial states and the status (contact/pair_classifier.hpp).
void ContactProblem::FinishPairs(const Matrix& W) {
  Workspace& ws = *ws_;
  Result& result = result_;
  result.r = ws.r;
  result.z = ws.z;
  result.status.resize(static_cast<size_t>(interface_.numPairs()));
  for (int j = 0; j < interface_.numPairs(); ++j) {
    ContactPair& pair = interface_.pair(PairId(j));
    PairResult& pr = result.pairs[static_cast<size_t>(j)];
    const int c = interface_.column(PairId(j));
    const int nt = pair.numTangents();
    pr.p = ws.r[c];
    pr.q_t = ws.r.segment(c + 1, nt);
    pr.penetration = ws.z[c] - pair.gap();
    pr.z_t = ws.z.segment(c + 1, nt);
    pr.in_lcp = ws.in_lcp[static_cast<size_t>(j)];
    pr.damped = ws.damped[static_cast<size_t>(j)] || (ws.any_tension && ws.engaged[static_cast<size_t>(j)]);
    pr.stability_margin = stabilityMargin(pair.normalLaw().piecewise(), W(c, c));
    if (pr.in_lcp) ++result.pairs_in_lcp;
    // s = z_T - C_T q_T: the stick equation (q_T = 0 when open: the slip follows z_T).
    if (const auto* tl = pair.tangentialLaw()) pr.slip = pr.z_t - tl->stickCompliance() * pr.q_t;
    SetPairTrialState(pair, pr.penetration, pr.slip);
    pr.status = classifyPair(pair, pr.penetration, pr.p, pr.slip, options_.status_tolerance);
    result.status[static_cast<size_t>(j)] = pr.status;
  }
  trial_status_ = result.status;
}

const ContactProblem::Result& ContactProblem::Solve(double time, const Vector& z_hat, const Matrix& W,
                                                    const LcpSolver& solver, const RateMap* rate) {
  CheckInputs(time, z_hat, W, rate);
  ResetResult();
  const bool any_damping = SelectPairs(z_hat, rate);
  SolveScreened(time, z_hat, W, solver, rate);
  if (any_damping) SolveDamped(time, z_hat, W, solver, rate);
  if (ws_->any_tension) SolveTension(time, z_hat, W, solver, rate, any_damping);
  FinishPairs(W);
  return result_;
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
