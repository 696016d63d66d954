#include "lib/io/study_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <set>

#include "lib/core/errors.hpp"
#include "lib/io/input_file.hpp"
#include "lib/io/json_pointer_pattern.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/scene_file_reader.hpp"

namespace abut::inline io {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// A study of more runs than this is a typo (a product of too many axes), not a plan.
constexpr std::size_t kMaxTasks = 10'000'000;

// An axis of the study with its pointers expanded against the base scene.
struct Patch {
  std::vector<json::json_pointer> at;
};

bool isValidAxisName(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
             std::string::npos;
}

// Relative "file" members (at any depth) of `value` made absolute against `folder`.
void ResolveFiles(json& value, const fs::path& folder) {
  if (value.is_object()) {
    for (auto& [key, member] : value.items()) {
      if (key == "file" && member.is_string()) {
        const fs::path p(member.get<std::string>());
        if (p.is_relative()) member = (folder / p).lexically_normal().string();
      } else {
        ResolveFiles(member, folder);
      }
    }
  } else if (value.is_array()) {
    for (auto& item : value) ResolveFiles(item, folder);
  }
}

// The value an axis sets, with a relative file name (a "file" member, or the
// value itself at a pointer ending in "file") made absolute against the study's folder.
json resolved(const json& value, const json::json_pointer& at, const fs::path& folder) {
  json v = value;
  if (v.is_string() && !at.empty() && at.back() == "file") {
    const fs::path p(v.get<std::string>());
    if (p.is_relative()) v = (folder / p).lexically_normal().string();
  } else {
    ResolveFiles(v, folder);
  }
  return v;
}

std::vector<std::string> ReadPointers(ObjectReader& r, const std::string& key) {
  const json& p = r.required(key, "a JSON pointer into the scene, or a list of them");
  std::vector<std::string> out;
  if (p.is_string()) {
    out.push_back(p.get<std::string>());
  } else if (p.is_array() && !p.empty()) {
    for (std::size_t i = 0; i < p.size(); ++i) out.push_back(stringAt(p[i], r.source(), childPointer(r.pointer(key), i)));
  } else {
    r.Fail(key, "a JSON pointer into the scene (a string), or a non-empty list of them");
  }
  return out;
}

// 53 random bits as a double in [0, 1), and an unbiased integer in [0, n):
// the same numbers on every platform (std::mt19937_64 is specified exactly, the
// standard distributions are not).
double Uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
std::uint64_t Below(std::mt19937_64& g, std::uint64_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do x = g();
  while (x >= limit);
  return x % n;
}

}  // namespace

std::string fnv1aHex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string Study::taskLabel(std::int64_t task) const {
  std::string label = fmt::format("task {}", task);
  if (axes.empty()) return label;
  label += " (";
  for (std::size_t a = 0; a < axes.size(); ++a)
    label += fmt::format("{}{} = {}", a ? ", " : "", axes[a].name, shortDump(tasks[static_cast<std::size_t>(task)][a], 48));
  return label + ")";
}

std::string Study::studyHash() const { return fnv1aHex(document.dump()); }

namespace {

// Whether `at` points into the model ("sections", "structures").
bool inModel(const json::json_pointer& at) {
  const std::string p = at.to_string();
  const auto under = [&](const std::string& key) { return p.rfind(key, 0) == 0 && (p.size() == key.size() || p[key.size()] == '/'); };
  return under("/sections") || under("/structures");
}

// The base (with or without its model) with the task's values set at the targets
// of each axis' patterns.
json taskDocumentOf(const Study& study, std::int64_t task, bool without_model) {
  ABUT_ASSERT(task >= 0 && task < study.taskCount(), "study task index out of range");
  json doc = without_model ? study.scene_without_model : study.scene;
  for (std::size_t a = 0; a < study.axes.size(); ++a) {
    const StudyAxis& axis = study.axes[a];
    const json& value = study.tasks[static_cast<std::size_t>(task)][a];
    for (std::size_t k = 0; k < axis.pointers.size(); ++k)
      for (const auto& at : axis.targets[k]) {
        if (without_model && inModel(at)) continue;
        // An earlier axis may have replaced the node this pointer goes into.
        if (!doc.contains(at.parent_pointer()))
          throw InputError(study.file.string(),
                           axis.pointers.size() == 1 ? fmt::format("/axes/{}/pointer", a)
                                                     : fmt::format("/axes/{}/pointer/{}", a, k),
                           axis.pointers[k],
                           fmt::format("a pointer that exists in the scene of {} (an earlier axis replaced its parent)",
                                       study.taskLabel(task)));
        doc[at] = resolved(value, at, study.folder);
        if (without_model && at.empty()) {
          doc.erase("sections");
          doc.erase("structures");
        }
      }
  }
  return doc;
}

}  // namespace

