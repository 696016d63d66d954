#include "lib/batch/checked_scenes.hpp"

#include <algorithm>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

namespace abut::inline batch {

CheckedScenes::CheckedScenes(std::int64_t tasks, std::size_t budget_bytes)
    : scenes_(static_cast<std::size_t>(std::max<std::int64_t>(tasks, 0))), budget_(budget_bytes) {}

void CheckedScenes::Keep(std::int64_t task, Scene&& scene) {
  const std::size_t bytes = approximateSceneBytes(scene);
  // Reserve the bytes first, so that threads keeping at once never exceed the budget together.
  if (bytes_.fetch_add(bytes) + bytes > budget_) {
    bytes_.fetch_sub(bytes);
    return;
  }
  scenes_.at(static_cast<std::size_t>(task)) = std::make_unique<Scene>(std::move(scene));
  ++kept_;
}

std::unique_ptr<Scene> CheckedScenes::Take(std::int64_t task) {
  if (task < 0 || static_cast<std::size_t>(task) >= scenes_.size()) return nullptr;
  return std::move(scenes_[static_cast<std::size_t>(task)]);
}

std::size_t approximateSceneBytes(const Scene& scene) {
  std::size_t bytes = sizeof(Scene) + 1024;  // names, analysis and output settings
  for (const InterfaceSpec& iface : scene.interfaces) bytes += 512 * iface.pairs.size();  // geometry and two laws
  for (const GroundExcitation& g : scene.ground)
    if (const auto* t = dynamic_cast<const TabulatedAcceleration*>(g.motion.get()))
      bytes += sizeof(double) * (t->times().size() + t->values().size());
  return bytes;
}

}  // namespace abut::batch
