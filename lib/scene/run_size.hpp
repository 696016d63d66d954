#pragma once
// The size of a scene's run, known before it starts: its nominal steps and the
// rows and columns of its time histories, so that a reader can refuse a run
// beyond the limits (TransientOptions::max_steps, OutputSpec::max_history_values)
// before any work is done, and whether the history rows are evenly spaced.
#include <cmath>

#include "lib/scene/scene.hpp"

namespace abut::inline scene {

// The history's sampling interval gives equally spaced rows at step dt: 0 or at
// most dt (every step), or a whole multiple of dt (to 1e-9 relative: 0.002 over
// 0.0005 is 4 in floating point only approximately).
inline bool evenHistoryInterval(double interval, double dt) {
  if (interval <= dt * (1.0 + 1e-9)) return true;
  const double ratio = interval / dt;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
}

// History rows of a run at step dt: the initial state and one per interval (per
// step when the interval is at most dt); event sub-steps (step control "locate",
// interval 0) come on top.
inline double historyRows(const Scene& scene, double dt) {
  const double interval = scene.output.history_interval;
  const double duration = scene.analysis.transient.duration;
  // (1e-9: 0.5 / 0.002 is 250 only approximately in floating point.)
  return 1.0 + (interval <= dt ? std::ceil(duration / dt - 1e-9) : std::floor(duration / interval + 1e-9));
}

// History columns: t, the ground accelerations, Ux Uy Rz Hx Hy Mz per structure
// and N T pen per pair of a coupled run (lib/scene/scene_runner.cpp).
// `structures`: their number (a scene parsed on a shared model has an empty domain).
inline double historyColumns(const Scene& scene, int structures) {
  double pairs = 0.0;
  if (scene.coupled)
    for (const auto& i : scene.interfaces) pairs += static_cast<double>(i.pairs.size());
  return 1.0 + static_cast<double>(scene.ground.size()) + 6.0 * structures + 3.0 * pairs;
}
inline double historyColumns(const Scene& scene) { return historyColumns(scene, scene.domain.numStructures()); }

// The values a run at step dt records in its history (0 without one).
inline double historyValues(const Scene& scene, double dt, int structures) {
  return scene.output.record_history ? historyRows(scene, dt) * historyColumns(scene, structures) : 0.0;
}
inline double historyValues(const Scene& scene, double dt) {
  return historyValues(scene, dt, scene.domain.numStructures());
}

}  // namespace abut::scene
