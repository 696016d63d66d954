#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline ground {

AnalyticDecayingSine::AnalyticDecayingSine(const Options& o) : GroundMotion(o.name), options_(o) {
  if (!std::isfinite(o.u0)) throw InputError("<api>", "AnalyticDecayingSine.u0", fmt::format("{}", o.u0), "a finite amplitude [m]");
  if (!(o.decay >= 0.0) || !std::isfinite(o.decay))
    throw InputError("<api>", "AnalyticDecayingSine.decay", fmt::format("{}", o.decay), "a finite rate >= 0 [1/s]");
  if (!(o.omega > 0.0) || !std::isfinite(o.omega))
    throw InputError("<api>", "AnalyticDecayingSine.omega", fmt::format("{}", o.omega), "a finite frequency > 0 [rad/s]");
  if (!(o.duration > 0.0) || !std::isfinite(o.duration))
    throw InputError("<api>", "AnalyticDecayingSine.duration", fmt::format("{}", o.duration), "a finite duration > 0 [s]");
}

double AnalyticDecayingSine::doAcceleration(double t) const {
  if (t < 0.0) return 0.0;
  const double b = options_.decay, w = options_.omega;
  return options_.u0 * std::exp(-b * t) * ((b * b - w * w) * std::sin(w * t) - 2.0 * b * w * std::cos(w * t));
}

std::optional<double> AnalyticDecayingSine::doDisplacement(double t) const {
  if (t < 0.0) return 0.0;
  return options_.u0 * std::exp(-options_.decay * t) * std::sin(options_.omega * t);
}

std::optional<double> AnalyticDecayingSine::doVelocity(double t) const {
  if (t < 0.0) return 0.0;
  const double b = options_.decay, w = options_.omega;
  return options_.u0 * std::exp(-b * t) * (w * std::cos(w * t) - b * std::sin(w * t));
}

}  // namespace abut::ground
