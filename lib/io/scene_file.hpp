#pragma once
// Scene files: a JSON document that describes a whole Scene (lib/scene/scene.hpp):
// structures with their nodes, frame elements, sections, springs, masses, rigid
// slabs and gravity axial forces; P-Delta; damping; interfaces with their pairs
// and laws (any registered law by name); ground motions (analytic, AT2, plain
// files, inline tables); the analysis and the output. The format, field by field
// with units, is docs/scene-format.md; scenes/*.json are examples.
//
//   Scene s = ReadSceneFile("scenes/liolios-two-buildings.json");
//   Scene u0 = ReadSceneFile("scenes/liolios-two-buildings.json",
//                            {{"/coupled", false}, {"/pdelta", false}});
//   SceneResult r = RunScene(s);
//
// Units are fixed: kN, m, s, t (the file's "units" block must say so).
// Relative file names (ground-motion records) resolve against the folder of the
// scene file.
//
// Errors: InputError(file, JSON pointer, value, expected) for anything wrong in
// the document: a missing or mistyped field, an unknown field (never ignored),
// an out-of-range value, an unknown law, element, integrator or solver name, a
// reference to an undefined node/slab/section, a law parameter the law rejects,
// a ground-motion file that is missing or malformed.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/io/record_cache.hpp"
#include "lib/scene/scene.hpp"

namespace abut::inline io {

// One change applied to the document before it is read: `pointer` (RFC 6901,
// e.g. "/interfaces/0/pairs/1/gap") is set to `value`. The parent of the
// pointer must exist (a new key may be added to an existing object, an array
// item must exist).
struct SceneOverride {
  std::string pointer;
  nlohmann::json value;
};
using SceneOverrides = std::vector<SceneOverride>;

// The format identifier every scene file carries in its "format" field.
inline constexpr const char* kSceneFormat = "abut-scene-1";

// Applies the overrides in order; InputError(source, pointer, ...) when a parent
// is missing.
void ApplySceneOverrides(nlohmann::json& document, const SceneOverrides& overrides, const std::string& source);

// Builds the Scene of a parsed document; `source` names it in messages and
// `folder` is where relative file names resolve.
Scene ParseScene(const nlohmann::json& document, const std::string& source, const std::filesystem::path& folder);

namespace scene_file {
struct ModelNames;  // lib/io/scene_file_model.hpp
}

// Scenes that share their structures (the runs of a study, lib/batch): the first is
// parsed whole, keeping the names of its model's nodes, slabs and structures; the
// others are parsed ON that model: everything but "sections" and "structures",
// whose references (pair points, assembly) resolve through the kept names, and
// whose Scene::domain stays EMPTY (PreparedScene(same_structures, scene) does not
// read it). The caller vouches that their "sections" and "structures" equal the
// first's (lib/batch/study_task.hpp: by the study's axes).
struct ParsedScene {
  Scene scene;
  std::shared_ptr<const scene_file::ModelNames> model;
};
// `records` (optional) keeps the samples of the record files read (lib/io/record_cache.hpp).
ParsedScene ParseSceneKeepingModel(const nlohmann::json& document, const std::string& source,
                                   const std::filesystem::path& folder, RecordCache* records = nullptr);
Scene ParseSceneOnModel(const nlohmann::json& document, const std::string& source, const std::filesystem::path& folder,
                        const scene_file::ModelNames& model, RecordCache* records = nullptr);

// Reads, overrides and parses a scene file.
Scene ReadSceneFile(const std::string& path, const SceneOverrides& overrides = {});

// An InputError the model layers raised (source "<api>") while preparing or
// running a scene read from the file `path`, as one naming that file and the
// field of the document: "structure 'B'" -> /structures/<k of B>,
// "interfaces[0].pairs[1].a" -> /interfaces/0/pairs/1/a, "ground_motions[0].scale_to.period.mode"
// -> /ground_motions/0/scale_to/period/mode, anything else -> "/".
InputError sceneFileError(const InputError& error, const std::string& path);

// Runs f() (preparing or running the scene of file `path`), translating its
// "<api>" InputErrors by sceneFileError(). `path` may also be a callable that makes
// the name, called only for an error (a study's task label costs a run's set-up time).
template <class Path, class F>
auto GuardSceneFile(const Path& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    if (e.source() != "<api>") throw;
    if constexpr (std::is_invocable_v<const Path&>)
      throw sceneFileError(e, path());
    else
      throw sceneFileError(e, path);
  }
}

}  // namespace abut::io
