#pragma once
// Hunt-Crossley impact law: a Hertz-type spring with a dashpot proportional to the
// same power of the penetration (Hunt and Crossley 1975):
//
//     p = k d^n + chi d^n d'  = k d^n (1 + alpha d'),   alpha = chi / k [s/m]
//
// k [kN/m^n] > 0, n in [1, 3] (1.5: Hertz), chi [kN s/m^(n+1)] >= 0. The damping force
// vanishes at d = 0, so the force is continuous at impact and at separation. abut's
// dashpot never pulls (mu = max(0, p_el + c_n zdot_N), contact/contact_problem.hpp):
// the total force is max(0, k d^n (1 + alpha d')), which only matters when the
// rebound speed exceeds 1 / alpha (Flores' chi at a target e < 3/8; docs/impact-laws/hunt_crossley.md).
//
// chi directly, or from a target coefficient of restitution e in (0, 1] and the
// impact velocity v0 > 0 it is calibrated for (hysteresisFactor below):
//   hunt_crossley        chi = 3 k (1 - e) / (2 v0)       Hunt and Crossley 1975 (small 1 - e)
//   lankarani_nikravesh  chi = 3 k (1 - e^2) / (4 v0)     Lankarani and Nikravesh 1990 (ASME J.
//                                                          Mech. Des. 112; e close to 1)
//   flores               chi = 8 k (1 - e) / (5 e v0)     Flores, Machado, Silva and Martins 2011
//                                                          (Multibody Syst. Dyn. 25, 357-375)
// The three derive from an energy balance over a Hertz cycle approximated for e near 1;
// they reach their target only approximately (the achieved e, measured against an
// independent integration of m x'' + chi x^n x' + k x^n = 0, is in docs/impact-laws/hunt_crossley.md).
// With chi proportional to k / v0, e depends on e_target alone, not on v0, k or the masses
// (dimensional analysis of the single-impact ODE: e is a function of alpha v0).
//
// Linearisation in abut:
//  * the elastic part k d^n by its secant interpolation through d_j = j d_max / N
//    (PiecewiseLinearForm::powerLawSecants, as materials/normal_law_hertz.hpp for n = 1.5):
//    choose d_max above the largest penetration expected;
//  * the dashpot, per step, as a linear dashpot c_n with an explicit coefficient from
//    the COMMITTED state (the contact problem's c_n is constant within a step;
//    materials/penetration_dashpot.hpp):
//      kCommitted:   c_n = chi d_n^n                       (d_n the start-of-step penetration)
//      kExtrapolated: c_n = chi max(0, 2 d_n - d_{n-1})^n   (the end-of-step penetration
//                    extrapolated from the last two committed ones, for constant steps)
//    The equation of motion is enforced at the end of the step, where the exact
//    coefficient is chi d_{n+1}^n: kCommitted lags it by one step, an O(dt) error in the
//    dashpot force, so e converges at FIRST order in dt; kExtrapolated's coefficient is
//    O(dt^2) off while the steps are equal (second order; a step split by event
//    location or step control makes that step's extrapolation first order again).
//    Measured in tests/lib/studies/two_mass_impact_test.cpp and docs/impact-laws/hunt_crossley.md.
//  * a pair that opens (a committed d <= 0) forgets its penetration: c_n = 0 again
//    (normal_law.hpp: hasDamping() is true whenever chi > 0, so the coupling visits it).
#include <string>

#include "materials/normal_law.hpp"
#include "materials/penetration_dashpot.hpp"

namespace abut::materials {

class HuntCrossleyLaw final : public NormalLaw {
 public:
  enum class DampingModel { kHuntCrossley, kLankaraniNikravesh, kFlores };
  using Linearisation = DashpotLinearisation;
  struct Options {
    double n = 1.5;     // exponent, in [1, 3]
    int segments = 20;  // N >= 1 (at most 100000)
    Linearisation linearisation = Linearisation::kCommitted;
  };
  // Throws InputError(source, field_prefix + "k" | "chi" | "d_max" | "n" | "segments", ...).
  HuntCrossleyLaw(double k, double chi, double d_max, const Options& options, const std::string& source = "<api>",
                  const std::string& field_prefix = "");

  // alpha = chi / k [s/m] of the model for a target e and impact velocity v0 (table above).
  // No check: the caller validates e in (0, 1] and v0 > 0.
  [[nodiscard]] static double hysteresisFactor(DampingModel model, double e, double v0);

  [[nodiscard]] std::string name() const override { return "hunt_crossley"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<HuntCrossleyLaw>(*this); }
  // The law before linearisation: k max(d, 0)^n [kN].
  [[nodiscard]] double exactForce(double d) const;
  // The exact dashpot coefficient chi max(d, 0)^n at penetration d [kN s/m].
  [[nodiscard]] double dashpotAt(double d) const;
  [[nodiscard]] double stiffness() const { return k_; }
  [[nodiscard]] double chi() const { return chi_; }
  [[nodiscard]] double exponent() const { return options_.n; }
  [[nodiscard]] double maxPenetration() const { return d_max_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override;
  [[nodiscard]] bool doHasDamping() const override { return chi_ > 0.0; }
  void DoSetTrialPenetration(double d) override { history_.SetTrial(d); }
  void DoCommit() override { history_.Commit(); }
  void DoRevert() override { history_.Revert(); }

  double k_, chi_, d_max_;
  Options options_;
  PiecewiseLinearForm form_;
  PenetrationHistory history_;  // d_n, d_{n-1}
};

}  // namespace abut::materials
