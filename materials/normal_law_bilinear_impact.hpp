#pragma once
// Bilinear impact law with hysteresis (Muthukumar and DesRoches 2006, "A Hertz contact
// model with non-linear damping for pounding simulation", Earthquake Eng. Struct. Dyn.
// 35, 811-828; OpenSees' ImpactMaterial, K1, K2, delta_y): the force stays in the band
// between two parallel lines of slope K2,
//
//     lower  p = K2 d,          upper  p = K1 delta_y + K2 (d - delta_y),
//
// and moves inside it with slope K1: from the fresh state the pair loads along K1 up to
// delta_y, then along the upper line (K2); unloading goes down along K1 to the lower
// line and along it to 0 at d = 0. One impact to delta_m dissipates the area of that
// parallelogram, (K1 - K2) delta_y (delta_m - delta_y).
//
// Parameters: K1 > K2 >= 0 [kN/m], delta_y > 0 [m] directly, or the design equations
// (OpenSees ImpactMaterial documentation, after Muthukumar 2003) from a Hertz stiffness
// K_h [kN/m^1.5], a target restitution e in (0, 1], the largest penetration expected
// delta_m > 0 [m] and a = delta_y / delta_m in (0, 1) (0.1):
//     K_eff = K_h sqrt(delta_m),     dE = K_h delta_m^2.5 (1 - e^2) / 5,
//     delta_y = a delta_m,  K1 = K_eff + dE / (a delta_m^2),  K2 = K_eff - dE / ((1 - a) delta_m^2)
// so that the loop to delta_m dissipates exactly dE (the parallelogram's area is
// (K1 - K2) a (1 - a) delta_m^2 = dE) and its peak force is K_eff delta_m. dE is the
// Hertz energy k_h delta_m^2.5 / 2.5 times (1 - e^2) / 2: the loss of an impact with
// restitution e if the Hertz law stored it.
//
// Per step (normal_law.hpp: holonomic within a step, memory from the next step on) the
// law is the branch through the committed state: with d_a the penetration where the
// current K1 branch meets the lower line (d_a = 0 fresh),
//     p(d) = K2 d on [0, d_a],  K2 d_a + K1 (d - d_a) on [d_a, d_a + delta_y],  upper line beyond,
// i.e. kinks {0, d_a, d_a + delta_y} with slope changes {K2, K1 - K2, K2 - K1}
// ({0, delta_y}, {K1, K2 - K1} when d_a = 0): the same clamp of K1 from the committed
// point between the two lines as ImpactMaterial's. Commit: d_a = min(max(d_a, d - delta_y), d).
// An open step (d <= 0) changes nothing (the contract: large interfaces do not visit
// open pairs); so after an impact d_a keeps the last committed penetration on the lower
// line, at most one step's change of d, and the next impact starts along K2 up to it: an
// O(dt) difference from ImpactMaterial's reset (which the contact problem would need to
// see every open pair for).
#include <string>

#include "materials/normal_law.hpp"

namespace abut::materials {

class BilinearImpactLaw final : public NormalLaw {
 public:
  struct Design {
    double k1, k2, delta_y;    // [kN/m], [kN/m], [m]
    double k_eff, dissipated;  // K_eff [kN/m], dE [kJ]
  };
  // Throws InputError(source, field_prefix + "k1" | "k2" | "delta_y", ...).
  BilinearImpactLaw(double k1, double k2, double delta_y, const std::string& source = "<api>",
                    const std::string& field_prefix = "");

  // The design equations above. No check: the caller validates k_h > 0, e in (0, 1], delta_m > 0, a in (0, 1).
  [[nodiscard]] static Design design(double k_h, double e, double delta_m, double a = 0.1);

  [[nodiscard]] std::string name() const override { return "bilinear_impact"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<BilinearImpactLaw>(*this); }
  // d_a of the committed state [m].
  [[nodiscard]] double offset() const { return d_a_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  void DoSetTrialPenetration(double d) override;
  void DoCommit() override;
  void DoRevert() override { trial_d_a_ = d_a_; }
  // The branch through d_a.
  [[nodiscard]] PiecewiseLinearForm branch(double d_a) const;

  double k1_, k2_, delta_y_;
  double d_a_ = 0.0, trial_d_a_ = 0.0;
  PiecewiseLinearForm form_;
};

}  // namespace abut::materials
