#pragma once
// Normal (unilateral) contact laws: the compressive normal force p >= 0 of a pair
// as a function of its penetration d.
//
//     d = z_N - g       (z_N the approach, positive = closing; g the initial gap)
//     p(d) = sum_i k_i max(0, d - d_i),   d_0 = 0 < d_1 < ... < d_m          (1)
//
// (every law has its first kink at d_0 = 0, possibly with k_0 = 0; later kinks with
// a zero slope change are dropped.)
// Every law is represented, for the current step, by the kinks d_i and the slope
// CHANGES k_i of (1) (DESIGN.md section 1): the slope of segment r (d_r < d <= d_{r+1})
// is S_r = k_0 + ... + k_r; p = 0 for d <= 0 (no tension). Smooth laws (Hertz) are
// linearised into N segments, N an accuracy knob. The contact problem turns (1)
// into complementarity pairs, one per kink, and never asks the law anything else:
// a new law is one class deriving NormalLaw plus one registration
// (materials/law_registry.hpp); the contact problem does not change.
//
// Units: d in m, p in kN, stiffnesses in kN/m, damping coefficients in kN s/m.
//
// State (OpenSees style): the committed state is the one at the start of the step;
// SetTrialPenetration(d) records the end-of-step penetration as a trial, Commit()
// accepts it and Revert() drops it (event location re-solves a step several times).
// piecewise(), force() and broken() always describe the COMMITTED state: within a
// step the law is holonomic (force from the current d only); memory such as
// fracture acts from the next step on. An open pair (d <= 0) must not change the
// state: the coupling of large interfaces does not visit open pairs
// (lib/analysis/contact_coupling.hpp), so a law whose memory evolved at d <= 0 would be
// stepped wrongly there.
//
// Viscous contact damping (optional, c_n >= 0): the contact problem adds
// c_n * zdot_N to the force of a pair while the elastic force p(d) > 0 (see
// contact/contact_problem.hpp for the formulation). The law only carries c_n, the
// coefficient FOR THE CURRENT STEP: like piecewise(), dampingCoefficient() describes the
// committed state. A law may let c_n follow its state (e.g. c_n = chi d_n^n from the
// committed penetration d_n, materials/normal_law_hunt_crossley.hpp): an explicit
// per-step linearisation of a penetration-dependent dashpot, c_n(d) taken at the start
// of the step. Such a law answers hasDamping() = true even while c_n = 0 (a fresh or
// open pair): the coupling decides at set-up, from hasDamping(), whether the contact
// problem needs the integrator's rate map (lib/analysis/contact_coupling.cpp), and a
// damped interface is solved whole, every pair visited every step. So a damped law
// may, on the first commit of an open step (d <= 0), return its damping to its value
// at rest (the open pair forgets the penetration it had); further open steps change
// nothing (tests/contracts/normal_law_contract.hpp).
//
// Tension through the dashpot (optional, allowsTension(); the classical Kelvin-Voigt
// model, materials/normal_law_kelvin_voigt.hpp): the elastic force (1) is never
// negative, but while the END-OF-STEP penetration d > 0 the total force
// S_0 d + c_n zdot_N may be (the dashpot pulls); the contact ends when d returns to 0,
// and the force is 0 for d <= 0. The contact problem supports it for one-kink laws
// (kinks {0}, slope S_0 > 0: a linear spring) on frictionless pairs (a pulling force
// has no Coulomb cone; contact/interface.cpp refuses the pair); it matters only
// while c_n > 0. Like hasDamping(), allowsTension() is a property of the law, the
// same in every state.
#include <memory>
#include <string>
#include <vector>

namespace abut::materials {

// The piecewise-linear form (1) of a normal law.
struct PiecewiseLinearForm {
  std::vector<double> kinks;          // d_0 = 0 < d_1 < ... [m]; empty: p == 0 (a broken pair)
  std::vector<double> slope_changes;  // k_i [kN/m], same size as kinks

