#include "lib/batch/study_task.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <set>

#include "lib/core/errors.hpp"
#include "lib/core/interrupt.hpp"
#include "lib/io/scene_file.hpp"

namespace abut::inline batch {

namespace {

namespace fs = std::filesystem;

}  // namespace

std::string taskSource(const Study& study, std::int64_t task) {
  return study.file.string() + ", " + study.taskLabel(task);
}

nlohmann::json taskSceneDocument(const Study& study, std::int64_t task, bool without_model) {
  nlohmann::json document = without_model ? study.taskDocumentWithoutModel(task) : study.taskDocument(task);
  if (!document.contains("output") || !document["output"].is_object()) document["output"] = nlohmann::json::object();
  document["output"]["history"] = false;
  document["output"]["storeys"] = true;
  return document;
}

Scene parseTaskScene(const Study& study, std::int64_t task) {
  return ParseScene(taskSceneDocument(study, task), taskSource(study, task), study.scene_file.parent_path());
}

bool touchesStructures(const std::string& pointer) {
  std::vector<std::string> t;
  for (std::size_t start = 1; start <= pointer.size();) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    t.push_back(pointer.substr(start, end - start));
    start = end + 1;
  }
  if (pointer.empty() || t.empty()) return true;  // the whole document
  static const std::set<std::string> settings = {"name", "description", "coupled", "ground_motions", "analysis", "output"};
  if (settings.count(t[0]) > 0) return false;
  static const std::set<std::string> pair_settings = {"gap", "normal_law", "tangential_law"};
  return !(t.size() >= 5 && t[0] == "interfaces" && t[2] == "pairs" && pair_settings.count(t[4]) > 0);
}

std::string structuralVariantOf(const Study& study, std::int64_t task) {
  std::string variant;
  for (std::size_t a = 0; a < study.axes.size(); ++a)
    if (std::any_of(study.axes[a].pointers.begin(), study.axes[a].pointers.end(), touchesStructures))
      variant += study.tasks[static_cast<std::size_t>(task)][a].dump() + "\n";
  return variant;
}

std::string structuralKey(const nlohmann::json& scene_document) {
  nlohmann::json d = scene_document;
  for (const char* key : {"name", "description", "coupled", "ground_motions", "analysis", "output"}) d.erase(key);
  if (d.contains("interfaces") && d["interfaces"].is_array())
    for (auto& iface : d["interfaces"])
      if (iface.is_object() && iface.contains("pairs") && iface["pairs"].is_array())
        for (auto& pair : iface["pairs"])
          if (pair.is_object())
            for (const char* key : {"gap", "normal_law", "tangential_law"}) pair.erase(key);
  return d.dump();
}

StudyTaskRunner::StudyTaskRunner(const Study& study, std::size_t cached_structures, CheckedScenes* checked)
    : study_(study), capacity_(std::max<std::size_t>(1, cached_structures)), checked_(checked) {}

StudyTaskResult StudyTaskRunner::Run(std::int64_t task) {
  StudyTaskResult result;
  result.task = task;
  const auto start = std::chrono::steady_clock::now();
  try {
    std::unique_ptr<Scene> checked = checked_ != nullptr ? checked_->Take(task) : nullptr;
    const auto source = [&] { return taskSource(study_, task); };  // made for parses and errors, not every run
    const fs::path folder = study_.scene_file.parent_path();
    const std::string variant = structuralVariantOf(study_, task);
    auto hit = std::find_if(cache_.begin(), cache_.end(), [&](const Prepared& p) { return p.variant == variant; });
    SceneResult r;
    if (hit == cache_.end()) {
      ParsedScene parsed = ParseSceneKeepingModel(taskSceneDocument(study_, task), source(), folder, &records_);
      auto scene = std::make_unique<Scene>(std::move(parsed.scene));
      auto prepared = GuardSceneFile(source, [&] { return std::make_unique<PreparedScene>(*scene); });
      cache_.push_front({variant, std::move(scene), std::move(parsed.model), std::move(prepared)});
      if (cache_.size() > capacity_) cache_.pop_back();
      ++preparations_;
      r = GuardSceneFile(source, [&] { return cache_.front().prepared->Run(); });
    } else {
      cache_.splice(cache_.begin(), cache_, hit);
      ++reuses_;
      const Scene scene = checked != nullptr ? std::move(*checked)
                                             : ParseSceneOnModel(taskSceneDocument(study_, task, true),
                                                                 source(), folder, *hit->model, &records_);
      const PreparedScene reused(*hit->prepared, scene);
      r = GuardSceneFile(source, [&] { return reused.Run(); });
    }
    result.peaks = runPeaksOf(r);
    result.analysis_s = r.cpu_seconds;
    result.ok = true;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    result.ok = false;
    result.message = e.what();
    result.peaks.clear();
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace abut::batch
