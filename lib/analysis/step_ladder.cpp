#include "lib/analysis/step_ladder.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline analysis {

StepLadder::StepLadder(const StepLadderOptions& o) : options_(o) {
  if (!(o.dt_max > 0.0) || !std::isfinite(o.dt_max))
    throw InputError("<api>", "dt_max", fmt::format("{}", o.dt_max), "a largest step > 0 [s]");
  if (!(o.dt_min > 0.0 && o.dt_min <= o.dt_max))
    throw InputError("<api>", "dt_min", fmt::format("{}", o.dt_min), fmt::format("a smallest step in (0, dt_max = {}] [s]", o.dt_max));
  if (!(o.safety > 0.0 && o.safety <= 1.0))
    throw InputError("<api>", "safety", fmt::format("{}", o.safety), "a safety factor in (0, 1]");
  if (o.order < 1) throw InputError("<api>", "order", fmt::format("{}", o.order), "an order >= 1");
  // Relative slack: dt_min = dt_max / 2^k exactly is a rung.
  while (lowest_ < 60 && step(lowest_ + 1) >= o.dt_min * (1.0 - 1e-12)) ++lowest_;
  grow_below_ = std::pow(o.safety / 2.0, o.order);
  // More halvings than rungs are clamped to the lowest rung anyway.
  for (int k = 0; k <= lowest_ + 1; ++k) halvings_below_.push_back(std::pow(o.safety * std::exp2(k + 1e-12), o.order));
}

double StepLadder::step(int rung) const { return std::ldexp(options_.dt_max, -rung); }

int StepLadder::halvings(double eta) const {
  // target / h = safety eta^(-1/p); halvings = ceil(log2(h / target)), the smallest
  // k with eta <= (safety 2^k)^p. A NaN is no halving; an infinite eta all of them.
  if (!(eta > 0.0)) return 0;
  int k = 0;
  const int n = static_cast<int>(halvings_below_.size());
  while (k < n && !(eta <= halvings_below_[static_cast<std::size_t>(k)])) ++k;
  return k;
}

int StepLadder::afterAccepted(int rung, double eta) const {
  // safety eta^(-1/p) >= 2: the doubled step still meets the target.
  if (eta <= grow_below_) return std::max(rung - 1, 0);
  return std::min(rung + halvings(eta), lowest_);
}

int StepLadder::afterRejected(int rung, double eta) const {
  return std::min(rung + std::max(1, halvings(eta)), lowest_);
}

}  // namespace abut::analysis
