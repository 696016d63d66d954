#pragma once
// The plan of a study before any run: every task's scene parsed (so that an
// invalid combination of axis values is reported before hours of runs, not in the
// middle of them), and the columns of its results table:
//
//   task | <axis>... | status | message | wall_s | analysis_s | <structure>.<peak>... | <pair>.<peak>...
//
// the peak columns being the union over the tasks (in the order of first
// appearance: an axis may replace an interface) of lib/studies/run_peaks.hpp's.
// Axis columns are REAL when every value of the axis is a number, else TEXT (a
// string as it is, an object or array as its JSON text).
#include <cstdint>
#include <string>
#include <vector>

#include "lib/batch/checked_scenes.hpp"
#include "lib/io/study_database.hpp"
#include "lib/io/study_file.hpp"

namespace abut::inline batch {

struct StudyPlan {
  std::vector<StudyColumn> columns;  // after "task"
  std::size_t first_peak = 0;        // index in `columns` of the first peak column
};

// Parses every task's scene on `jobs` threads. An invalid task is an InputError
// (the lowest such task, with the study file, the task's axis values and the scene
// field), saying how many other tasks are invalid. `keep` (optional) receives the
// scenes parsed on a prepared model, for the runs (lib/batch/checked_scenes.hpp).
[[nodiscard]] StudyPlan PlanStudy(const Study& study, int jobs, CheckedScenes* keep = nullptr);

// The cell of an axis value (see above).
[[nodiscard]] StudyValue axisCell(const nlohmann::json& value, StudyColumn::Kind kind);

}  // namespace abut::batch
