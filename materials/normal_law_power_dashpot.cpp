#include "materials/normal_law_power_dashpot.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

PowerDashpotLaw::PowerDashpotLaw(double k, double p, double alpha, double reduced_mass, double d_max,
                                 const Options& options, const std::string& source, const std::string& field_prefix)
    : k_(k), p_(p), alpha_(alpha), m_(reduced_mass), options_(options) {
  if (!std::isfinite(k) || k <= 0.0)
    throw InputError(source, field_prefix + "k", fmt::format("{}", k), "a finite contact stiffness > 0 [kN/m^p]");
  if (!std::isfinite(p) || p < 1.0 || p > 3.0)
    throw InputError(source, field_prefix + "p", fmt::format("{}", p), "an exponent in [1, 3] (1: linear, 1.5: Hertz)");
  if (!std::isfinite(alpha) || alpha < 0.0)
    throw InputError(source, field_prefix + "alpha", fmt::format("{}", alpha),
                     "a finite dimensionless damping factor alpha >= 0");
  if (!std::isfinite(reduced_mass) || reduced_mass <= 0.0)
    throw InputError(source, field_prefix + "m", fmt::format("{}", reduced_mass),
                     "the reduced mass m1 m2 / (m1 + m2) > 0 [t]");
  // p = 1: k d is its own chord; one segment, still checking the inputs' ranges.
  form_ = checkedPowerLawSecants(k, p, d_max, options.segments, source, field_prefix);
  if (p == 1.0) form_ = PiecewiseLinearForm::powerLawSecants(k, 1.0, d_max, 1);
}

double PowerDashpotLaw::exactForce(double d) const { return d > 0.0 ? k_ * std::pow(d, p_) : 0.0; }

double PowerDashpotLaw::dashpotAt(double d) const {
  // pow(0, 0) = 1: for p = 1 c is the constant alpha sqrt(m k), also at d = 0.
  return alpha_ * std::sqrt(m_ * k_) * std::pow(std::max(d, 0.0), 0.5 * (p_ - 1.0));
}

}  // namespace abut::materials
