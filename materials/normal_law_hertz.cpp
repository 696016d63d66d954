#include "materials/normal_law_hertz.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "materials/penetration_dashpot.hpp"

namespace abut::materials {

HertzLaw::HertzLaw(double kh, double d_max, const Options& options, const std::string& source,
                   const std::string& field_prefix)
    : kh_(kh), d_max_(d_max), options_(options) {
  if (!std::isfinite(kh) || kh <= 0.0)
    throw InputError(source, field_prefix + "kh", fmt::format("{}", kh), "a finite Hertz stiffness > 0 [kN/m^1.5]");
  form_ = checkedPowerLawSecants(kh, 1.5, d_max, options.segments, source, field_prefix);  // the chords of k d^1.5
  if (!std::isfinite(options.damping) || options.damping < 0.0)
    throw InputError(source, field_prefix + "damping", fmt::format("{}", options.damping),
                     "a finite contact damping coefficient c_n >= 0 [kN s/m]");
}

double HertzLaw::exactForce(double d) const { return d > 0.0 ? kh_ * d * std::sqrt(d) : 0.0; }

}  // namespace abut::materials
