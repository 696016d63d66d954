#pragma once
// One run of a study: the task's scene document (lib/io/study_file.hpp) parsed as
// `abut run` would parse it, prepared, run, and its peaks taken
// (lib/studies/run_peaks.hpp). A failure of the run (bad input the scene reader
// did not catch, a numerical failure) is a result with its message, never an
// exception; only an interrupt (SIGINT, SIGTERM) propagates, so that an
// interrupted run is not recorded at all.
//
// A StudyTaskRunner belongs to one worker thread. It keeps the prepared structures
// (assembly, condensation, periods) of the last few structural variants it met:
// runs that differ only in laws, gaps, ground motions, analysis or output reuse
// them (PreparedScene(same_structures, scene)), bit for bit equal to preparing
// afresh, and the per-run overhead drops by the set-up of the model.
#include <cstdint>
#include <list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/batch/checked_scenes.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/study_file.hpp"
#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/run_peaks.hpp"

namespace abut::inline batch {

struct StudyTaskResult {
  std::int64_t task = -1;
  bool ok = false;
  std::string message;  // why it failed; empty when ok
  double wall_s = 0.0;      // parsing, preparing and running [s]
  double analysis_s = 0.0;  // the time-stepping loop alone [s] (SceneResult::cpu_seconds)
  std::vector<RunPeak> peaks;
};

// "study.json, task 5 (gap = 0.01)": the source of a task's messages.
[[nodiscard]] std::string taskSource(const Study& study, std::int64_t task);
// The task's scene document, with "output.history" switched off and
// "output.storeys" on (studies record storey peaks, no histories); without the
// model (Study::taskDocumentWithoutModel) for a parse on a prepared one.
[[nodiscard]] nlohmann::json taskSceneDocument(const Study& study, std::int64_t task, bool without_model = false);

// The scene of a task, parsed (InputError naming the study, the task and the scene
// field). Studies record no histories: "output.history" is switched off.
[[nodiscard]] Scene parseTaskScene(const Study& study, std::int64_t task);

// The part of a scene document that decides its prepared structures: everything
// but the name, description, "coupled", ground motions, analysis, output and each
// pair's gap and laws.
[[nodiscard]] std::string structuralKey(const nlohmann::json& scene_document);

// Whether a pointer (pattern) may change the prepared structures: anything but
// /name, /description, /coupled, /ground_motions..., /analysis..., /output... and
// /interfaces/<i>/pairs/<j>/gap, normal_law..., tangential_law... .
[[nodiscard]] bool touchesStructures(const std::string& pointer);
// The values of the task's axes that touch the structures, as text: two tasks of a
// study with the same variant have the same structuralKey() (tested), found
// without building and printing their documents.
[[nodiscard]] std::string structuralVariantOf(const Study& study, std::int64_t task);

class StudyTaskRunner {
 public:
  // `checked` (optional): the scenes the study's check kept (lib/batch/checked_scenes.hpp).
  static constexpr std::size_t kCachedStructures = 4;
  explicit StudyTaskRunner(const Study& study, std::size_t cached_structures = kCachedStructures,
                           CheckedScenes* checked = nullptr);
  StudyTaskResult Run(std::int64_t task);

  [[nodiscard]] std::size_t preparations() const { return preparations_; }  // structures prepared afresh
  [[nodiscard]] std::size_t reuses() const { return reuses_; }

 private:
  struct Prepared {
    std::string variant;                                  // structuralVariantOf
    std::unique_ptr<Scene> scene;                         // the scene prepared (PreparedScene refers to it)
    std::shared_ptr<const scene_file::ModelNames> model;  // its names, to parse the next ones on it
    std::unique_ptr<PreparedScene> prepared;
  };
  const Study& study_;
  std::size_t capacity_;
  std::list<Prepared> cache_;  // most recently used first
  RecordCache records_;        // the record files' samples
  CheckedScenes* checked_;
  std::size_t preparations_ = 0, reuses_ = 0;
};

}  // namespace abut::batch
