#include "lib/ground/record_scaling.hpp"

#include "lib/ground/response_spectrum.hpp"

namespace abut::inline ground {

const char* measureName(IntensityTarget::Measure measure) {
  return measure == IntensityTarget::Measure::kPga ? "pga" : "sa";
}

double intensityOf(const TabulatedAcceleration& record, const IntensityTarget& target) {
  if (target.measure == IntensityTarget::Measure::kPga) return peakGroundAcceleration(record);
  return spectralAcceleration(record, target.period, target.damping);
}

std::shared_ptr<TabulatedAcceleration> scaledBy(const TabulatedAcceleration& record, double factor) {
  TabulatedAcceleration::Options o;
  o.scale = record.scale() * factor;
  o.leading_zero = false;  // the stored samples already hold it
  o.name = record.name();
  // Equally spaced samples stay so (the same times i dt, the same steps of the spectrum).
  if (record.dt() > 0.0) return std::make_shared<TabulatedAcceleration>(record.dt(), record.values(), o);
  return std::make_shared<TabulatedAcceleration>(record.times(), record.values(), o);
}

ScaledRecord scaledToTarget(const TabulatedAcceleration& record, const IntensityTarget& target) {
  ScaledRecord r;
  r.scaling.target = target;
  r.scaling.unscaled = intensityOf(record, target);
  r.scaling.factor = target.value / r.scaling.unscaled;
  r.motion = scaledBy(record, r.scaling.factor);
  r.scaling.achieved = intensityOf(*r.motion, target);
  r.scaling.pga = peakGroundAcceleration(*r.motion);
  return r;
}

}  // namespace abut::ground
