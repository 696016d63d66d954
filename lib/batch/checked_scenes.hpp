#pragma once
// The scenes a study's check parsed (lib/batch/study_plan.hpp), kept for its runs:
// a run takes its task's scene instead of building its document and parsing it a
// second time. Only scenes parsed on a prepared model are kept (no domain: a few
// KB, plus the samples of their records), and only while their estimated size
// fits the budget; the runs of the others parse as before, with the same result
// bit for bit (the same document through the same parser).
//
// Keep() may be called from several threads and Take() from several workers, each
// for tasks no other thread touches (every task is checked once and run once).
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "lib/scene/scene.hpp"

namespace abut::inline batch {

class CheckedScenes {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t{64} << 20;

  explicit CheckedScenes(std::int64_t tasks, std::size_t budget_bytes = kDefaultBudgetBytes);

  // Keeps the scene of `task` if it fits in what is left of the budget.
  void Keep(std::int64_t task, Scene&& scene);
  // The kept scene of `task`, handed over (null when none was kept or it was taken).
  [[nodiscard]] std::unique_ptr<Scene> Take(std::int64_t task);

  [[nodiscard]] std::size_t kept() const { return kept_.load(); }

 private:
  std::vector<std::unique_ptr<Scene>> scenes_;
  std::size_t budget_;
  std::atomic<std::size_t> bytes_{0}, kept_{0};
};

// The estimated memory of a scene parsed on a model: its specifications and the
// samples (times and values) of its tabulated ground motions.
[[nodiscard]] std::size_t approximateSceneBytes(const Scene& scene);

}  // namespace abut::batch
