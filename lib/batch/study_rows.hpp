#pragma once
// A study run's result as a row of the results table (lib/batch/study_plan.hpp's
// columns): its axis values, status "ok" or "failed", the message, the wall time
// and its peaks by name (a peak the run does not have stays NULL, e.g. the pairs
// of an uncoupled run or of a failed one).
#include "lib/batch/study_plan.hpp"
#include "lib/batch/study_task.hpp"
#include "lib/io/study_database.hpp"
#include "lib/io/study_file.hpp"

namespace abut::inline batch {

[[nodiscard]] StudyRow studyRowOf(const StudyTaskResult& result, const Study& study, const StudyPlan& plan);

}  // namespace abut::batch
