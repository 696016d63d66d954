#include "lib/batch/ida_tracing.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "lib/batch/study_plan.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/scene_file_reader.hpp"
#include "lib/io/study_database.hpp"

namespace abut::inline batch {

namespace {

using nlohmann::json;

IdaSpec IdaSpecOf(const json& ida, const std::string& path, const Study& base) {
  ObjectReader r(ida, path, "/ida");
  IdaSpec spec;
  ObjectReader in(r.required("intensity", "{\"name\", \"pointer\", \"first\", \"step\", \"max\"}"), path,
                  r.pointer("intensity"));
  spec.name = in.string("name");
  for (const auto& axis : base.axes)
    if (axis.name == spec.name) in.Fail("name", "a name that is not one of the study's axes");
  spec.pointer = in.required("pointer", "a JSON pointer (or a list of them) to the scene's intensity");
  if (!spec.pointer.is_string() && !spec.pointer.is_array()) in.Fail("pointer", "a JSON pointer or a list of them");
  spec.first = in.number("first");
  if (!(spec.first > 0.0)) in.Fail("first", "an intensity > 0");
  spec.step = in.number("step");
  if (!(spec.step > 0.0)) in.Fail("step", "a step > 0");
  spec.growth = in.number("growth", 1.0);
  if (!(spec.growth >= 1.0 && spec.growth <= 10.0)) in.Fail("growth", "a factor in [1, 10]");
  spec.max = in.number("max");
  if (!(spec.max >= spec.first)) in.Fail("max", "an intensity >= first");
  in.Finish();
  ObjectReader lim(r.required("limit", "{\"measure\": COLUMN, \"value\": X}"), path, r.pointer("limit"));
  spec.measure = lim.string("measure");
  spec.limit = lim.number("value");
  lim.Finish();
  spec.fill = r.integer("fill", 3);
  if (spec.fill < 0 || spec.fill > 20) r.Fail("fill", "an integer in [0, 20]");
  r.Finish();
  return spec;
}

// The state of one curve's hunt and fill.
struct Curve {
  std::int64_t base_task = 0;
  IdaCurveTrace trace;
  int hunt_steps = 0, fills = 0;
  bool done = false;
  double next = 0.0;
};

// A study document in "runs" mode: the base axes and the intensity, one run per
// (curve, intensity).
json RunsDocument(const IdaFile& ida, const std::vector<std::pair<std::int64_t, double>>& runs) {
  json doc = ida.document;
  for (auto& axis : doc["axes"]) axis.erase("values");
  doc["axes"].push_back({{"name", ida.spec.name}, {"pointer", ida.spec.pointer}});
  json list = json::array();
  for (const auto& [task, x] : runs) {
    json run = json::object();
    for (std::size_t a = 0; a < ida.base.axes.size(); ++a)
      run[ida.base.axes[a].name] = ida.base.tasks[static_cast<std::size_t>(task)][a];
    run[ida.spec.name] = x;
    list.push_back(run);
  }
  doc["runs"] = list;
  return doc;
}

// Advances a curve after its run at `x` gave `measure` (NaN: failed).
void Advance(Curve& c, const IdaSpec& spec, double x, double measure) {
  c.trace.points.emplace_back(x, measure);
  const bool at_limit = std::isnan(measure) || measure >= spec.limit;
  if (!c.trace.above) {  // hunting
    if (at_limit) {
      c.trace.above = x;
      if (!c.trace.below) c.trace.below = 0.0;
    } else {
      c.trace.below = x;
      const double next = x + spec.step * std::pow(spec.growth, c.hunt_steps++);
      if (next > spec.max * (1.0 + 1e-12)) {
        c.done = true;  // censored at x
        return;
      }
      c.next = next;
      return;
    }
  } else {  // filling
    (at_limit ? c.trace.above : c.trace.below) = x;
    ++c.fills;
  }
  if (c.fills >= spec.fill) {
    c.done = true;
    return;
  }
  c.next = 0.5 * (*c.trace.below + *c.trace.above);
}

}  // namespace

IdaFile ReadIdaFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", path, "a readable IDA file (a study file with \"ida\")");
  std::ostringstream text;
  text << in.rdbuf();
  json document = parseJsonText(text.str(), path);
  if (!document.is_object() || !document.contains("ida"))
    throw InputError(path, "/ida", "(missing)", "a study file with an \"ida\" member (docs/earthquake-engineering.md)");
  if (document.contains("runs") || document.contains("sample"))
    throw InputError(path, document.contains("runs") ? "/runs" : "/sample", "(given)",
                     "a product of axes: the curves of an IDA are every combination of the axes' values");
  const json ida = document["ida"];
  document.erase("ida");
  IdaFile file{path, document, ParseStudy(document.dump(2), path), {}};
  file.spec = IdaSpecOf(ida, path, file.base);
  return file;
}