json Study::taskDocument(std::int64_t task) const { return taskDocumentOf(*this, task, false); }

json Study::taskDocumentWithoutModel(std::int64_t task) const { return taskDocumentOf(*this, task, true); }

Study ParseStudy(const std::string& text, const std::string& path) {
  Study study;
  study.file = path;
  study.folder = fs::absolute(fs::path(path)).parent_path();
  study.text = text;
  study.document = parseJsonText(text, path);
  ObjectReader r(study.document, path, "");
  const std::string format = r.string("format");
  if (format != kStudyFormat) r.Fail("format", fmt::format("\"{}\"", kStudyFormat));
  r.string("name", "");
  r.string("description", "");
  // The base scene.
  fs::path scene_path(r.string("scene"));
  if (scene_path.is_relative()) scene_path = study.folder / scene_path;
  study.scene_file = scene_path.lexically_normal();
  if (!fs::is_regular_file(study.scene_file))
    r.Fail("scene", fmt::format("an existing scene file (relative names resolve against the study's folder {})",
                                study.folder.string()));
  study.scene = GuardInput(path, "/scene", study.document["scene"], [&] { return LoadJsonFile(study.scene_file.string()); });
  if (study.scene.contains("ground_motions") && study.scene["ground_motions"].is_array())
    for (auto& g : study.scene["ground_motions"]) ResolveFiles(g, study.scene_file.parent_path());
  study.scene_digest = fnv1aHex(study.scene.dump());
  // "set" changes the base of every run, in order: the axes expand against its result.
  if (const json* set = r.optional("set")) {
    if (!set->is_object()) r.Fail("set", "an object {\"<pointer>\": value, ...} applied to every run");
    for (const auto& [pattern, value] : set->items()) {
      const std::string field = childPointer("/set", pattern);
      for (const auto& at : expandPointerPattern(study.scene, pattern, path, field))
        study.scene[at] = resolved(value, at, study.folder);
    }
  }

  // The axes.
  const json& axes = r.array("axes");
  if (axes.empty()) r.Fail("axes", "at least one axis {\"name\", \"pointer\", \"values\"}");
  const bool has_runs = r.has("runs"), has_sample = r.has("sample");
  if (has_runs && has_sample) r.Fail("sample", "either \"runs\" or \"sample\", not both");
  study.mode = has_runs ? "runs" : has_sample ? "sample" : "product";
  std::set<std::string> names(kStudyReservedColumns.begin(), kStudyReservedColumns.end());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    ObjectReader ar(axes[a], path, childPointer("/axes", a));
    StudyAxis axis;
    axis.name = ar.string("name");
    if (!isValidAxisName(axis.name))
      ar.Fail("name", "a column name of letters, digits, '_', '.' and '-' (at most 64)");
    if (!names.insert(axis.name).second)
      ar.Fail("name", "a name no other axis has and not one of task, status, message, wall_s, analysis_s");
    axis.pointers = ReadPointers(ar, "pointer");
    for (std::size_t k = 0; k < axis.pointers.size(); ++k)
      axis.targets.push_back(expandPointerPattern(
          study.scene, axis.pointers[k], path,
          axis.pointers.size() == 1 ? ar.pointer("pointer") : childPointer(ar.pointer("pointer"), k)));
    if (study.mode == "runs") {
      if (ar.has("values")) ar.Fail("values", "no values: the study's \"runs\" list gives them");
    } else if (study.mode == "sample" && ar.has("range")) {
      const std::vector<double> range = ar.numbers("range", 2);
      axis.has_range = true;
      axis.low = range[0], axis.high = range[1];
      if (!(axis.low < axis.high)) ar.Fail("range", "[low, high] with low < high");
      if (ar.has("values")) ar.Fail("values", "either \"range\" or \"values\", not both");
    } else {
      const json& values = ar.array("values");
      if (values.empty()) ar.Fail("values", "at least one value");
      axis.values.assign(values.begin(), values.end());
    }
    ar.Finish();
    study.axes.push_back(std::move(axis));
  }

  // The tasks.
  if (study.mode == "product") {
    std::size_t count = 1;
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
      count *= study.axes[a].values.size();
      if (count > kMaxTasks)
        FailAt(path, "/axes", axes, fmt::format("a product of at most {} runs", kMaxTasks));
    }
    study.tasks.resize(count);
    for (std::size_t t = 0; t < count; ++t) {
      std::size_t rest = t;
      std::vector<json> values(study.axes.size());
      for (std::size_t a = study.axes.size(); a-- > 0;) {
        values[a] = study.axes[a].values[rest % study.axes[a].values.size()];
        rest /= study.axes[a].values.size();
      }
      study.tasks[t] = std::move(values);
    }
  } else if (study.mode == "runs") {
    const json& runs = r.array("runs");
    if (runs.empty()) r.Fail("runs", "at least one run {\"<axis>\": value, ...}");
    if (runs.size() > kMaxTasks) r.Fail("runs", fmt::format("at most {} runs", kMaxTasks));
    for (std::size_t t = 0; t < runs.size(); ++t) {
      ObjectReader rr(runs[t], path, childPointer("/runs", t));
      std::vector<json> values;
      for (const auto& axis : study.axes) values.push_back(rr.required(axis.name, "a value for axis " + axis.name));
      rr.Finish();
      study.tasks.push_back(std::move(values));
    }
  } else {
    ObjectReader sr(r.object("sample"));
    const std::string method = sr.choice("method", {"latin_hypercube"}, "latin_hypercube");
    (void)method;
    const int count = sr.integer("count");
    sr.Check(count >= 1 && static_cast<std::size_t>(count) <= kMaxTasks, "count",
             fmt::format("a number of runs in [1, {}]", kMaxTasks));
    const double seed = sr.number("seed", 1.0);
    sr.Check(seed >= 0 && seed < 0x1.0p53 && seed == static_cast<double>(static_cast<std::uint64_t>(seed)), "seed",
             "a non-negative integer");
    sr.Finish();
    // Latin hypercube: each axis' range cut into `count` equal strata, one sample in
    // each, the strata of the axes paired by independent random permutations.
    std::mt19937_64 g(static_cast<std::uint64_t>(seed));
    const auto n = static_cast<std::size_t>(count);
    study.tasks.assign(n, std::vector<json>(study.axes.size()));
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
      std::vector<std::size_t> stratum(n);
      for (std::size_t i = 0; i < n; ++i) stratum[i] = i;
      for (std::size_t i = n; i-- > 1;) std::swap(stratum[i], stratum[Below(g, i + 1)]);
      const StudyAxis& axis = study.axes[a];
      for (std::size_t t = 0; t < n; ++t) {
        const double u = (static_cast<double>(stratum[t]) + Uniform(g)) / static_cast<double>(n);
        if (axis.has_range) {
          study.tasks[t][a] = axis.low + (axis.high - axis.low) * u;
        } else {
          const auto k = std::min(axis.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(axis.values.size())));
          study.tasks[t][a] = axis.values[k];
        }
      }
    }
  }
  r.Finish();
  study.scene_without_model = study.scene;
  if (study.scene_without_model.is_object())
    for (const char* key : {"sections", "structures"}) study.scene_without_model.erase(key);
  return study;
}

Study ReadStudyFile(const std::string& path) { return ParseStudy(ReadInputFile(path), path); }

}  // namespace abut::io
