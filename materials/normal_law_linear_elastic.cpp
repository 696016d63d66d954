#include "materials/normal_law_linear_elastic.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

LinearElasticLaw::LinearElasticLaw(double kc, const Options& options, const std::string& source,
                                   const std::string& field_prefix)
    : kc_(kc), options_(options) {
  if (!std::isfinite(kc) || kc <= 0.0)
    throw InputError(source, field_prefix + "kc", fmt::format("{}", kc), "a finite contact stiffness > 0 [kN/m]");
  if (!std::isfinite(options.damping) || options.damping < 0.0)
    throw InputError(source, field_prefix + "damping", fmt::format("{}", options.damping),
                     "a finite contact damping coefficient c_n >= 0 [kN s/m]");
  form_.kinks = {0.0};
  form_.slope_changes = {kc};
}

}  // namespace abut::materials
