#pragma once
// Kelvin-Voigt impact law: a linear spring k in parallel with a linear dashpot c
// while in contact (the linear viscoelastic model of pounding, Anagnostopoulos 1988):
//
//     p = k d + c d'        while in contact, d the penetration [m]
//
// i.e. the linear law (1) of normal_law.hpp with one kink d_0 = 0, k_0 = k, and the
// contact problem's viscous damping c_n = c (contact/contact_problem.hpp).
//
// Parameters: k [kN/m] and either c [kN s/m] directly or a target coefficient of
// restitution e in (0, 1] with the reduced mass m = m1 m2 / (m1 + m2) [t] of the
// impact it is calibrated for (Anagnostopoulos 1988, from the damped oscillator's
// half cycle, Goldsmith 1960):
//
//     xi = -ln e / sqrt(pi^2 + ln^2 e),     c = 2 xi sqrt(k m).
//
// Two variants (Options::tension; both give t_c and e as functions of xi alone, not
// of v0 or the masses):
//
//  * tension = true, the CLASSICAL model that calibration assumes: the dashpot may
//    pull while d > 0 (p = k d + c d' of either sign), the contact ends when d returns
//    to 0 (the contact problem's free normal force, contact/contact_problem.hpp). For
//    two free masses, with omega = sqrt(k/m), omega_d = omega sqrt(1 - xi^2), xi < 1:
//
//        e = exp(-pi xi / sqrt(1 - xi^2)),   t_c = pi / omega_d.
//
//  * tension = false (default): the total force is max(0, k d + c d')
//    (mu = max(0, p_el + c_n zdot_N), contact/contact_problem.hpp), so the pair lets
//    go when the total force returns to zero, before d does. For two free masses that
//    is the linear dashpot of Schwager and Poeschel (2007): with xi < 1/sqrt(2),
//
//        t_c = (pi - atan(2 xi sqrt(1 - xi^2) / (1 - 2 xi^2))) / omega_d,
//        e   = exp(-xi omega t_c) |cos(omega_d t_c) - xi / sqrt(1 - xi^2) sin(omega_d t_c)|,
//
//    a larger e than the target (0.550 for a target 0.5, xi = 0.215; 0.632 for 0.6;
//    measured in docs/impact-laws/kelvin_voigt.md).
//
// Scene files: "tension": true | false (default false) in the law's object.
#include <string>

#include "materials/normal_law.hpp"

namespace abut::materials {

class KelvinVoigtLaw final : public NormalLaw {
 public:
  struct Options {
    // The dashpot may pull while d > 0; the contact ends at d = 0 (classical). false:
    // no tension, the contact ends when k d + c d' returns to 0.
    bool tension = false;
  };

  // Throws InputError(source, field_prefix + "k" | "c", ...) for k <= 0, c < 0 or non-finite.
  KelvinVoigtLaw(double k, double c, const std::string& source = "<api>", const std::string& field_prefix = "");
  KelvinVoigtLaw(double k, double c, const Options& options, const std::string& source = "<api>",
                 const std::string& field_prefix = "");

  // xi = -ln e / sqrt(pi^2 + ln^2 e) (e = 1: 0). No check: the caller validates e in (0, 1].
  [[nodiscard]] static double dampingRatioForRestitution(double e);
  // c = 2 xi sqrt(k m) for that xi [kN s/m].
  [[nodiscard]] static double dampingForRestitution(double k, double reduced_mass, double e);

  [[nodiscard]] std::string name() const override { return "kelvin_voigt"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<KelvinVoigtLaw>(*this); }
  [[nodiscard]] double stiffness() const { return k_; }
  [[nodiscard]] double damping() const { return c_; }
  [[nodiscard]] bool tension() const { return options_.tension; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override { return c_; }
  [[nodiscard]] bool doAllowsTension() const override { return options_.tension; }

  double k_, c_;
  Options options_;
  PiecewiseLinearForm form_;
};

}  // namespace abut::materials
