#include "materials/normal_law_hertz.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

HertzLaw::HertzLaw(double kh, double d_max, const Options& options, const std::string& source,
                   const std::string& field_prefix)
    : kh_(kh), d_max_(d_max), options_(options) {
  if (!std::isfinite(kh) || kh <= 0.0)
    throw InputError(source, field_prefix + "kh", fmt::format("{}", kh), "a finite Hertz stiffness > 0 [kN/m^1.5]");
  if (!std::isfinite(d_max) || d_max <= 0.0)
    throw InputError(source, field_prefix + "d_max", fmt::format("{}", d_max),
                     "a finite largest linearised penetration > 0 [m]");
  if (options.segments < 1 || options.segments > 100000)
    throw InputError(source, field_prefix + "segments", fmt::format("{}", options.segments),
                     "an integer number of linear segments in 1..100000");
  if (!std::isfinite(options.damping) || options.damping < 0.0)
    throw InputError(source, field_prefix + "damping", fmt::format("{}", options.damping),
                     "a finite contact damping coefficient c_n >= 0 [kN s/m]");
  form_ = PiecewiseLinearForm::powerLawSecants(kh, 1.5, d_max, options.segments);  // the chords of k d^1.5
}

double HertzLaw::exactForce(double d) const { return d > 0.0 ? kh_ * d * std::sqrt(d) : 0.0; }

}  // namespace abut::materials
