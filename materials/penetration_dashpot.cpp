#include "materials/penetration_dashpot.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

double PenetrationHistory::linearisationPoint(DashpotLinearisation linearisation) const {
  if (linearisation == DashpotLinearisation::kCommitted) return committed_.d;
  return std::max(0.0, 2.0 * committed_.d - committed_.d_before);
}

PiecewiseLinearForm checkedPowerLawSecants(double k, double n, double d_max, int segments, const std::string& source,
                                           const std::string& field_prefix) {
  if (!std::isfinite(d_max) || d_max <= 0.0)
    throw InputError(source, field_prefix + "d_max", fmt::format("{}", d_max),
                     "a finite largest linearised penetration > 0 [m]");
  if (segments < 1 || segments > 100000)
    throw InputError(source, field_prefix + "segments", fmt::format("{}", segments),
                     "an integer number of linear segments in 1..100000");
  return PiecewiseLinearForm::powerLawSecants(k, n, d_max, segments);
}

}  // namespace abut::materials
