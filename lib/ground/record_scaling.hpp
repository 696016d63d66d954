#pragma once
// Scaling a recorded ground motion to a target intensity: its peak ground
// acceleration, or its elastic pseudo-acceleration Sa(T, zeta) at one period
// (lib/ground/response_spectrum.hpp). Both are proportional to the record's
// amplitude, so the factor is target / intensity of the record as read, and the
// scaled record (TabulatedAcceleration's scale times the factor) has the target
// intensity to round-off.
//
// Units: m/s^2 for the intensities, s for the period.
#include <memory>
#include <string>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

namespace abut::inline ground {

struct IntensityTarget {
  enum class Measure { kPga, kSa };
  Measure measure = Measure::kPga;
  double value = 0.0;     // [m/s^2] > 0
  double period = 0.0;    // [s] > 0, kSa only
  double damping = 0.05;  // in [0, 1), kSa only
  // kSa at a structure's period: when `structure` is set, `period` is that of mode
  // `mode` (1 = the fundamental) of the structure alone (K + G with P-Delta), known
  // only once the scene is prepared (lib/scene/scene_runner.hpp resolves it).
  std::string structure;
  int mode = 1;
};

// "pga" or "sa".
[[nodiscard]] const char* measureName(IntensityTarget::Measure measure);

// The intensity `target` measures, of `record` as it is [m/s^2].
[[nodiscard]] double intensityOf(const TabulatedAcceleration& record, const IntensityTarget& target);

// What scaling did: kept with the excitation and reported in summary.json.
struct RecordScaling {
  IntensityTarget target;
  double factor = 1.0;    // applied to the record as read (after its units and `scale`)
  double unscaled = 0.0;  // the intensity of the record as read [m/s^2]
  double achieved = 0.0;  // the intensity of the scaled record [m/s^2] (= target.value to round-off)
  double pga = 0.0;       // the scaled record's PGA [m/s^2]
};

struct ScaledRecord {
  std::shared_ptr<TabulatedAcceleration> motion;
  RecordScaling scaling;
};

// `record` times `factor` (the same samples, the scale multiplied).
[[nodiscard]] std::shared_ptr<TabulatedAcceleration> scaledBy(const TabulatedAcceleration& record, double factor);

// The record scaled to `target`; intensityOf(record, target) must be > 0 (the caller
// checks: a record of zeros cannot be scaled).
[[nodiscard]] ScaledRecord scaledToTarget(const TabulatedAcceleration& record, const IntensityTarget& target);

}  // namespace abut::ground
