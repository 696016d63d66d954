#pragma once
// Study files (`abut-study-1`, docs/study-format.md): a base scene and axes that
// vary it. Every run (task) of a study is the base scene document with each axis'
// value set at the axis' pointers (lib/io/json_pointer_pattern.hpp, "*" for every
// array item): a scene `abut run` would accept.
//
//   {"format": "abut-study-1", "scene": "../scenes/liolios-two-buildings.json",
//    "axes": [{"name": "record", "pointer": "/ground_motions/0/file", "values": ["a.AT2", "b.AT2"]},
//             {"name": "gap", "pointer": "/interfaces/*/pairs/*/gap", "values": [0, 0.005]}]}
//
// The runs are the product of the axes' values (the last axis varies fastest, as
// nested loops written in the axes' order), or an explicit "runs" list, or a
// seeded Latin-hypercube "sample" over the axes' ranges. Relative file names in
// the study (the scene, "file" values) resolve against the study file's folder,
// those of the base scene against the scene's folder; task documents carry them
// absolute, so a task's scene runs from anywhere.
//
// Errors: InputError(study file, JSON pointer of the field, value, expected).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace abut::inline io {

inline constexpr const char* kStudyFormat = "abut-study-1";

// Column names of every runs table besides the axes (an axis may not take them).
inline const std::vector<std::string> kStudyReservedColumns = {"task", "status", "message", "wall_s", "analysis_s"};

struct StudyAxis {
  std::string name;                   // its column in the results
  std::vector<std::string> pointers;  // patterns into the scene
  // Per pattern, the pointers it stands for in the base scene (expanded once).
  std::vector<std::vector<nlohmann::json::json_pointer>> targets;
  std::vector<nlohmann::json> values; // product / sample over a discrete set (empty for a range or "runs")
  bool has_range = false;             // sample: uniform in [low, high]
  double low = 0.0, high = 0.0;
};

struct Study {
  std::filesystem::path file;        // as given
  std::filesystem::path folder;      // the study file's folder (absolute)
  std::string text;                  // the study file's text
  nlohmann::json document;           // the parsed study
  std::filesystem::path scene_file;  // absolute
  nlohmann::json scene;              // the base scene document (its record files made absolute) with "set" applied
  nlohmann::json scene_without_model;  // the same without "sections" and "structures"
  std::string scene_digest;          // of the base scene document as read, before "set"
  std::string mode;                  // "product", "runs" or "sample"
  std::vector<StudyAxis> axes;
  std::vector<std::vector<nlohmann::json>> tasks;  // per task, the value of each axis

  [[nodiscard]] std::int64_t taskCount() const { return static_cast<std::int64_t>(tasks.size()); }
  // "task 5 (record = elCentro.AT2, gap = 0.01)" for messages.
  [[nodiscard]] std::string taskLabel(std::int64_t task) const;
  // The scene document of a task: the base with the task's values set (file names absolute).
  [[nodiscard]] nlohmann::json taskDocument(std::int64_t task) const;
  // The same without "sections" and "structures" and the values set inside them:
  // all that a parse on an already prepared model reads (ParseSceneOnModel), for a
  // fraction of the copying.
  [[nodiscard]] nlohmann::json taskDocumentWithoutModel(std::int64_t task) const;
  // Hex digests (FNV-1a 64) of the canonical study and base-scene documents: a resumed or
  // merged study must match both.
  [[nodiscard]] std::string studyHash() const;
  [[nodiscard]] std::string sceneHash() const { return scene_digest; }
};

// Reads a study file and its base scene document, expands every axis pointer
// against the base scene and lists the tasks. The scenes themselves are checked by
// the caller (every task parsed before any runs: lib/batch/study_plan.hpp).
[[nodiscard]] Study ReadStudyFile(const std::string& path);
// The same for a study document in memory; `path` names it and locates its folder.
[[nodiscard]] Study ParseStudy(const std::string& text, const std::string& path);

// FNV-1a 64 of the text, as 16 hex digits (an identity check, not a cryptographic hash).
[[nodiscard]] std::string fnv1aHex(const std::string& text);

}  // namespace abut::io
