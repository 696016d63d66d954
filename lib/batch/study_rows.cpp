#include "lib/batch/study_rows.hpp"

#include <cmath>
#include <unordered_map>

namespace abut::inline batch {

StudyRow studyRowOf(const StudyTaskResult& result, const Study& study, const StudyPlan& plan) {
  StudyRow row;
  row.task = result.task;
  row.values.resize(plan.columns.size());
  const auto& values = study.tasks[static_cast<std::size_t>(result.task)];
  for (std::size_t a = 0; a < study.axes.size(); ++a) row.values[a] = axisCell(values[a], plan.columns[a].kind);
  const std::size_t status = study.axes.size();
  row.values[status] = std::string(result.ok ? "ok" : "failed");
  row.values[status + 1] = result.message;
  row.values[status + 2] = result.wall_s;
  if (result.ok) row.values[status + 3] = result.analysis_s;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t c = plan.first_peak; c < plan.columns.size(); ++c) index.emplace(plan.columns[c].name, c);
  for (const RunPeak& p : result.peaks) {
    const auto it = index.find(p.name);
    ABUT_ASSERT(it != index.end(), "a run's peak has no column in the study plan");
    if (p.integer) row.values[it->second] = static_cast<long long>(std::llround(p.value));
    else row.values[it->second] = p.value;
  }
  return row;
}

}  // namespace abut::batch
