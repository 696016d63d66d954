#pragma once
// Study tasks on a pool of threads: each worker owns its StudyTaskRunner (its own
// models, solvers and caches: nothing mutable is shared), takes the next task
// when it is free (a run with many impacts takes longer than one without), and
// hands its result to the calling thread, which alone writes them (`done`, in
// completion order). The results do not depend on the number of workers.
//
// An interrupt (SIGINT, SIGTERM: lib/core/interrupt.hpp) stops the runs in flight
// at their next step and starts no new one; RunOnThreads then throws Interrupted
// after every result already finished has been handed to `done`.
#include <cstdint>
#include <functional>
#include <vector>

#include "lib/batch/study_task.hpp"
#include "lib/io/study_file.hpp"

namespace abut::inline batch {

struct WorkerStatistics {
  std::size_t preparations = 0, reuses = 0;  // prepared structures made afresh / reused, summed over workers
};

// `checked` (optional): the scenes the study's check kept for the runs.
WorkerStatistics RunOnThreads(const Study& study, const std::vector<std::int64_t>& tasks, int jobs,
                              const std::function<void(StudyTaskResult&&)>& done, CheckedScenes* checked = nullptr);

}  // namespace abut::batch
