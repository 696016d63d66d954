#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline ground {

TabulatedAcceleration::TabulatedAcceleration(double dt, std::vector<double> values, const Options& options)
    : GroundMotion(options.name), options_(options), values_(std::move(values)) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError(options.name, "dt", fmt::format("{}", dt), "a finite sampling step > 0 [s]");
  if (options.leading_zero) values_.insert(values_.begin(), 0.0);
  times_.resize(values_.size());
  for (std::size_t i = 0; i < times_.size(); ++i) times_[i] = static_cast<double>(i) * dt;
  dt_ = dt;
  Validate();
}

TabulatedAcceleration::TabulatedAcceleration(std::vector<double> times, std::vector<double> values,
                                             const Options& options)
    : GroundMotion(options.name), options_(options), times_(std::move(times)), values_(std::move(values)) {
  if (times_.size() != values_.size())
    throw InputError(options.name, "times", fmt::format("{} times for {} values", times_.size(), values_.size()),
                     "one time per value");
  if (!times_.empty() && options.leading_zero && times_.front() <= 0.0) {
    // The first value is at t = 0: move every sample one interval later first.
    const double shift = times_.size() > 1 ? times_[1] - times_[0] : 0.0;
    if (!(shift > 0.0))
      throw InputError(options.name, "leading_zero", "true", "at least two increasing times to shift by");
    for (double& t : times_) t += shift;
  }
  if (!times_.empty() && options.leading_zero) {
    times_.insert(times_.begin(), 0.0);
    values_.insert(values_.begin(), 0.0);
  }
  Validate();
}

void TabulatedAcceleration::Validate() const {
  const std::string& src = options_.name;
  if (values_.empty()) throw InputError(src, "values", "none", "at least one sample");
  if (!std::isfinite(options_.scale)) throw InputError(src, "scale", fmt::format("{}", options_.scale), "a finite factor");
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i]))
      throw InputError(src, fmt::format("values[{}]", i), fmt::format("{}", values_[i]), "a finite acceleration");
    if (!std::isfinite(times_[i]) || (i == 0 && times_[i] < 0.0) || (i > 0 && !(times_[i] > times_[i - 1])))
      throw InputError(src, fmt::format("times[{}]", i), fmt::format("{}", times_[i]),
                       "finite, >= 0 and strictly increasing times");
  }
}

double TabulatedAcceleration::doAcceleration(double t) const {
  if (t < times_.front() || t > times_.back()) return 0.0;
  std::size_t i;
  if (dt_ > 0.0) {
    i = static_cast<std::size_t>(std::floor(t / dt_));
  } else {
    i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    i = i == 0 ? 0 : i - 1;
  }
  if (i + 1 >= times_.size()) return options_.scale * values_.back();
  const double r = (t - times_[i]) / (times_[i + 1] - times_[i]);
  return options_.scale * (values_[i] + (values_[i + 1] - values_[i]) * r);
}

}  // namespace abut::ground
