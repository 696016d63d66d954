#include "materials/normal_law_kelvin_voigt.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "lib/core/errors.hpp"

namespace abut::materials {

KelvinVoigtLaw::KelvinVoigtLaw(double k, double c, const std::string& source, const std::string& field_prefix)
    : KelvinVoigtLaw(k, c, Options{}, source, field_prefix) {}

KelvinVoigtLaw::KelvinVoigtLaw(double k, double c, const Options& options, const std::string& source,
                               const std::string& field_prefix)
    : k_(k), c_(c), options_(options) {
  if (!std::isfinite(k) || k <= 0.0)
    throw InputError(source, field_prefix + "k", fmt::format("{}", k), "a finite contact stiffness > 0 [kN/m]");
  if (!std::isfinite(c) || c < 0.0)
    throw InputError(source, field_prefix + "c", fmt::format("{}", c), "a finite dashpot coefficient >= 0 [kN s/m]");
  form_.kinks = {0.0};
  form_.slope_changes = {k};
}

double KelvinVoigtLaw::dampingRatioForRestitution(double e) {
  const double ln_e = std::log(e);
  return -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
}

double KelvinVoigtLaw::dampingForRestitution(double k, double reduced_mass, double e) {
  return 2.0 * dampingRatioForRestitution(e) * std::sqrt(k * reduced_mass);
}

}  // namespace abut::materials
