#include "materials/normal_law_hunt_crossley.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

HuntCrossleyLaw::HuntCrossleyLaw(double k, double chi, double d_max, const Options& options, const std::string& source,
                                 const std::string& field_prefix)
    : k_(k), chi_(chi), d_max_(d_max), options_(options) {
  if (!std::isfinite(k) || k <= 0.0)
    throw InputError(source, field_prefix + "k", fmt::format("{}", k), "a finite contact stiffness > 0 [kN/m^n]");
  if (!std::isfinite(chi) || chi < 0.0)
    throw InputError(source, field_prefix + "chi", fmt::format("{}", chi),
                     "a finite dashpot factor chi >= 0 [kN s/m^(n+1)]");
  if (!std::isfinite(options.n) || options.n < 1.0 || options.n > 3.0)
    throw InputError(source, field_prefix + "n", fmt::format("{}", options.n), "an exponent in [1, 3] (1.5: Hertz)");
  form_ = checkedPowerLawSecants(k, options.n, d_max, options.segments, source, field_prefix);
}

double HuntCrossleyLaw::hysteresisFactor(DampingModel model, double e, double v0) {
  switch (model) {
    case DampingModel::kHuntCrossley:
      return 3.0 * (1.0 - e) / (2.0 * v0);
    case DampingModel::kLankaraniNikravesh:
      return 3.0 * (1.0 - e * e) / (4.0 * v0);
    case DampingModel::kFlores:
      return 8.0 * (1.0 - e) / (5.0 * e * v0);
  }
  return 0.0;
}

double HuntCrossleyLaw::exactForce(double d) const { return d > 0.0 ? k_ * std::pow(d, options_.n) : 0.0; }

double HuntCrossleyLaw::dashpotAt(double d) const { return d > 0.0 ? chi_ * std::pow(d, options_.n) : 0.0; }

double HuntCrossleyLaw::doDampingCoefficient() const {
  return dashpotAt(history_.linearisationPoint(options_.linearisation));
}

}  // namespace abut::materials