  // The form through the points (d_j, p_j), j = 0..m (d_0 = 0, p_0 = 0, d increasing;
  // the caller validates), continued beyond d_m with slope `slope_beyond`.
  [[nodiscard]] static PiecewiseLinearForm fromPoints(const std::vector<double>& d, const std::vector<double>& p,
                                                      double slope_beyond);
  // The secant interpolation of k d^n through d_j = j d_max / N, j = 0..N, continued
  // beyond d_max with the last secant slope (HertzLaw's linearisation for any exponent;
  // the caller validates k > 0, n > 0, d_max > 0, N >= 1).
  [[nodiscard]] static PiecewiseLinearForm powerLawSecants(double k, double n, double d_max, int segments);

  [[nodiscard]] int numKinks() const { return static_cast<int>(kinks.size()); }
  // p(d) by (1) [kN].
  [[nodiscard]] double force(double d) const;
  // The segment d lies on: -1 for d <= 0 (open), else the largest r with d > d_r.
  [[nodiscard]] int segment(double d) const;
  // Slope S_r of segment r (0 <= r < numKinks()) [kN/m].
  [[nodiscard]] double slope(int r) const;
  // The smallest segment slope min_r S_r (negative = softening) [kN/m]; 0 if no kinks.
  [[nodiscard]] double minSlope() const;
  // max_r |S_r| (a stiffness scale of the law) [kN/m]; 0 if no kinks.
  [[nodiscard]] double maxAbsSlope() const;
};

class NormalLaw {
 public:
  virtual ~NormalLaw() = default;

  // The law's registry name ("piecewise_linear", "linear", "hertz", ...).
  [[nodiscard]] virtual std::string name() const = 0;
  // A copy with the same parameters and state (each pair owns its instance).
  [[nodiscard]] virtual std::unique_ptr<NormalLaw> clone() const = 0;

  // Representation (1) for the current step (committed state). Empty when broken.
  [[nodiscard]] const PiecewiseLinearForm& piecewise() const;
  // p(d) from the committed state [kN]; 0 when broken. Throws InputError if d is not finite.
  [[nodiscard]] double force(double d) const;
  // Fracture memory: the pair has broken (committed) and never carries force again.
  [[nodiscard]] bool broken() const { return doBroken(false); }
  // Would the trial state be broken after Commit()?
  [[nodiscard]] bool trialBroken() const { return doBroken(true); }
  // Viscous contact damping coefficient c_n [kN s/m] for the current step, from the
  // committed state (0: none in this step).
  [[nodiscard]] double dampingCoefficient() const { return doDampingCoefficient(); }
  // Can the law carry damping in some state (c_n > 0 now or later)? Default: c_n > 0 now.
  [[nodiscard]] bool hasDamping() const { return doHasDamping(); }
  // May the dashpot pull while d > 0 (above)? Default: no (the force is max(0, p + c_n zdot_N)).
  [[nodiscard]] bool allowsTension() const { return doAllowsTension(); }

  // Records the end-of-step penetration d [m] as the trial state. Throws InputError if not finite.
  void SetTrialPenetration(double d);
  void Commit() { DoCommit(); }
  void Revert() { DoRevert(); }

 private:
  [[nodiscard]] virtual const PiecewiseLinearForm& doPiecewise() const = 0;
  [[nodiscard]] virtual bool doBroken(bool /*trial*/) const { return false; }
  [[nodiscard]] virtual double doDampingCoefficient() const { return 0.0; }
  [[nodiscard]] virtual bool doHasDamping() const { return doDampingCoefficient() > 0.0; }
  [[nodiscard]] virtual bool doAllowsTension() const { return false; }
  virtual void DoSetTrialPenetration(double /*d*/) {}
  virtual void DoCommit() {}
  virtual void DoRevert() {}
};

}  // namespace abut::materials
