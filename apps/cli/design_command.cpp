// `abut design`: the value of a design variable (a gap, a bumper's stiffness or
// crushing force) that keeps a response below a limit for every run of a study, or
// minimises it (lib/batch/interface_design.hpp). For a gap, the report compares the
// design with the code separation rules ABS, SRSS and DDC of the same runs
// uncoupled (lib/studies/separation_rules.hpp), the worst over runs and pairs.
//
// Sample run:
//   abut design studies/liolios-gap-design.json --out out/gap-design
//
// Exit codes: 0 a design found, 1 none in the range (or a numerical failure), 2 bad input.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <thread>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "lib/batch/interface_design.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/studies/gap_sweep.hpp"

namespace abut::cli {

namespace {

void PrintDesignHelp(std::ostream& out) {
  out << "usage: abut design DESIGN.json --out DIR [--jobs N] [--json]\n\n"
         "DESIGN.json is a study file (docs/study-format.md) with a \"design\" member:\n"
         "  {\"variable\": {\"name\": \"gap\", \"pointer\": \"/interfaces/*/pairs/*/gap\", \"range\": [0, 0.05]},\n"
         "   \"measure\": \"A.Hx\", \"goal\": \"below\", \"limit\": 900, \"tolerance\": 1e-4, \"scan\": 9}\n"
         "goal \"below\": the smallest value from which on the worst measure over the study's runs stays\n"
         "<= limit (scan, then bisection); goal \"minimise\": the value of the smallest worst measure (scan,\n"
         "then Brent's minimiser). Each evaluation is a study run into DIR/evaluation-<k>; DIR/design.json\n"
         "holds the result and DIR/design.png (gnuplot) the response against the variable. A failed run\n"
         "counts as exceeding. For a gap, the code separation rules ABS, SRSS and DDC of the runs\n"
         "uncoupled are reported beside the design.\n\n"
         "  --out DIR   output folder\n"
         "  --jobs N    worker threads per evaluation (default: the number of cores)\n"
         "  --json      print design.json\n\n"
         "Exit codes: 0 a design found, 1 none in the range, 2 bad input.\n";
}

bool designsGaps(const nlohmann::json& pointer) {
  const auto isGap = [](const nlohmann::json& p) {
    const std::string s = p.get<std::string>();
    return s.size() >= 4 && s.compare(s.size() - 4, 4, "/gap") == 0;
  };
  if (pointer.is_string()) return isGap(pointer);
  return !pointer.empty() && std::all_of(pointer.begin(), pointer.end(), [&](const auto& p) { return p.is_string() && isGap(p); });
}

// The governing code rules over the study's runs (each uncoupled) and their pairs [m].
nlohmann::json codeRulesJson(const Study& study) {
  double abs = 0.0, srss = 0.0, ddc = 0.0, exact = 0.0;
  for (std::int64_t t = 0; t < study.taskCount(); ++t) {
    const Scene scene = ParseScene(study.taskDocument(t), study.file.string(), study.scene_file.parent_path());
    const PreparedScene prepared(scene);
    for (const auto& p : UncoupledSeparation(prepared)) {
      abs = std::max(abs, p.rules.abs), srss = std::max(srss, p.rules.srss), ddc = std::max(ddc, p.rules.ddc);
      exact = std::max(exact, p.exact());
    }
  }
  return {{"abs", abs}, {"srss", srss}, {"ddc", ddc}, {"no_contact_uncoupled", exact}};
}

// The worst response against the variable: the evaluations (scan and refinement), the
// limit, the design and, for a gap, the code rules.
Figure designFigure(const DesignResult& r, const nlohmann::json& result) {
  std::vector<DesignEvaluation> sorted = r.evaluations;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  PlotPanel p;
  p.title = fmt::format("worst {} over the study's runs", r.spec.measure);
  p.xlabel = r.spec.name;
  p.ylabel = r.spec.measure;
  p.key = "top right";
  PlotSeries line, scan, refine;
  line.title = "", line.color = "#1f4e9c", line.width = 1.0;
  scan.title = "scan", scan.style = "points", scan.point_size = 1.2, scan.color = "#1f4e9c";
  refine.title = r.spec.goal == DesignSpec::Goal::kBelow ? "bisection" : "Brent", refine.style = "points";
  refine.point_size = 0.8, refine.color = "#d62728";
  for (const auto& e : sorted) {
    if (!std::isfinite(e.response)) continue;  // a failed run: no point
    line.x.push_back(e.value), line.y.push_back(e.response);
    (e.scan ? scan : refine).x.push_back(e.value);
    (e.scan ? scan : refine).y.push_back(e.response);
  }
  p.series = {line, scan};
  if (!refine.x.empty()) p.series.push_back(refine);
  if (r.spec.goal == DesignSpec::Goal::kBelow) {
    PlotSeries limit;
    limit.title = fmt::format("limit {:g}", r.spec.limit), limit.color = "#555555", limit.dash = 2;
    limit.x = {r.spec.low, r.spec.high}, limit.y = {r.spec.limit, r.spec.limit};
    p.series.push_back(limit);
  }
  if (r.value) p.markers.push_back({*r.value, fmt::format("design {:.4g}", *r.value), "#2ca02c"});
  if (result.contains("code_rules"))
    for (const char* rule : {"abs", "srss", "ddc"}) {
      const double x = result["code_rules"][rule].get<double>();
      if (x >= r.spec.low && x <= r.spec.high) p.markers.push_back({x, rule, "#888888", 3, 0.5});
    }
  Figure f;
  f.title = fmt::format("abut design: {} ({})", r.spec.name, result["goal"].get<std::string>());
  f.width = 1100, f.height = 650;
  f.panels.push_back(std::move(p));
  return f;
}

}  // namespace

int RunDesignCommand(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> file, dir;
  std::optional<int> jobs;
  bool as_json = false;
  for (Arguments a(args); a.Next();) {
    const std::string& o = a.current();
    if (o == "--help" || o == "-h") {
      PrintDesignHelp(out);
      return 0;
    } else if (o == "--out") {
      dir = a.Value();
    } else if (o == "--jobs") {
      jobs = parseInteger(o, a.Value(), 1);
    } else if (o == "--json") {
      as_json = true;
    } else if (!o.empty() && o[0] == '-') {
      throw InputError(kCommandLine, o, "", "an option of `abut design` (--out, --jobs, --json, --help)");
    } else if (!file) {
      file = o;
    } else {
      throw InputError(kCommandLine, "DESIGN", o, "one design file");
    }
  }
  if (!file) throw InputError(kCommandLine, "DESIGN", "(missing)", "a design file (a study file with \"design\")");
  if (!dir) throw InputError(kCommandLine, "--out", "(missing)", "an output folder: --out DIR");
  const DesignFile design = ReadDesignFile(*file);
  StudyRunOptions options;
  options.jobs = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const DesignResult r = RunDesign(design, *dir, options, err);

  nlohmann::json evaluations = nlohmann::json::array();
  for (const auto& e : r.evaluations)
    evaluations.push_back({{"value", e.value}, {"response", std::isfinite(e.response) ? nlohmann::json(e.response) : nlohmann::json(nullptr)},
                           {"worst_task", e.worst_task}, {"runs", e.runs}, {"failed", e.failed},
                           {"folder", e.folder.filename().string()}, {"scan", e.scan}});
  nlohmann::json result = {{"variable", r.spec.name},
                           {"measure", r.spec.measure},
                           {"goal", r.spec.goal == DesignSpec::Goal::kBelow ? "below" : "minimise"},
                           {"range", {r.spec.low, r.spec.high}},
                           {"tolerance", r.spec.tolerance},
                           {"value", r.value ? nlohmann::json(*r.value) : nlohmann::json(nullptr)},
                           {"response", r.value ? nlohmann::json(r.response) : nlohmann::json(nullptr)},
                           {"note", r.note},
                           {"evaluations", evaluations}};
  if (r.spec.goal == DesignSpec::Goal::kBelow) result["limit"] = r.spec.limit;
  if (designsGaps(r.spec.pointer)) result["code_rules"] = codeRulesJson(design.study);
  WriteFileAtomically(std::filesystem::path(*dir) / "design.json", result.dump(2) + "\n");
  GnuplotPlotter plotter(&err);  // gnuplot missing: one line on stderr, no plot
  if (const auto png = plotter.Render(designFigure(r, result)))
    WriteFileAtomically(std::filesystem::path(*dir) / "design.png", *png);

  if (as_json) {
    out << result.dump(2) << "\n";
  } else {
    out << fmt::format("design of {} ({}) over {} runs per value: {} evaluations\n", r.spec.name,
                       result["goal"].get<std::string>(), design.study.taskCount(), r.evaluations.size());
    out << fmt::format("  {:>12}  {:>14}  worst run\n", r.spec.name, r.spec.measure);
    std::vector<DesignEvaluation> sorted = r.evaluations;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    for (const auto& e : sorted)
      out << fmt::format("  {:>12.6g}  {:>14.6g}  {}{}\n", e.value, e.response, e.worst_task,
                         e.failed ? fmt::format(" ({} failed)", e.failed) : "");
    if (r.value)
      out << fmt::format("design: {} = {:.6g} ({} = {:.6g}{}); {}\n", r.spec.name, *r.value, r.spec.measure,
                         r.response,
                         r.spec.goal == DesignSpec::Goal::kBelow ? fmt::format(" <= {:g}", r.spec.limit) : "", r.note);
    else
      out << "no design: " << r.note << "\n";
    if (result.contains("code_rules")) {
      const auto& c = result["code_rules"];
      out << fmt::format("code separation rules (uncoupled, worst run and pair): ABS {:.4g} m, SRSS {:.4g} m, DDC "
                         "{:.4g} m; no contact uncoupled from {:.4g} m\n",
                         c["abs"].get<double>(), c["srss"].get<double>(), c["ddc"].get<double>(),
                         c["no_contact_uncoupled"].get<double>());
    }
    out << "wrote " << (std::filesystem::path(*dir) / "design.json").string() << "\n";
  }
  return r.value ? 0 : 1;
}

}  // namespace abut::cli
