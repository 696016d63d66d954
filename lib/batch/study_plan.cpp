#include "lib/batch/study_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "lib/batch/study_task.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/studies/run_peaks.hpp"

namespace abut::inline batch {

namespace fs = std::filesystem;

StudyValue axisCell(const nlohmann::json& value, StudyColumn::Kind kind) {
  if (kind == StudyColumn::Kind::kReal) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

StudyPlan PlanStudy(const Study& study, int jobs, CheckedScenes* keep) {
  const auto n = static_cast<std::size_t>(study.taskCount());
  std::vector<std::vector<RunPeakColumn>> columns(n);
  std::vector<std::optional<InputError>> errors(n);
  std::atomic<std::size_t> next{0};
  std::exception_ptr other;  // anything but bad input (out of memory): rethrown
  std::mutex other_mutex;
  const fs::path folder = study.scene_file.parent_path();
  const auto work = [&] {
    // Per structural variant the model's names and the structures' columns: the
    // other tasks of a variant are parsed on that model (lib/io/scene_file.hpp).
    std::map<std::string, std::pair<std::shared_ptr<const scene_file::ModelNames>, std::vector<RunPeakColumn>>> models;
    RecordCache records;
    for (std::size_t t; (t = next.fetch_add(1)) < n;) {
      const auto task = static_cast<std::int64_t>(t);
      try {
        const std::string variant = structuralVariantOf(study, task);
        auto known = models.find(variant);
        std::optional<Scene> scene;
        const bool on_model = known != models.end();  // else the first of its variant: parsed with its model
        if (!on_model) {
          ParsedScene parsed = ParseSceneKeepingModel(taskSceneDocument(study, task), taskSource(study, task), folder, &records);
          known = models.emplace(variant, std::make_pair(parsed.model, structurePeakColumnsOf(parsed.scene.domain, parsed.scene.output.storey_peaks))).first;
          scene.emplace(std::move(parsed.scene));
        } else {
          scene.emplace(ParseSceneOnModel(taskSceneDocument(study, task, true), taskSource(study, task), folder, *known->second.first, &records));
        }
        columns[t] = known->second.second;
        for (auto& c : pairPeakColumnsOf(*scene)) columns[t].push_back(std::move(c));
        for (auto& c : groundPeakColumnsOf(*scene)) columns[t].push_back(std::move(c));
        if (keep != nullptr && on_model) keep->Keep(task, std::move(*scene));
      } catch (const InputError& e) {
        errors[t] = e;
      } catch (...) {
        const std::lock_guard lock(other_mutex);
        if (!other) other = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < std::max(1, jobs) && static_cast<std::size_t>(k) < n; ++k) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  if (other) std::rethrow_exception(other);
  const auto bad = std::count_if(errors.begin(), errors.end(), [](const auto& e) { return e.has_value(); });
  if (bad > 0) {
    const auto& first = *std::find_if(errors.begin(), errors.end(), [](const auto& e) { return e.has_value(); });
    throw InputError(first->source(), first->field(), first->value(),
                     fmt::format("{} (no run started: {} of the study's {} tasks are invalid)", first->expected(), bad, n));
  }

  StudyPlan plan;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const bool numeric = std::all_of(study.tasks.begin(), study.tasks.end(),
                                     [&](const auto& values) { return values[a].is_number(); });
    plan.columns.push_back({study.axes[a].name, numeric ? StudyColumn::Kind::kReal : StudyColumn::Kind::kText});
  }
  plan.columns.push_back({"status", StudyColumn::Kind::kText});
  plan.columns.push_back({"message", StudyColumn::Kind::kText});
  plan.columns.push_back({"wall_s", StudyColumn::Kind::kReal});
  plan.columns.push_back({"analysis_s", StudyColumn::Kind::kReal});
  plan.first_peak = plan.columns.size();
  std::set<std::string> seen;
  for (const auto& task_columns : columns)
    for (const auto& c : task_columns)
      if (const auto axis = std::find_if(study.axes.begin(), study.axes.end(),
                                         [&](const StudyAxis& x) { return x.name == c.name; });
          axis != study.axes.end())
        throw InputError(study.file.string(), fmt::format("/axes/{}/name", axis - study.axes.begin()), c.name,
                         "an axis name that is not also the name of a peak column");
      else if (seen.insert(c.name).second)
        plan.columns.push_back({c.name, c.integer ? StudyColumn::Kind::kInteger : StudyColumn::Kind::kReal});
  return plan;
}

}  // namespace abut::batch