IdaTraceResult RunIdaTracing(const IdaFile& ida, const std::filesystem::path& dir, const StudyRunOptions& options,
                             std::ostream& log) {
  PrepareStudyFolder(dir);
  const auto merged_path = studyDatabasePath(dir, 0, 1);
  if (std::filesystem::exists(merged_path))
    throw InputError(merged_path.string(), "file", merged_path.string(),
                     "an IDA output folder without a study.sqlite (this one holds a finished IDA: choose another)");
  std::vector<Curve> curves(static_cast<std::size_t>(ida.base.taskCount()));
  for (std::size_t k = 0; k < curves.size(); ++k) {
    curves[k].base_task = static_cast<std::int64_t>(k);
    curves[k].trace.label = ida.base.taskLabel(static_cast<std::int64_t>(k));
    curves[k].next = ida.spec.first;
  }
  IdaTraceResult result;
  std::vector<std::pair<std::int64_t, double>> all_runs;  // (curve, intensity), in the order run
  std::vector<StudyRow> all_rows;
  std::vector<StudyColumn> columns;
  while (true) {
    std::vector<std::pair<std::int64_t, double>> round;
    for (const auto& c : curves)
      if (!c.done) round.emplace_back(c.base_task, c.next);
    if (round.empty()) break;
    const Study study = ParseStudy(RunsDocument(ida, round).dump(2), ida.path);
    const StudyRunSummary summary =
        RunStudy(study, dir / fmt::format("round-{}", result.rounds), options, log);
    const StudyDatabase db = StudyDatabase::OpenExisting(summary.database);
    columns = db.columns();
    std::size_t status = 0, measure = columns.size();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c].name == "status") status = c;
      if (columns[c].name == ida.spec.measure) measure = c;
    }
    if (measure == columns.size() || measure <= status)
      throw InputError(ida.path, "/ida/limit/measure", ida.spec.measure, "a peak column of the study's runs");
    for (const auto& row : db.rows()) {
      const auto [curve, x] = round[static_cast<std::size_t>(row.task)];
      double m = std::nan("");
      if (std::get<std::string>(row.values[status]) == "ok") {
        if (const auto* d = std::get_if<double>(&row.values[measure])) m = *d;
        else if (const auto* i = std::get_if<long long>(&row.values[measure])) m = static_cast<double>(*i);
        else m = 0.0;  // NULL: a pair that never closed
      }
      Advance(curves[static_cast<std::size_t>(curve)], ida.spec, x, m);
      all_runs.emplace_back(curve, x);
      StudyRow merged = row;
      merged.task = static_cast<long long>(all_rows.size());
      all_rows.push_back(std::move(merged));
    }
    log << fmt::format("ida: round {}: {} runs, {} curves still tracing\n", result.rounds, round.size(),
                       std::count_if(curves.begin(), curves.end(), [](const Curve& c) { return !c.done; }));
    ++result.rounds;
  }
  // Every run as one study: `abut fragility` and `abut study plot` read it.
  const Study merged = ParseStudy(RunsDocument(ida, all_runs).dump(2), ida.path);
  const StudyPlan plan = PlanStudy(merged, options.jobs);
  if (plan.columns != columns) throw LogicError("ida: the merged study's columns differ from its rounds'");
  StudyDatabase db = StudyDatabase::Open(merged_path, studyIdentityOf(merged, 0, 1), plan.columns);
  db.InsertMany(all_rows);
  db.WriteCsv(studyCsvPath(dir, 0, 1));
  db.Close();
  for (auto& c : curves) result.curves.push_back(std::move(c.trace));
  result.runs = static_cast<int>(all_rows.size());
  result.database = merged_path;
  return result;
}

}  // namespace abut::batch
