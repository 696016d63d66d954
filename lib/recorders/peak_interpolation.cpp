#include "lib/recorders/peak_interpolation.hpp"

#include <cmath>

namespace abut::inline recorders {

std::optional<InterpolatedPeak> ParabolicPeak(double t0, double q0, double t1, double q1, double t2, double q2) {
  const double h1 = t1 - t0, h2 = t2 - t1;
  if (!(h1 > 0.0 && h2 > 0.0)) return std::nullopt;  // also rejects NaN times
  const bool maximum = q1 > 0.0 && q0 > 0.0 && q2 > 0.0 && q1 >= q0 && q1 >= q2;
  const bool minimum = q1 < 0.0 && q0 < 0.0 && q2 < 0.0 && q1 <= q0 && q1 <= q2;
  if (!maximum && !minimum) return std::nullopt;
  // q(t1 + x) = q1 + b x + a x^2 through the three points (divided differences).
  const double d1 = (q1 - q0) / h1, d2 = (q2 - q1) / h2;
  const double a = (d2 - d1) / (h1 + h2);
  const double b = d1 + a * h1;
  if (a == 0.0 || !std::isfinite(a) || !std::isfinite(b)) return std::nullopt;  // flat: the sample is the peak
  const double x = -b / (2.0 * a);
  // An extremum of the three samples puts the vertex in [t0, t2]; rounding may not.
  if (!(x > -h1 && x < h2)) return std::nullopt;
  return InterpolatedPeak{q1 + x * (b + a * x), t1 + x};
}

}  // namespace abut::recorders
