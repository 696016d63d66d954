#include "lib/batch/study_task.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "lib/core/interrupt.hpp"
#include "lib/io/scene_file.hpp"

namespace abut::inline batch {

namespace {

std::string TaskSource(const Study& study, std::int64_t task) {
  return study.file.string() + ", " + study.taskLabel(task);
}

// The task's scene document without history output.
nlohmann::json TaskSceneDocument(const Study& study, std::int64_t task) {
  nlohmann::json document = study.taskDocument(task);
  if (document.contains("output") && document["output"].is_object())
    document["output"]["history"] = false;
  else
    document["output"] = {{"history", false}};
  return document;
}

}  // namespace

Scene parseTaskScene(const Study& study, std::int64_t task) {
  return ParseScene(TaskSceneDocument(study, task), TaskSource(study, task), study.scene_file.parent_path());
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

StudyTaskRunner::StudyTaskRunner(const Study& study, std::size_t cached_structures)
    : study_(study), capacity_(std::max<std::size_t>(1, cached_structures)) {}

StudyTaskResult StudyTaskRunner::Run(std::int64_t task) {
  StudyTaskResult result;
  result.task = task;
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::string source = TaskSource(study_, task);
    const nlohmann::json document = TaskSceneDocument(study_, task);
    auto scene = std::make_unique<Scene>(ParseScene(document, source, study_.scene_file.parent_path()));
    const std::string key = structuralKey(document);
    auto hit = std::find_if(cache_.begin(), cache_.end(), [&](const Prepared& p) { return p.key == key; });
    if (hit == cache_.end()) {
      auto prepared = GuardSceneFile(source, [&] { return std::make_unique<PreparedScene>(*scene); });
      cache_.push_front({key, std::move(scene), std::move(prepared)});
      if (cache_.size() > capacity_) cache_.pop_back();
      ++preparations_;
      const SceneResult r = GuardSceneFile(source, [&] { return cache_.front().prepared->Run(); });
      result.peaks = runPeaksOf(r);
      result.analysis_s = r.cpu_seconds;
    } else {
      cache_.splice(cache_.begin(), cache_, hit);
      ++reuses_;
      const PreparedScene reused(*hit->prepared, *scene);
      const SceneResult r = GuardSceneFile(source, [&] { return reused.Run(); });
      result.peaks = runPeaksOf(r);
      result.analysis_s = r.cpu_seconds;
    }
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
