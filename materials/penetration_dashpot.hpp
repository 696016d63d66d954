#pragma once
// The parts shared by the laws whose dashpot depends on the penetration, c = c(d)
// (materials/normal_law_hunt_crossley.hpp, normal_law_jankowski.hpp,
// normal_law_power_dashpot.hpp): the secant chords of their power-law spring and the
// per-step linearisation of c(d) from the committed state.
//
// The contact problem's c_n is constant within a step (materials/normal_law.hpp), so
// c(d) is taken at a penetration known at the start of the step:
//   kCommitted:    d_n                      (the committed penetration)
//   kExtrapolated: max(0, 2 d_n - d_{n-1})  (the end-of-step penetration extrapolated
//                                            from the last two committed ones)
// The equation of motion is enforced at the end of the step, where the exact
// coefficient is c(d_{n+1}): kCommitted lags it by one step (first order in dt);
// kExtrapolated is O(dt^2) off while the steps are equal and c is smooth (second
// order; a c(d) ~ d^q with q < 1 is not differentiable at d = 0, and the first steps of
// a contact lower the order, e.g. to 5/4 for q = 1/4, docs/impact-laws.md).
// A pair that opens (d <= 0) forgets its penetrations: the next contact starts from
// d_n = d_{n-1} = 0.
#include <string>

#include "materials/normal_law.hpp"

namespace abut::materials {

enum class DashpotLinearisation { kCommitted, kExtrapolated };

// The committed and trial penetrations (d_n, d_{n-1}) of a penetration-dependent
// dashpot, with trial / commit / revert as NormalLaw's state.
class PenetrationHistory {
 public:
  // The penetration the step's coefficient c(d) is taken at (above) [m]; 0 while open.
  [[nodiscard]] double linearisationPoint(DashpotLinearisation linearisation) const;
  // Was the last committed change of d an approach (d_n > d_{n-1})? False while open.
  [[nodiscard]] bool approaching() const { return committed_.d > committed_.d_before; }

  void SetTrial(double d) { trial_ = d > 0.0 ? State{d, committed_.d} : State{}; }
  void Commit() { committed_ = trial_; }
  void Revert() { trial_ = committed_; }

 private:
  struct State {
    double d = 0.0, d_before = 0.0;
  };
  State committed_, trial_;
};

// PiecewiseLinearForm::powerLawSecants(k, n, d_max, segments) after checking d_max > 0
// (finite) and segments in 1..100000: InputError(source, field_prefix + "d_max" |
// "segments", ...). The caller checks k and n.
[[nodiscard]] PiecewiseLinearForm checkedPowerLawSecants(double k, double n, double d_max, int segments,
                                                         const std::string& source, const std::string& field_prefix);

}  // namespace abut::materials
