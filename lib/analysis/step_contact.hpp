#pragma once
// StepContact: what the transient analysis needs of an interface model in one
// step. The analysis forms the free kinematics z_hat = B^T u_hat and the
// compliance W = B^T K_hat^-1 B of the step's effective stiffness; the contact
// model returns the interface forces r (stacked like the columns of B; nodal
// forces -B r) and keeps a trial state until Commit() or Revert().
//
// Step control needs two more things: a status per complementarity row (open,
// contact on segment k, stick, slip...) to see whether an event happened inside
// the step, and for each row a continuous event function whose sign is that
// status (for an LCP pair (v_i, w_i): phi_i = v_i - w_i, continuous in the data
// of a P-LCP and negative exactly while the row is inactive), so that the event
// time can be found by root finding.
//
// ContactCoupling (lib/analysis/contact_coupling.hpp) adapts contact::ContactProblem to it.
#include <vector>

#include "contact/interface_status.hpp"
#include "contact/lcp_fallback_chain.hpp"
#include "lib/core/types.hpp"

namespace abut::inline analysis {

struct StepContactResult {
  Vector r;                     // interface forces, one per column of B
  contact::InterfaceStatus status;  // one per pair (an event = any change)
  Vector event_functions;       // continuous, sign = row status
  int lcp_size = 0;
  int lcp_iterations = 0;
  contact::LcpRescueCounts lcp_rescues;  // LCPs of this solve rescued by a fallback method
};

class StepContact {
 public:
  virtual ~StepContact() = default;
  // Solves the interface problem at time t for free kinematics z_hat (size nc)
  // and compliance W (nc x nc, symmetric). The result becomes the trial state.
  virtual const StepContactResult& Solve(const Vector& z_hat, const SparseMatrix& W, double t) = 0;
  virtual void Commit() = 0;  // the last Solve() becomes the committed state
  virtual void Revert() = 0;  // drop the last Solve()
  // Committed status and event functions (those of the last committed step;
  // all-open, negative functions before the first).
  virtual const contact::InterfaceStatus& committedStatus() const = 0;
  virtual const Vector& committedEventFunctions() const = 0;
  virtual int columns() const = 0;

  // Viscous contact damping needs the rate of the interface kinematics at the end
  // of the step, zdot = a1 z + zdot_offset (the integrator's velocity formula,
  // affine in the new displacements). A model that needs it says so, and the
  // analysis calls SetRate() before every Solve().
  virtual bool needsRate() const { return false; }

  // The interface forces in the initial state (kinematics z0 = B^T u0), before
  // any step: nonzero for pre-compressed pairs (negative gap). They enter the
  // initial load so that the start is in equilibrium, and become the committed
  // state (status and event functions) of t = 0.
  virtual Vector InitialForces(const Vector& z0) { return Vector::Zero(z0.size()); }
  // Fixed steps never look at the event functions: an analysis without step
  // control says so, and a model may then leave them unevaluated (stale).
  virtual void SetEventFunctionsWanted(bool /*wanted*/) {}
  virtual void SetRate(double /*a1*/, const Vector& /*zdot_offset*/) {}
  // Optional knowledge a model may use to save work (defaults: ignored).
  // * The structure (independent block of K_hat) of each DOF, once: columns whose
  //   rows touch no common structure have W_ij = 0.
  // * Before every Solve(), an id of W that changes whenever W does (the
  //   analysis numbers its factorizations), so that what is derived from W can
  //   be kept across steps. Without it, W may differ at every call.
  virtual void SetDofStructures(const std::vector<int>& /*structure_of_dof*/) {}
  virtual void SetComplianceId(long /*id*/) {}
};

}  // namespace abut::analysis
