#pragma once
// EnergyRecorder: the energy balance of a run relative to the ground, an
// accuracy indicator of the time integration (DESIGN.md section 5).
//
//     E_kin(t) = 1/2 u'^T M u',   E_str(t) = 1/2 u^T K u      (K including G)
//     W_damp(t) = int_0^t u'^T C u' dt        (dissipated by viscous damping)
//     W_in(t)   = int_0^t u'^T f_g dt,  f_g = -M sum_k iota_k a_gk   (input of the ground)
//     W_int(t)  = -int_0^t u'^T B r dt        (work of the interface forces on the
//                 structures: stored in elastic contact while it lasts, lost in
//                 crushing, friction and contact damping)
//     balance error e(t) = E_kin + E_str + W_damp - W_in - W_int        (0 exactly)
//
// The integrals use the trapezoidal rule over the committed steps and sub-steps,
// so e(t) measures the integrator's (and the quadrature's) error; it shrinks with
// dt at the scheme's order. Units: kN m = kJ.
#include <vector>

#include "lib/analysis/recorder.hpp"

namespace abut::inline recorders {

struct EnergyState {
  double t = 0.0;
  double kinetic = 0.0, strain = 0.0, damping = 0.0, input = 0.0, interface = 0.0;
  double error() const { return kinetic + strain + damping - input - interface; }
};

class EnergyRecorder final : public Recorder {
 public:
  // M, C, K of the analysed system (C may be empty), the ground influence vectors
  // (one per ground component, in the analysis' order) and B (may have no columns).
  // All must outlive the recorder.
  EnergyRecorder(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K, std::vector<Vector> influence,
                 const SparseMatrix& B);
  void Record(const StepSample& sample) override;

  const EnergyState& current() const { return now_; }
  // max_t |e(t)| and max_t of the largest energy term (for a relative error).
  double maxError() const { return max_error_; }
  double maxEnergy() const { return max_energy_; }

 private:
  const SparseMatrix& M_;
  const SparseMatrix& C_;
  const SparseMatrix& K_;
  std::vector<Vector> m_iota_;
  const SparseMatrix& B_;
  bool started_ = false;
  EnergyState now_;
  double p_damp_ = 0.0, p_in_ = 0.0, p_int_ = 0.0;  // powers at the last sample
  double max_error_ = 0.0, max_energy_ = 0.0;
};

}  // namespace abut::recorders
