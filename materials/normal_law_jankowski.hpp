#pragma once
// Jankowski's nonlinear viscoelastic pounding law (Jankowski 2005, "Non-linear
// viscoelastic modelling of earthquake-induced structural pounding", Earthquake Eng.
// Struct. Dyn. 34, 595-611): a Hertz spring with a dashpot that acts on approach only,
//
//     p = beta d^1.5 + c d'    while approaching (d' > 0)
//     p = beta d^1.5           during restitution (d' <= 0)
//     c = 2 xi sqrt(beta sqrt(d) m1 m2 / (m1 + m2))
//     xi = 9 sqrt(5) / 2 (1 - e^2) / (e (e (9 pi - 16) + 16))
//
// beta [kN/m^1.5] > 0, m = m1 m2 / (m1 + m2) [t] > 0 the reduced mass, and xi >= 0
// directly or from a target coefficient of restitution e in (0, 1] (Jankowski's
// formula, an approximate energy balance: the e reached is measured against an
// independent integration of the ODE in docs/impact-laws/jankowski.md). c ~ d^(1/4) d' scales like
// the spring (x ~ v0^(4/5)), so e does not depend on v0.
//
// Linearisation in abut (as materials/normal_law_hunt_crossley.hpp):
//  * beta d^1.5 by its secant interpolation through d_j = j d_max / N;
//  * per step a linear dashpot with a coefficient from the COMMITTED state
//    (materials/penetration_dashpot.hpp): the phase from the sign of the last committed
//    change of d (approach: d_n > d_{n-1}; the first step of a contact has c = 0 anyway,
//    as d_n = 0), and
//      kCommitted:    c_n = 2 xi sqrt(beta sqrt(d_n) m)
//      kExtrapolated: the same at max(0, 2 d_n - d_{n-1})
//    first and second order in dt respectively for the dashpot's coefficient; the phase
//    switch lags by up to a step (the dashpot force there is c d' with d' = O(dt)).
//  * a pair that opens forgets its penetrations (c_n = 0 again).
#include <string>

#include "materials/normal_law.hpp"
#include "materials/penetration_dashpot.hpp"

namespace abut::materials {

class JankowskiLaw final : public NormalLaw {
 public:
  using Linearisation = DashpotLinearisation;
  struct Options {
    int segments = 20;  // N >= 1 (at most 100000)
    Linearisation linearisation = Linearisation::kCommitted;
  };
  // Throws InputError(source, field_prefix + "beta" | "xi" | "m" | "d_max" | "segments", ...).
  JankowskiLaw(double beta, double xi, double reduced_mass, double d_max, const Options& options,
               const std::string& source = "<api>", const std::string& field_prefix = "");

  // Jankowski's xi for a target e (e = 1: 0). No check: the caller validates e in (0, 1].
  [[nodiscard]] static double dampingRatioForRestitution(double e);

  [[nodiscard]] std::string name() const override { return "jankowski"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<JankowskiLaw>(*this); }
  // The law before linearisation: beta max(d, 0)^1.5 [kN].
  [[nodiscard]] double exactForce(double d) const;
  // The exact approach dashpot 2 xi sqrt(beta sqrt(d) m) at penetration d [kN s/m].
  [[nodiscard]] double dashpotAt(double d) const;
  [[nodiscard]] double stiffness() const { return beta_; }
  [[nodiscard]] double dampingRatio() const { return xi_; }
  [[nodiscard]] double reducedMass() const { return m_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override;
  [[nodiscard]] bool doHasDamping() const override { return xi_ > 0.0; }
  void DoSetTrialPenetration(double d) override { history_.SetTrial(d); }
  void DoCommit() override { history_.Commit(); }
  void DoRevert() override { history_.Revert(); }

  double beta_, xi_, m_;
  Options options_;
  PiecewiseLinearForm form_;
  PenetrationHistory history_;  // d_n, d_{n-1}
};

}  // namespace abut::materials
