// `abut sweep`: the gap study of any scene file (lib/studies/gap_sweep.hpp): the coupled
// run for every gap of a range, the peaks and influence coefficients per gap, the
// smallest gap without contact, and the separations the code rules (ABS, SRSS,
// DDC) would require from the uncoupled peak displacements at the pair points.
//
// Sample runs:
//   abut sweep scenes/liolios-two-buildings.json --gap 0:0.03:0.001
//   abut sweep scenes/liolios-two-buildings.json --gap 0:0.03:0.0025 --out out/sweep --dt 0.0005
//
// With --out DIR: DIR/summary.json ({"scene", "dt", "integrator", "gap_sweep"}),
// DIR/gap-sweep.csv, DIR/gap-sweep.png, written only when everything succeeded
// (lib/io/atomic_output.hpp).
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/gap_sweep_report.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/studies/gap_sweep.hpp"

namespace abut::cli {

namespace {

void PrintSweepHelp(std::ostream& out) {
  out << "usage: abut sweep SCENE.json --gap FROM:TO:STEP [--out DIR] [--dt S]\n\n"
         "Gap study of a scene file: runs it once uncoupled (interfaces ignored, everything else as in\n"
         "the file, e.g. P-Delta) and coupled once per gap FROM, FROM+STEP, ..., TO [m] (every pair of\n"
         "every interface gets that gap). Prints per gap each structure's peak |Hx|, |Hy| [kN], |Mz| [kNm],\n"
         "their influence coefficients c = (Qc - Qu)/Qu and the impacts per pair; the smallest gap without\n"
         "contact; and the separations the code rules would require from the uncoupled peak displacements\n"
         "at the pair points (ABS, SRSS, DDC with Der Kiureghian's rho), next to the exact requirement\n"
         "max_t (approach) of the uncoupled run.\n\n"
         "  --gap F:T:S   the gaps [m], e.g. 0:0.03:0.001\n"
         "  --out DIR     also write DIR/summary.json, DIR/gap-sweep.csv, DIR/gap-sweep.png\n"
         "  --dt S        time step [s] (overrides the scene file), > 0\n";
}

}  // namespace

int RunSweep(const Args& args, std::ostream& out, std::ostream& err) {
  std::string scene_path, gap_text;
  std::optional<std::filesystem::path> out_dir;
  std::optional<double> dt;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintSweepHelp(out);
      return 0;
    } else if (a == "--gap") {
      gap_text = cursor.Value();
    } else if (a == "--out") {
      out_dir = cursor.Value();
    } else if (a == "--dt") {
      dt = parsePositive(a, cursor.Value(), "s");
    } else if (!a.empty() && a[0] == '-') {
      throw InputError(kCommandLine, "argument", a, "--gap, --out, --dt or --help");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      throw InputError(kCommandLine, "argument", a, "one scene file");
    }
  }
  if (scene_path.empty()) throw InputError(kCommandLine, "SCENE.json", "", "a scene file (abut sweep SCENE.json --gap F:T:S)");
  if (gap_text.empty()) throw InputError(kCommandLine, "--gap", "", "a gap range FROM:TO:STEP [m]");
  const std::vector<double> gaps = parseGapRange(gap_text, kCommandLine, "--gap");
  std::optional<AtomicOutput> output;  // the target is checked now, before the long part
  if (out_dir) output.emplace(*out_dir);

  SceneOverrides overrides;
  if (dt) overrides.push_back({"/analysis/dt", *dt});
  Scene scene = ReadSceneFile(scene_path, overrides);
  const GapSweepResult r = GuardSceneFile(scene_path, [&] { return RunGapSweep(scene, gaps); });
  for (const auto& w : r.warnings) log().warn("{}", w);
  const std::string reference = fmt::format("run of the scene (interfaces ignored, P-Delta {})", scene.pdelta ? "on" : "off");
  std::string text = fmt::format("abut sweep {}: {} gaps from {:g} to {:g} mm; {} dt = {:g} ms\n", scene_path,
                                 gaps.size(), gaps.front() * 1e3, gaps.back() * 1e3, scene.analysis.integrator,
                                 scene.analysis.transient.dt * 1e3);
  text += formatGapSweep(r, reference);
  out << text;
  if (!out_dir) return 0;

  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["scene_file"] = scene_path;
  summary["integrator"] = scene.analysis.integrator;
  summary["dt"] = scene.analysis.transient.dt;
  summary["units"] = {{"Hx", "kN"}, {"Hy", "kN"}, {"Mz", "kNm"}, {"gap", "m"}, {"N", "kN"}};
  summary["gap_sweep"] = gapSweepJson(r, reference);
  summary["warnings"] = r.warnings;
  output->Add("summary.json", summary.dump(2) + "\n");
  std::ostringstream csv;
  WriteGapSweepCsv(r, csv);
  output->Add("gap-sweep.csv", csv.str());
  output->Add("gap-sweep.txt", text);
  GnuplotPlotter plotter(&err);
  const bool png = [&] {
    auto bytes = plotter.Render(gapSweepFigure(r, scene.name, reference));
    if (bytes) output->Add("gap-sweep.png", std::move(*bytes));
    return bytes.has_value();
  }();
  output->Commit();
  out << "\nWrote " << out_dir->string() << "/: summary.json, gap-sweep.csv, gap-sweep.txt"
      << (png ? ", gap-sweep.png" : "") << "\n";
  return 0;
}

}  // namespace abut::cli
