#include "materials/normal_law_jankowski.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "lib/core/errors.hpp"

namespace abut::materials {

JankowskiLaw::JankowskiLaw(double beta, double xi, double reduced_mass, double d_max, const Options& options,
                           const std::string& source, const std::string& field_prefix)
    : beta_(beta), xi_(xi), m_(reduced_mass), options_(options) {
  if (!std::isfinite(beta) || beta <= 0.0)
    throw InputError(source, field_prefix + "beta", fmt::format("{}", beta),
                     "a finite impact stiffness > 0 [kN/m^1.5]");
  if (!std::isfinite(xi) || xi < 0.0)
    throw InputError(source, field_prefix + "xi", fmt::format("{}", xi), "a finite impact damping ratio >= 0");
  if (!std::isfinite(reduced_mass) || reduced_mass <= 0.0)
    throw InputError(source, field_prefix + "m", fmt::format("{}", reduced_mass),
                     "the reduced mass m1 m2 / (m1 + m2) > 0 [t]");
  form_ = checkedPowerLawSecants(beta, 1.5, d_max, options.segments, source, field_prefix);
}

double JankowskiLaw::dampingRatioForRestitution(double e) {
  return 9.0 * std::sqrt(5.0) / 2.0 * (1.0 - e * e) / (e * (e * (9.0 * std::numbers::pi - 16.0) + 16.0));
}

double JankowskiLaw::exactForce(double d) const { return d > 0.0 ? beta_ * d * std::sqrt(d) : 0.0; }

double JankowskiLaw::dashpotAt(double d) const {
  return d > 0.0 ? 2.0 * xi_ * std::sqrt(beta_ * std::sqrt(d) * m_) : 0.0;
}

double JankowskiLaw::doDampingCoefficient() const {
  if (!history_.approaching()) return 0.0;  // restitution (or open)
  return dashpotAt(history_.linearisationPoint(options_.linearisation));
}

}  // namespace abut::materials
