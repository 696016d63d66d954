#pragma once
// TransientAnalysis: drives a TransientIntegrator over a ground motion, with
// the interface forces of a StepContact model solved at every step.
//
//     M u'' + C u' + K u = -M sum_k iota_k a_gk(t) - B r,     u(0) = 0, u'(0) = v0
//
// (v0 = 0, from rest, unless SetInitialVelocity() gives one: free bodies meeting
// at a given speed, lib/studies/two_mass_impact.hpp.)
//
// One step t_n -> t_n + h (DESIGN.md section 3):
//   1. the integrator gives K_hat = a0 M + a1 C + K and F_hat from its history;
//   2. the cached factor of K_hat (EffectiveStiffness) gives u_hat = K_hat^-1 F_hat;
//   3. the contact model solves its LCP from z_hat = B^T u_hat and W = B^T Phi;
//   4. u_{n+1} = u_hat - Phi r; the integrator commits u_{n+1} with the total load;
//   5. the contact model commits; recorders sample.
//
// Step control. kAccept keeps the fixed step whatever happens at the interface.
// kLocate compares the contact status at t_n + h with the committed one; if it
// changed, the first event time is found by TOMS 748 root finding on the
// contact model's event functions phi(tau) (continuous, their sign is the
// status) evaluated by trial steps of size tau, and the step is split there so
// that every sub-step keeps one status; the remainder of the step follows (it
// may hold further events). Houbolt continues with its variable-step cubic.
// Events closer than Options::min_substep_fraction * dt to either end of a step
// are not split off (the sub-step would be degenerate).
//
// Only transversal crossings are events: a row whose event function is within
// Options::event_dead_band of zero at either end of the step (a pair touching
// at rest with gap 0, a grazing contact, stick-slip under a vanishing normal
// force) changes status without a split. Such a change moves the response by
// less than the dead band (the event functions are lengths: penetration past a
// kink, slip increment, or stick margin times the stick compliance), while a
// split at it is wasted work: the status of a row sitting on its boundary flips
// with round-off. Trial steps of the root finding are never shorter than
// min_substep_fraction * dt (an event before that ends the first sub-step
// there), so no step sees nearly coincident times. A true chatter (Zeno) still
// stops with DivergenceError after max_events_per_step events in one step.
//
// kAdaptive (adaptive time stepping with local error control, one run): the step
// moves on the ladder dt / 2^k of lib/analysis/step_ladder.hpp (dt is dt_max, the
// lowest rung the smallest dt / 2^k >= Options::dt_min), each rung's K_hat
// factorised once and kept (the factor cache holds every rung). Each step's
// local error estimate e (TransientIntegrator::localErrorEstimate: Newmark and
// generalized-alpha from the change of acceleration, Houbolt from its cubic against
// the previous step's) gives the error ratio
//   one-step schemes (localErrorMeasure() kDisplacement):  eta = |e|_inf / (tolerance U h / duration),
//   Houbolt (kVelocity):                     eta = (|e|_inf / h) / (tolerance V h / duration),
// U the largest |u_i| so far (at least Options::displacement_floor: from rest the
// response is near zero, and its error relative to itself would hold the steps at
// dt_min for no gain), V the largest |u'_i| so far (at least
// Options::velocity_floor). Either way eta ~ h^2 and the phase error the step adds
// to an oscillation is about eta tolerance h / duration, so the run's phase error
// stays below the tolerance. eta > 1
// rejects the step (retried a rung or more lower; counted; nothing committed, so
// a multistep history does not advance) unless it is on the lowest rung, eta <= 1
// accepts it and the ladder picks the next rung (up by at most one rung, a
// doubling, per step). A step whose integrator has no estimate yet
// (localErrorEstimateAvailable() false: Houbolt's first step) is taken on the
// lowest rung and the next stays there. Contact events are located as with
// kLocate, but an event ends the step there (no remainder to a grid point) and
// the next step starts two rungs lower and grows back. There is no grid: every
// committed step is on_grid (history files sample at their interval from
// whatever steps were taken), the last step is cut to end at the duration.
// Integrators without an estimate (newmark with beta = 1/6) are refused with
// InputError at construction.
//
// LCP fallback, last resort: when the contact model's LCP is not solved by any
// method of its fallback chain (contact/lcp_fallback_chain.hpp; LcpNotSolvedError),
// the step is split: the analysis retries with half the step, then continues
// with sub-steps of that size to the grid point, halving again on a further
// failure, at most Options::max_lcp_step_splits times per nominal step and never
// below min_substep_fraction * dt; beyond that the error propagates. Each split
// is counted (TransientStatistics::lcp_step_splits), as are the LCPs the
// fallback solvers rescued (lcp_rescues); summary.json reports both. Off with
// Options::split_on_lcp_failure = false.
//
// Numerical trouble is reported, never hidden: a non-finite or exploding
// displacement throws DivergenceError with the time; a loss of P-property is
// the contact model's NotPMatrixError; an indefinite K_hat is the effective
// stiffness's LossOfDefinitenessError.
#include <functional>
#include <memory>
#include <vector>

#include "integrators/transient_integrator.hpp"
#include "lib/analysis/effective_stiffness.hpp"
#include "lib/analysis/recorder.hpp"
#include "lib/analysis/step_contact.hpp"
#include "lib/analysis/step_ladder.hpp"

