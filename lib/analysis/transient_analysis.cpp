#include "lib/analysis/transient_analysis.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"
#include "lib/core/interrupt.hpp"
#include "lib/core/logging.hpp"

namespace abut::inline analysis {

namespace {
const SparseMatrix& emptyDamping(const integrators::SecondOrderSystem& s) {
  static const SparseMatrix empty;
  return s.C ? *s.C : empty;
}

StepLadderOptions ladderOptions(const TransientOptions& o) {
  StepLadderOptions l;
  l.dt_max = o.dt;
  l.dt_min = o.dt_min > 0.0 ? o.dt_min : o.dt / 1024.0;
  l.safety = o.safety;
  return l;
}

// Every rung of kAdaptive stays in the factor cache, with room for the sizes of event sub-steps.
EffectiveStiffness::Options stiffnessOptions(const TransientOptions& o, const StepLadder& ladder) {
  EffectiveStiffness::Options s;
  if (o.step_control == StepControl::kAdaptive) s.cache_capacity = ladder.rungs() + s.cache_capacity;
  return s;
}
}  // namespace

TransientAnalysis::TransientAnalysis(const integrators::SecondOrderSystem& system, std::vector<DofBlock> blocks,
                                     std::vector<GroundInput> ground, const SparseMatrix& B, StepContact* contact,
                                     integrators::TransientIntegrator& integrator, TransientOptions options)
    : system_(system),
      ground_(std::move(ground)),
      B_(B),
      Bt_(B.transpose()),
      contact_(contact),
      integrator_(integrator),
      options_(options),
      ladder_(ladderOptions(options)),
      stiffness_(*system.M, emptyDamping(system), *system.K, std::move(blocks), B, stiffnessOptions(options, ladder_)) {
  const int n = system_.size();
  if (!(options_.dt > 0.0) || !std::isfinite(options_.dt))
    throw InputError("<api>", "dt", std::to_string(options_.dt), "a time step > 0 [s]");
  if (!(options_.duration > 0.0) || !std::isfinite(options_.duration))
    throw InputError("<api>", "duration", std::to_string(options_.duration), "a duration > 0 [s]");
  if (options_.max_steps < 1)
    throw InputError("<api>", "max_steps", std::to_string(options_.max_steps), "a step limit >= 1");
  if (!(nominalSteps(options_) <= static_cast<double>(options_.max_steps)))
    throw InputError("<api>", "duration / dt", fmt::format("{:g} steps", nominalSteps(options_)),
                     fmt::format("at most max_steps = {} steps (TransientOptions::max_steps)", options_.max_steps));
  if (!(options_.event_tolerance > 0.0))
    throw InputError("<api>", "event_tolerance", std::to_string(options_.event_tolerance), "> 0 [s]");
  if (!(options_.event_dead_band >= 0.0) || !std::isfinite(options_.event_dead_band))
    throw InputError("<api>", "event_dead_band", std::to_string(options_.event_dead_band), "a length >= 0 [m]");
  if (options_.step_control == StepControl::kAdaptive) {
    if (!(options_.displacement_floor > 0.0) || !std::isfinite(options_.displacement_floor))
      throw InputError("<api>", "displacement_floor", fmt::format("{}", options_.displacement_floor), "> 0 [m]");
    if (!(options_.tolerance > 0.0 && options_.tolerance < 1.0))
      throw InputError("<api>", "tolerance", fmt::format("{}", options_.tolerance), "a relative accuracy in (0, 1)");
    if (!integrator_.estimatesLocalError())
      throw InputError("<api>", "integrator", integrator_.name(),
                       "an integrator with a local error estimate for adaptive step control (houbolt, newmark "
                       "with beta != 1/6, generalized-alpha)");
    if (!(options_.velocity_floor > 0.0) || !std::isfinite(options_.velocity_floor))
      throw InputError("<api>", "velocity_floor", fmt::format("{}", options_.velocity_floor), "> 0 [m/s]");
  }
  if (options_.max_lcp_step_splits < 0)
    throw InputError("<api>", "max_lcp_step_splits", std::to_string(options_.max_lcp_step_splits), "an integer >= 0");
  for (std::size_t k = 0; k < ground_.size(); ++k) {
    if (ground_[k].influence.size() != n)
      throw InputError("<api>", fmt::format("ground[{}].influence", k), std::to_string(ground_[k].influence.size()),
                       fmt::format("a vector of the system size {}", n));
    m_iota_.push_back(*system_.M * ground_[k].influence);
  }
  if (contact_ && contact_->columns() != B_.cols())
    throw InputError("<api>", "contact columns", std::to_string(contact_->columns()),
                     fmt::format("the {} columns of B", B_.cols()));
  if (contact_) {
    contact_->SetEventFunctionsWanted(options_.step_control != StepControl::kAccept);
    std::vector<int> structure_of_dof(static_cast<std::size_t>(n), -1);
    const auto& blocks = stiffness_.blocks();
    for (std::size_t s = 0; s < blocks.size(); ++s)
      for (int k = 0; k < blocks[s].size; ++k) structure_of_dof[static_cast<std::size_t>(blocks[s].offset + k)] = int(s);
    contact_->SetDofStructures(structure_of_dof);
  }
}

void TransientAnalysis::Load(double t, Vector& f, Vector& ag) const {
  f.setZero(system_.size());
  ag.resize(static_cast<int>(ground_.size()));
  for (std::size_t k = 0; k < ground_.size(); ++k) {
    ag(k) = ground_[k].acceleration(t);
    f.noalias() -= ag(k) * m_iota_[k];
  }
}

void TransientAnalysis::TrialStep(double h, Trial& trial) {
  ++stats_.trial_steps;
  const auto& factor = stiffness_.factor(integrator_.coefficients(h));
  Load(t_ + h, trial.f, trial.ag);
  integrator_.FormEffectiveLoad(h, trial.f, trial.rhs);
  stiffness_.Solve(factor, trial.rhs, trial.u_hat);
  if (contact_) {
    if (contact_->needsRate()) {
      // zdot_{n+1} = a1 z_{n+1} + B^T u'_{n+1}(u = 0): the integrator's affine velocity map.
      if (trial.zero.size() != system_.size()) trial.zero = Vector::Zero(system_.size());
      integrator_.FormVelocityAt(h, trial.zero, trial.velocity);
      trial.zdot_offset.noalias() = Bt_ * trial.velocity;
      contact_->SetRate(factor.coefficients.a1, trial.zdot_offset);
    }
    trial.z.noalias() = Bt_ * trial.u_hat;
    contact_->SetComplianceId(factor.id);
    trial.contact = &contact_->Solve(trial.z, factor.W, t_ + h);
    ++stats_.lcp_solves;
    stats_.lcp_iterations += trial.contact->lcp_iterations;
    stats_.lcp_rescues += trial.contact->lcp_rescues;
    // u = u_hat - Phi r and f -= B r over the nonzero forces only (most pairs are
    // open: r is sparse, and Phi, B are column-major).
    trial.u = trial.u_hat;
    const Vector& r = trial.contact->r;
    bool any = false;
    for (int c = 0; c < r.size(); ++c) {
      const double rc = r[c];
      if (rc == 0.0) continue;
      any = true;
      for (SparseMatrix::InnerIterator it(factor.Phi, c); it; ++it) trial.u[it.row()] -= it.value() * rc;
      for (SparseMatrix::InnerIterator it(B_, c); it; ++it) trial.f[it.row()] -= it.value() * rc;
    }
    if (any) trial.z.noalias() = Bt_ * trial.u;
  } else {
    trial.u = trial.u_hat;
    trial.contact = nullptr;
  }
  if (!trial.u.allFinite() || trial.u.cwiseAbs().maxCoeff() > options_.divergence_limit)
    throw DivergenceError(t_ + h, fmt::format("|u| reached {:.3g} (limit {:.3g}) with step {:.3g} s",
                                              trial.u.cwiseAbs().maxCoeff(), options_.divergence_limit, h));
}

void TransientAnalysis::CommitStep(double h, Trial& trial, Recorder& recorder, bool on_grid) {
  integrator_.Commit(h, trial.u, trial.f);
  t_ += h;
  if (contact_) {
    contact_->Commit();
    r_committed_ = trial.contact->r;
    status_committed_ = trial.contact->status;
    z_committed_ = trial.z;
  }
  const auto& s = integrator_.state();
  StepSample sample;
  sample.t = t_;
  sample.u = &s.u;
  sample.v = &s.v;
  sample.a = &s.a;
  sample.r = &r_committed_;
  sample.z = &z_committed_;
  sample.contact_status = &status_committed_;
  sample.ground_acceleration = &trial.ag;
  sample.on_grid = on_grid;
  recorder.Record(sample);
}

bool TransientAnalysis::crosses(double phi_a, double phi_b) const {
  const double band = options_.event_dead_band;
  return (phi_a > 0.0) != (phi_b > 0.0) && std::abs(phi_a) > band && std::abs(phi_b) > band;
}

// The first time in (0, h] at which an event function crosses (crosses()), given
// its values phi0 at 0 (committed) and phi1 at h. Returns the right end of the
// final bracket, so that a step of that size has the new status. Trial steps
// are never shorter than `shortest` (> 0): an event before it returns `shortest`
// (the integrators' variable-step formulas need distinct times, and the caller
// does not split off shorter sub-steps anyway).
double TransientAnalysis::LocateEvent(double h, double shortest, const Vector& phi0, const Vector& phi1) {
  auto changed = [&](double a, double b) { return crosses(a, b); };
  auto flipped = [](double a, double b) { return (a > 0.0) != (b > 0.0); };
  double hi = h;
  Vector phi_hi = phi1;
  Trial trial;
  const double a = std::min(shortest, h);
  TrialStep(a, trial);
  const Vector phi_a = trial.contact->event_functions;
  for (int guard = 0; guard < 64; ++guard) {
    // The row whose linear estimate of the crossing is earliest.
    int row = -1;
    double best = hi;
    for (int i = 0; i < phi0.size(); ++i) {
      if (!changed(phi0(i), phi_hi(i))) continue;
      const double est = hi * phi0(i) / (phi0(i) - phi_hi(i));
      if (row < 0 || est < best) row = i, best = est;
    }
    if (row < 0) return hi;
    // Already past it at the shortest step: the event is inside [0, a].
    if (hi <= a || flipped(phi0(row), phi_a(row))) return a;
    auto f = [&](double tau) {
      TrialStep(tau, trial);
      return trial.contact->event_functions(row);
    };
    boost::uintmax_t iters = 100;
    const double tol = options_.event_tolerance;
    const auto bracket = boost::math::tools::toms748_solve(
        f, a, hi, phi_a(row), phi_hi(row), [tol](double x, double y) { return y - x <= tol; }, iters);
    // No other row may change before the bracket: check its left end.
    const double lo = bracket.first;
    if (lo > a) {
      TrialStep(lo, trial);
      const Vector phi_lo = trial.contact->event_functions;
      bool earlier = false;
      for (int i = 0; i < phi0.size(); ++i) earlier = earlier || changed(phi0(i), phi_lo(i));
      if (earlier) {
        hi = lo;
        phi_hi = phi_lo;
        continue;
      }
    }
    return bracket.second;
  }
  return hi;
}

bool TransientAnalysis::needsLocation(double h, const Trial& trial, double min_sub) const {
  if (options_.step_control == StepControl::kAccept || !contact_ || trial.contact->status == status_committed_ ||
      !(h > 2.0 * min_sub))
    return false;
  // Only a transversal crossing is an event (see the header): status changes
  // within the dead band are taken with the step.
  const Vector& phi0 = contact_->committedEventFunctions();
  const Vector& phi1 = trial.contact->event_functions;
  for (int i = 0; i < phi0.size(); ++i)
    if (crosses(phi0(i), phi1(i))) return true;
  return false;
}

bool TransientAnalysis::Advance(double h, bool to_grid, double t_grid, Trial& trial, Recorder& recorder,
                                int& events) {
  const double min_sub = options_.min_substep_fraction * options_.dt;
  const auto commitWhole = [&] {
    CommitStep(h, trial, recorder, to_grid);
    if (to_grid) t_ = t_grid;
    return to_grid;
  };
  TrialStep(h, trial);
  if (!needsLocation(h, trial, min_sub)) return commitWhole();
  const Vector phi0 = contact_->committedEventFunctions();
  const Vector phi1 = trial.contact->event_functions;
  double tau = LocateEvent(h, min_sub, phi0, phi1);
  if (tau < min_sub) tau = std::min(min_sub, h);
  if (h - tau < min_sub) {
    TrialStep(h, trial);
    return commitWhole();
  }
  TrialStep(tau, trial);
  CommitStep(tau, trial, recorder, false);
  ++stats_.substeps;
  if (++events > options_.max_events_per_step)
    throw DivergenceError(t_, fmt::format("more than {} contact events inside one step of {:.3g} s (chattering); "
                                          "reduce dt or use fixed steps",
                                          options_.max_events_per_step, options_.dt));
  return false;
}

void TransientAnalysis::RunAdaptive(Trial& trial, Recorder& recorder) {
  const double T = options_.duration;
  const double fraction = options_.min_substep_fraction;
  stats_.adaptive = true;
  int rung = ladder_.lowest();  // from rest: start small
  double scale = 0.0;           // the largest |u_i| committed so far
  double v_scale = 0.0;         // the largest |u'_i| committed so far (kVelocity)
  const bool velocity_measure =
      integrator_.localErrorMeasure() == integrators::TransientIntegrator::LocalErrorMeasure::kVelocity;
  long committed = 0;
  while (T - t_ > 1e-12 * T) {
    ThrowIfInterrupted();
    // A step without an estimate (Houbolt's first) is taken on the lowest rung and not grown from.
    const bool estimated = integrator_.localErrorEstimateAvailable();
    if (!estimated) rung = ladder_.lowest();
    double h = ladder_.step(rung);
    const double rest = T - t_;
    const bool last = h >= rest * (1.0 - fraction);
    if (last) h = rest;
    bool event = false;
    try {
      TrialStep(h, trial);
      const double min_sub = fraction * h;
      if (needsLocation(h, trial, min_sub)) {
        const Vector phi0 = contact_->committedEventFunctions();
        const Vector phi1 = trial.contact->event_functions;
        const double tau = std::max(LocateEvent(h, min_sub, phi0, phi1), std::min(min_sub, h));
        if (h - tau >= min_sub) h = tau, event = true;
        TrialStep(h, trial);  // LocateEvent left its last trial
      }
    } catch (const LcpNotSolvedError&) {
      if (!options_.split_on_lcp_failure || rung >= ladder_.lowest()) throw;
      ++rung;
      ++stats_.lcp_step_splits;
      continue;
    }
    const double u_scale = std::max({scale, trial.u.lpNorm<Eigen::Infinity>(), options_.displacement_floor});
    double error = 0.0;
    if (estimated) {
      integrator_.FormLocalErrorEstimate(h, trial.u, trial.error);
      error = trial.error.lpNorm<Eigen::Infinity>();
    }
    // kVelocity (Houbolt): the step's phase error is |e| / (h V), not |e| / U (TransientIntegrator::localErrorMeasure).
    const double eta = velocity_measure
                           ? error / h / (options_.tolerance * std::max(v_scale, options_.velocity_floor) * h / T)
                           : error / (options_.tolerance * u_scale * h / T);
    if (eta > 1.0 && rung < ladder_.lowest()) {
      ++stats_.rejected_steps;
      rung = ladder_.afterRejected(rung, eta);
      continue;
    }
    if (eta > 1.0) ++stats_.steps_over_tolerance;
    CommitStep(h, trial, recorder, true);
    if (last && !event) t_ = T;
    scale = std::max(scale, integrator_.state().u.lpNorm<Eigen::Infinity>());
    if (velocity_measure) v_scale = std::max(v_scale, integrator_.state().v.lpNorm<Eigen::Infinity>());
    if (event) {
      ++stats_.substeps;
      rung = std::min(ladder_.afterAccepted(rung, eta) + 2, ladder_.lowest());
    } else {
      ++stats_.steps;
      if (!last) {
        stats_.smallest_step = stats_.smallest_step > 0.0 ? std::min(stats_.smallest_step, h) : h;
        stats_.largest_step = std::max(stats_.largest_step, h);
      }
      if (estimated) rung = ladder_.afterAccepted(rung, eta);
    }
    if (++committed > options_.max_steps)
      throw DivergenceError(t_, fmt::format("more than max_steps = {} adaptive steps (tolerance {:g}, dt_min {:g} s)",
                                            options_.max_steps, options_.tolerance, ladder_.step(ladder_.lowest())));
  }
}

void TransientAnalysis::SetInitialVelocity(const Vector& v0) {
  if (v0.size() != system_.size())
    throw InputError("<api>", "initial velocity", fmt::format("{} entries", v0.size()),
                     fmt::format("one per DOF ({})", system_.size()));
  if (!v0.allFinite()) throw InputError("<api>", "initial velocity", "not finite", "finite velocities [m/s]");
  v0_ = v0;
}

TransientStatistics TransientAnalysis::Run(Recorder& recorder) {
  const int n = system_.size();
  stats_ = {};
  t_ = 0.0;
  Vector f0, ag0;
  Load(0.0, f0, ag0);
  if (contact_) {
    // Pre-compressed pairs push from the start: their forces are part of the
    // initial load, so the consistent initial acceleration sees them.
    z_committed_ = Vector::Zero(B_.cols());
    r_committed_ = contact_->InitialForces(z_committed_);
    f0.noalias() -= B_ * r_committed_;
    status_committed_ = contact_->committedStatus();
  }
  integrator_.Start(system_, 0.0, Vector::Zero(n), v0_.size() == n ? v0_ : Vector::Zero(n), f0);
  {
    const auto& s = integrator_.state();
    StepSample sample{0.0, &s.u, &s.v, &s.a, &r_committed_, &z_committed_, &status_committed_, &ag0, true};
    recorder.Record(sample);
  }
  Trial trial;
  if (options_.step_control == StepControl::kAdaptive) {
    RunAdaptive(trial, recorder);
    recorder.Finish();
    stats_.factorizations = stiffness_.factorizations();
    stats_.factorization_seconds = stiffness_.factorizationSeconds();
    return stats_;
  }
  // A remainder shorter than min_substep_fraction * dt is not a step of its own
  // (Houbolt's cubic would see nearly coincident times): it joins the last step.
  const double ratio = options_.duration / options_.dt;
  long steps = std::lround(std::ceil(ratio - 1e-9));
  if (steps > 1 && ratio - std::floor(ratio) < options_.min_substep_fraction) steps = std::lround(std::floor(ratio));
  const double min_sub = options_.min_substep_fraction * options_.dt;
  for (long k = 1; k <= steps; ++k) {
    ThrowIfInterrupted();  // SIGINT / SIGTERM: stop at this step boundary (lib/core/interrupt.hpp)
    const double t_grid = k == steps ? options_.duration : std::min(k * options_.dt, options_.duration);
    // The nominal step is exactly dt (so that its K_hat factor is reused); only
    // the last step and the remainders after events differ.
    const double last = t_grid - (k - 1) * options_.dt;
    const double nominal = (k < steps || std::abs(last - options_.dt) < 1e-9 * options_.dt) ? options_.dt : last;
    bool at_grid_start = true;
    int events = 0, splits = 0;
    double cap = std::numeric_limits<double>::infinity();  // step limit after LCP failures
    for (;;) {
      double h = at_grid_start ? nominal : t_grid - t_;
      const bool to_grid = !(h > cap);
      if (!to_grid) h = cap;
      try {
        if (Advance(h, to_grid, t_grid, trial, recorder, events)) break;
        at_grid_start = false;  // a sub-step was committed
      } catch (const LcpNotSolvedError&) {
        // Last resort of the LCP fallback chain: a shorter step (see the header).
        if (!options_.split_on_lcp_failure || splits >= options_.max_lcp_step_splits || 0.5 * h < min_sub) throw;
        cap = 0.5 * h;
        ++splits;
        ++stats_.lcp_step_splits;
      }
    }
    ++stats_.steps;
  }
  recorder.Finish();
  stats_.factorizations = stiffness_.factorizations();
  stats_.factorization_seconds = stiffness_.factorizationSeconds();
  return stats_;
}

}  // namespace abut::analysis
