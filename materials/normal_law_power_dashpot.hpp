#pragma once
// Power-law dashpot: a power-law spring with a dashpot scaled so that the coefficient of
// restitution depends on alpha and p alone (the viscoelastic power-law family):
//
//     m x'' + alpha sqrt(m k) x^((p-1)/2) x' + k x^p = 0,   i.e. for the pair
//     p(d) = k d^p + c(d) d',   c(d) = alpha sqrt(m k) d^((p-1)/2)
//
// k [kN/m^p] > 0, p in [1, 3], alpha >= 0 (dimensionless), m [t] > 0 the reduced mass
// m1 m2 / (m1 + m2) of the impact. The dashpot acts on approach AND restitution (unlike
// materials/normal_law_jankowski.hpp). abut's force never pulls (max(0, ...),
// contact/contact_problem.hpp): the pair lets go when the total force returns to 0.
// Sources: p = 1, the linear dashpot (Kelvin-Voigt, c = alpha sqrt(m k), xi = alpha / 2;
// its no-tension e is the closed form of Schwager and Poeschel 2007, materials/
// normal_law_kelvin_voigt.hpp); p = 1.5, Tsuji, Tanaka and Ishida 1992 (Powder Technol.
// 71, 239-250: c ~ d^(1/4), "e independent of v0"); the viscoelastic Hertz case of
// Kuwabara and Kono 1987 and Brilliantov, Spahn, Hertzsch and Poeschel 1996 (Phys. Rev. E
// 53, 5382) has c ~ d^(1/2) (its e depends on v0); here c follows d^((p-1)/2) for any p.
//
// Why e does not depend on v0: with x = X s, t = T tau, the spring and inertia balance
// for X = v0 T and m X / T^2 = k X^p, i.e. X = (m v0^2 / k)^(1/(p+1)) ~ v0^(2/(p+1));
// the ratio of the dashpot to the spring force is then alpha sqrt(m / k) X^((1-p)/2) / T
// = alpha, so s(tau) and e = -s'(tau_end) depend on (p, alpha) alone, not on v0, k or m.
// The secant chords keep this when d_max is scaled like X (d_max ~ v0^(2/(p+1))): the
// chord form of k d^p through j d_max / N is the scaled copy of itself.
//
// Linearisation in abut (materials/penetration_dashpot.hpp, as Jankowski and Hunt-Crossley):
//  * k d^p by its secant interpolation through d_j = j d_max / N (p = 1: exactly linear,
//    one segment whatever N); choose d_max above the largest penetration,
//    ((p + 1) m v0^2 / (2 k))^(1/(p+1)) undamped;
//  * per step a linear dashpot c_n = c(d*) from the COMMITTED state, in both phases:
//      kCommitted:    d* = d_n                     (first order in dt)
//      kExtrapolated: d* = max(0, 2 d_n - d_{n-1}) (second order for constant steps and
//                     smooth c; c ~ d^((p-1)/2) is not differentiable at d = 0 for p < 3:
//                     order (p + 1) / 2, measured 1.27 for p = 1.5 and 1.61 for p = 2)
//    For p = 1 c is constant and both are exact: the dashpot's force then jumps to c v0
//    at impact, and RunImpact converges at first order (lib/studies/two_mass_impact.hpp).
//  * a pair that opens forgets its penetrations (c_n = c(0) again: 0 for p > 1).
// Measured against the reference ODE in docs/impact-laws/power_dashpot.md.
#include <string>

#include "materials/normal_law.hpp"
#include "materials/penetration_dashpot.hpp"

namespace abut::materials {

class PowerDashpotLaw final : public NormalLaw {
 public:
  using Linearisation = DashpotLinearisation;
  struct Options {
    int segments = 20;  // N >= 1 (at most 100000); 1 is used for p = 1
    Linearisation linearisation = Linearisation::kCommitted;
  };
  // Throws InputError(source, field_prefix + "k" | "p" | "alpha" | "m" | "d_max" | "segments", ...).
  PowerDashpotLaw(double k, double p, double alpha, double reduced_mass, double d_max, const Options& options,
                  const std::string& source = "<api>", const std::string& field_prefix = "");

  [[nodiscard]] std::string name() const override { return "power_dashpot"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<PowerDashpotLaw>(*this); }
  // The law before linearisation: k max(d, 0)^p [kN].
  [[nodiscard]] double exactForce(double d) const;
  // The exact dashpot c(d) = alpha sqrt(m k) max(d, 0)^((p-1)/2) [kN s/m] (p = 1: constant).
  [[nodiscard]] double dashpotAt(double d) const;
  [[nodiscard]] double stiffness() const { return k_; }
  [[nodiscard]] double exponent() const { return p_; }
  [[nodiscard]] double alpha() const { return alpha_; }
  [[nodiscard]] double reducedMass() const { return m_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override {
    return dashpotAt(history_.linearisationPoint(options_.linearisation));
  }
  [[nodiscard]] bool doHasDamping() const override { return alpha_ > 0.0; }
  void DoSetTrialPenetration(double d) override { history_.SetTrial(d); }
  void DoCommit() override { history_.Commit(); }
  void DoRevert() override { history_.Revert(); }

  double k_, p_, alpha_, m_;
  Options options_;
  PiecewiseLinearForm form_;
  PenetrationHistory history_;  // d_n, d_{n-1}
};

}  // namespace abut::materials