namespace abut::inline analysis {

// One component of the ground motion: a_g(t) [m/s^2] along the influence vector.
struct GroundInput {
  std::function<double(double)> acceleration;
  Vector influence;  // reduced displacements of a unit rigid ground displacement
};

enum class StepControl { kAccept, kLocate, kAdaptive };

struct TransientOptions {
  double dt = 0.005;        // nominal step [s], > 0; kAdaptive: the largest step dt_max
  double duration = 5.0;    // [s], > 0
  StepControl step_control = StepControl::kAccept;
  double event_tolerance = 1e-9;  // [s] width of the bracket the event time is located to
  double event_dead_band = 1e-9;  // [m] |phi| at most this at a step end is not a crossing (>= 0)
  double min_substep_fraction = 1e-3;  // events closer than this * dt to a step end are not split off
  int max_events_per_step = 32;  // more events in one step than this: DivergenceError (chattering)
  double divergence_limit = 1e3;  // [m, rad] |u| beyond it is a divergence
  bool split_on_lcp_failure = true;  // halve the step when no LCP method solves it (above)
  int max_lcp_step_splits = 12;      // halvings per nominal step before giving up (>= 0)
  // kAdaptive only (see the file comment and lib/analysis/step_ladder.hpp):
  double tolerance = 1e-3;  // relative accumulated local error, in (0, 1)
  double dt_min = 0.0;      // [s] smallest step, in (0, dt]; 0: dt / 1024
  double safety = 0.8;      // step-size safety factor in (0, 1]
  double displacement_floor = 1e-4;  // [m, rad] > 0: the displacement scale U is at least this
  double velocity_floor = 1e-2;      // [m/s, rad/s] > 0: Houbolt's velocity scale V is at least this
                                     // (displacement_floor x 100 rad/s)
  // More nominal steps (duration / dt) than this is refused before the run starts
  // (InputError): a dt of 1e-9 s or a duration of 5e9 s would run for ever.
  long max_steps = 10'000'000;
};

// The number of nominal steps duration / dt, as a double (no overflow for any
// dt, duration > 0); the run makes ceil of it (less the remainder rule).
inline double nominalSteps(const TransientOptions& o) { return o.duration / o.dt; }

struct TransientStatistics {
  long steps = 0;              // committed nominal steps
  long substeps = 0;           // extra sub-steps inserted at events
  long trial_steps = 0;        // steps evaluated during event location
  long lcp_solves = 0;
  long lcp_iterations = 0;
  contact::LcpRescueCounts lcp_rescues;  // LCP solves rescued, per fallback method (trial steps included)
  long lcp_step_splits = 0;    // step halvings after an LCP no method solved
  // kAdaptive: steps are the accepted ladder steps, substeps those a contact event ended.
  bool adaptive = false;            // the run was kAdaptive
  long rejected_steps = 0;          // steps retried lower for their error estimate
  long steps_over_tolerance = 0;    // steps accepted on the lowest rung although eta > 1
  double smallest_step = 0.0;       // [s] of the committed ladder steps (event-ended and the last cut step excluded)
  double largest_step = 0.0;        // [s] likewise
  int factorizations = 0;
  double factorization_seconds = 0.0;  // wall time (steady clock) of the factorizations (with Phi, W) [s]
};

class TransientAnalysis final {
 public:
  // system: the reduced M, C, K (K including G); blocks: the structures' DOF
  // ranges; B: interface columns (n x nc, may be empty with contact == nullptr).
  // All referenced objects must outlive the analysis.
  TransientAnalysis(const integrators::SecondOrderSystem& system, std::vector<DofBlock> blocks,
                    std::vector<GroundInput> ground, const SparseMatrix& B, StepContact* contact,
                    integrators::TransientIntegrator& integrator, TransientOptions options);

  // The velocity u'(0) [m/s] of the next Run() (size n, finite; default zero: from rest).
  // Throws InputError for a wrong size or a non-finite entry.
  void SetInitialVelocity(const Vector& v0);
  // Runs from u(0) = 0, u'(0) = v0 at t = 0 to the duration; Record() at t = 0 and after every step.
  TransientStatistics Run(Recorder& recorder);

  const TransientOptions& options() const { return options_; }

 private:
  struct Trial {
    Vector u_hat, u, f, z, ag, zdot_offset;
    Vector rhs, velocity, zero, error;  // work vectors: a step allocates nothing once they are sized
    const StepContactResult* contact = nullptr;
  };
  // Evaluates a step of size h from the committed state (nothing committed).
  void TrialStep(double h, Trial& trial);
  void CommitStep(double h, Trial& trial, Recorder& recorder, bool on_grid);
  // One attempt from t_ with step h (to_grid: h reaches the grid point t_grid):
  // trial, event location, commit. True when t_grid was reached.
  bool Advance(double h, bool to_grid, double t_grid, Trial& trial, Recorder& recorder, int& events);
  // Whether the trial's status change is a transversal crossing (an event to locate).
  bool needsLocation(double h, const Trial& trial, double min_sub) const;
  // The stepping loop of kAdaptive after the start (see the file comment).
  void RunAdaptive(Trial& trial, Recorder& recorder);
  void Load(double t, Vector& f, Vector& ag) const;
  double LocateEvent(double h, double shortest, const Vector& phi0, const Vector& phi1);
  // Row i crosses transversally between phi_a and phi_b (opposite signs, both
  // beyond the dead band).
  bool crosses(double phi_a, double phi_b) const;

  integrators::SecondOrderSystem system_;
  std::vector<GroundInput> ground_;
  std::vector<Vector> m_iota_;
  const SparseMatrix& B_;
  SparseMatrix Bt_;
  StepContact* contact_;
  integrators::TransientIntegrator& integrator_;
  TransientOptions options_;
  StepLadder ladder_;  // kAdaptive's steps (built, unused, for the other controls)
  EffectiveStiffness stiffness_;
  TransientStatistics stats_;
  double t_ = 0.0;
  Vector r_committed_, z_committed_;
  Vector v0_;  // initial velocity; empty: zero
  contact::InterfaceStatus status_committed_;
};

}  // namespace abut::analysis
