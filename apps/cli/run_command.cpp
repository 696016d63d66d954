// `abut run`: runs a scene file (docs/scene-format.md) and writes its summary and
// time histories.
//
// Sample runs:
//   abut run scenes/two-oscillators.json --out out/two-oscillators
//   abut run scenes/liolios-two-buildings.json --out out/C-H-0 --dt 0.0005 --integrator newmark
//   abut run scenes/liolios-two-buildings.json --out out/U0 --uncoupled --no-pdelta
//   abut run scenes/two-oscillators.json --out out/osc-1e-3 --tolerance 1e-3
//   abut run scenes/two-oscillators.json --out out/osc-d1e-3 --tolerance 1e-3 --tolerance-method doubling --initial-dt 0.002
//   abut run scenes/two-oscillators.json --out out/osc-a1e-3 --adaptive 1e-3 --integrator newmark --dt 0.005
//
// DIR/summary.json (lib/io/summary_json.hpp) and, when asked for (scene "output":
// {"history": true} or --history), DIR/history.csv are written only
// when the run succeeds, and then all at once (lib/io/atomic_output.hpp): a bad
// scene or a numerical failure leaves DIR untouched (not even created).
//
// With --tolerance TOL every peak (Hx, Hy, Mz per structure, N per pair) is to have
// an estimated relative error within TOL, relative to the scale of the peak's kind
// (lib/studies/step_doubling.hpp errorScales), by one of two methods:
//   adaptive (the default, --tolerance-method adaptive): adaptive steps with local
//     error control (StepControl::kAdaptive) at the tolerance TOL and at TOL / 4 (with
//     dt_max and dt_min halved: every step halved), the estimate per peak a third of
//     their difference (lib/studies/adaptive_tolerance.hpp;
//     moving down by 4 while some estimate exceeds TOL); the outputs are those of the
//     finer run, the estimates "adaptive_tolerance" in summary.json;
//   doubling (--tolerance-method doubling): step doubling (lib/studies/step_doubling.hpp),
//     runs at dt0, dt0/2, dt0/4, ... until every estimate is within TOL; the outputs
//     are those of that finest run, the estimates "step_doubling" in summary.json.
// Either way the outputs are those of the finest run (its own SceneResult, history
// included) and the estimates are printed. Not reaching the tolerance within
// --max-halvings is a numerical failure: nothing is written.
// Exit codes: 0 success, 1 numerical failure, 2 bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/run_plots.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/scene_file_reader.hpp"
#include "lib/io/summary_json.hpp"
#include "lib/model/modal_analysis.hpp"
#include "lib/recorders/progress_recorder.hpp"
#include "lib/scene/run_size.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/adaptive_tolerance.hpp"
#include "lib/studies/step_doubling.hpp"

namespace abut::cli {

namespace {

void PrintRunHelp(std::ostream& out) {
  out << "usage: abut run SCENE.json --out DIR [--dt S | --tolerance TOL [--tolerance-method adaptive|doubling]\n"
         "                [--initial-dt S] [--max-halvings N]] [--adaptive TOL] [--duration S] [--integrator NAME]\n"
         "                [--step-control accept|locate|adaptive]\n"
         "                [--uncoupled] [--no-pdelta] [--no-progress] [--no-plots] [--history | --no-history]\n"
         "                [--peaks interpolated|sampled]\n\n"
         "Runs the scene file and writes DIR/summary.json (peaks and their times of the base\n"
         "forces Hx, Hy [kN], Mz [kNm] and roof displacements Ux, Uy [m], Rz [rad] of every\n"
         "structure, the periods, every pair's peak forces N, T [kN], penetration [m], impacts\n"
         "and contact time [s], run statistics) and, when the scene asks for it (\"output\": {\"history\": true})\n"
         "or --history, DIR/history.csv (time histories) with the plots roof-histories.png and\n"
         "pair-forces.png (when gnuplot is installed).\n"
         "Nothing is written unless the run succeeds. The options override the scene file:\n\n"
         "  --out DIR            output folder (created; files in an existing one are replaced)\n"
         "  --dt S               time step [s], > 0\n"
         "  --tolerance TOL      every peak (Hx, Hy, Mz per structure, N per pair) with an estimated error <= TOL,\n"
         "                       in (0, 1), relative to the largest peak of its kind (shears; torques, at least\n"
         "                       shears x 1 m; N); the outputs are those of the finest run, with the estimates\n"
         "                       (not with --dt). The method:\n"
         "  --tolerance-method M adaptive (default): adaptive steps at the local-error tolerance TOL and TOL/4\n"
         "                       (dt_max halved), the estimate a third of their difference (moving down while it\n"
         "                       exceeds TOL);\n"
         "                       doubling: fixed steps dt0, dt0/2, ... (step doubling) until every estimate <= TOL\n"
         "  --adaptive TOL       adaptive steps in one run (\"step_control\": \"adaptive\", \"tolerance\": TOL,\n"
         "                       docs/scene-format.md): local error control on the steps dt / 2^k, dt the largest;\n"
         "                       no error estimate (not with --tolerance)\n"
         "  --initial-dt S       with --tolerance: doubling: the first (coarsest) step dt0 [s]; adaptive: the\n"
         "                       largest step dt_max [s] (default: the scene's dt, or dt_max)\n"
         "  --max-halvings N     with --tolerance: give up (exit 1, nothing written) after N halvings of dt or\n"
         "                       refinements of the tolerance by 4 (default 12)\n"
         "  --duration S         analysis duration [s], > 0\n"
         "  --max-steps N        refuse a run of more than N steps (default 10000000; \"max_steps\" in \"analysis\")\n"
         "  --max-history-values N  refuse a history of more than N rows x columns (default 2e7;\n"
         "                       \"max_history_values\" in \"output\")\n"
         "  --max-law-segments N refuse a normal law of more than N segments (default 500; \"max_law_segments\"\n"
         "                       in \"analysis\")\n"
      << "  --integrator NAME    " << integrators::integratorRegistry().list() << "\n" <<
         "  --step-control C     accept (fixed steps), locate (split steps at contact events) or adaptive\n"
         "  --uncoupled          ignore the interfaces (\"coupled\": false)\n"
         "  --no-pdelta          no geometric stiffness (\"pdelta\": false)\n"
         "  --no-progress        no progress bar (it is shown only on a terminal, never in CI; none with\n"
         "                       --tolerance)\n"
         "  --no-plots           no PNG plots (they need gnuplot and a history)\n"
         "  --history            record history.csv (\"output\": {\"history\": true}; off by default: the summary\n"
         "                       alone is what most runs need, and writing the history can cost more than the run)\n"
         "  --no-history         no history.csv, whatever the scene asks\n"
         "  --peaks P            interpolated (default): a peak between two steps from the parabola through\n"
         "                       the three samples around it; sampled: the largest sample, as OpenSees'\n"
         "                       recorders report it (\"peaks\" in \"output\")\n\n"
         "Exit codes: 0 success, 1 numerical failure, 2 bad input. Units: kN, m, s, t.\n";
}

// Peaks whose scale is this small are reported but not part of the step-doubling
// criterion (StepDoublingOptions::absolute_floor).
bool belowFloor(double scale, double absolute_floor) { return scale <= absolute_floor; }

// The "peaks" array of both methods: name, peak, scale, estimated_error (null below the floor).
nlohmann::json peaksJson(const std::vector<std::string>& names, const std::vector<double>& values,
                         const std::vector<double>& scales, const std::vector<double>& estimated_error,
                         double absolute_floor) {
  nlohmann::json peaks = nlohmann::json::array();
  for (std::size_t i = 0; i < names.size(); ++i)
    peaks.push_back({{"name", names[i]},
                     {"peak", values[i]},
                     {"scale", scales[i]},
                     {"estimated_error", belowFloor(scales[i], absolute_floor) ? nlohmann::json(nullptr)
                                                                              : nlohmann::json(estimated_error[i])}});
  return peaks;
}

// The per-peak table of both methods.
void PrintPeakEstimates(std::ostream& out, const std::vector<std::string>& names, const std::vector<double>& values,
                        const std::vector<double>& scales, const std::vector<double>& estimated_error,
                        double absolute_floor) {
  out << fmt::format("{:<16}{:>16}{:>16}{:>18}\n", "peak", "value", "scale", "estimated error");
  for (std::size_t i = 0; i < names.size(); ++i)
    out << fmt::format("{:<16}{:>16.6g}{:>16.6g}{:>18}\n", names[i], values[i], scales[i],
                       belowFloor(scales[i], absolute_floor) ? std::string("(not checked)")
                                                             : fmt::format("{:.3e}", estimated_error[i]));
}

nlohmann::json stepDoublingJson(const StepDoublingResult& d, const StepDoublingOptions& options) {
  const nlohmann::json peaks = peaksJson(d.names, d.peaks, d.scales, d.estimated_error, options.absolute_floor);
  return {{"tolerance", options.tolerance},
          {"order", options.order},
          {"initial_dt", options.initial_dt},
          {"dt", d.dt},
          {"dts", d.dts},
          {"converged", d.converged},
          {"max_estimated_error", d.max_estimated_error},
          {"peaks", peaks}};
}

void PrintStepDoubling(std::ostream& out, const StepDoublingResult& d, const StepDoublingOptions& options) {
  out << fmt::format("step doubling: dt = {:g} s chosen (tried {:g} s), max estimated error {:.3e} <= tolerance {:g}\n",
                     d.dt, fmt::join(d.dts, ", "), d.max_estimated_error, options.tolerance);
  PrintPeakEstimates(out, d.names, d.peaks, d.scales, d.estimated_error, options.absolute_floor);
}

nlohmann::json adaptiveToleranceJson(const AdaptiveToleranceResult& a, const AdaptiveToleranceOptions& options) {
  return {{"method", "adaptive"},
          {"tolerance", options.tolerance},
          {"refinement", options.refinement},
          {"tolerances", a.tolerances},
          {"run_tolerance", a.tolerances.back()},
          {"steps", a.steps},
          {"dt_max", a.dt_max},
          {"converged", a.converged},
          {"max_estimated_error", a.max_estimated_error},
          {"peaks", peaksJson(a.names, a.peaks, a.scales, a.estimated_error, options.absolute_floor)}};
}

void PrintAdaptiveTolerance(std::ostream& out, const AdaptiveToleranceResult& a, const AdaptiveToleranceOptions& options) {
  out << fmt::format("adaptive steps: local-error tolerance {:g} reported (runs at {:g} with dt_max {:g} s and {} "
                     "steps, rejected included), max estimated error {:.3e} <= tolerance {:g}\n",
                     a.tolerances.back(), fmt::join(a.tolerances, ", "), fmt::join(a.dt_max, ", "),
                     fmt::join(a.steps, ", "), a.max_estimated_error, options.tolerance);
  PrintPeakEstimates(out, a.names, a.peaks, a.scales, a.estimated_error, options.absolute_floor);
}

// A short human-readable account of the run.
void PrintSummary(std::ostream& out, const SceneResult& r) {
  out << fmt::format("scene {}: {} with dt = {:g} s, {}, {} steps (+{} sub-steps), {:.3f} s CPU\n", r.scene,
                     r.integrator, r.dt, r.coupled ? "coupled" : "uncoupled", r.stats.steps, r.stats.substeps,
                     r.cpu_seconds);
  out << fmt::format("{:<12}{:>12}{:>12}{:>14}{:>12}{:>12}{:>12}\n", "structure", "Hx [kN]", "Hy [kN]", "Mz [kNm]",
                     "Ux [mm]", "Uy [mm]", "Rz [mrad]");
  for (const auto& s : r.structures)
    out << fmt::format("{:<12}{:>12.2f}{:>12.2f}{:>14.2f}{:>12.3f}{:>12.3f}{:>12.4f}\n", s.name, s.Hx.peak, s.Hy.peak,
                       s.Mz.peak, 1e3 * s.Ux.peak, 1e3 * s.Uy.peak, 1e3 * s.Rz.peak);
  if (!r.pairs.empty()) {
    out << fmt::format("{:<16}{:>12}{:>10}{:>12}{:>16}{:>10}{:>12}\n", "pair", "N [kN]", "at [s]", "T [kN]",
                       "penetr. [mm]", "impacts", "contact [s]");
    for (const auto& p : r.pairs)
      out << fmt::format("{:<16}{:>12.2f}{:>10.4f}{:>12.2f}{:>16.4f}{:>10}{:>12.4f}\n", p.name, p.N.peak, p.N.time,
                         p.T.peak, 1e3 * std::max(0.0, p.penetration.max), p.impacts, p.contact_time);
  }
}

// The halvings step doubling may make from dt0 (at most options.max_halvings):
// refused before any run when dt0 is too coarse to estimate anything (more than a
// tenth of the duration or half the shortest fundamental period: every run would
// be a step or two, and their equal peaks an estimated error of 0) or when the
// history of a halving would be unevenly spaced; capped where one more halving
// would pass the step or history limit (at least the two that three runs need).
int stepDoublingHalvings(const Scene& scene, const StepDoublingOptions& options, bool dt0_from_cli) {
  const double dt0 = options.initial_dt;
  const auto refuse = [&](const std::string& expected) -> void {
    if (dt0_from_cli) throw InputError(kCommandLine, "--initial-dt", fmt::format("{:g}", dt0), expected);
    throw InputError(kCommandLine, "--tolerance", fmt::format("{:g}", options.tolerance),
                     fmt::format("a scene dt (the first step, {:g} s) that is {}; give --initial-dt", dt0, expected));
  };
  const double duration = scene.analysis.transient.duration;
  if (dt0 > duration / 10.0) refuse(fmt::format("a first step of at most a tenth of the duration {:g} s", duration));
  const PreparedScene prepared(scene);
  double period = std::numeric_limits<double>::infinity();
  for (const auto& s : prepared.model().structures) {
    const Vector periods = ModalAnalysis(prepared.model(), s.id).periods;
    if (periods.size() > 0) period = std::min(period, periods.maxCoeff());
  }
  if (dt0 > period / 2.0)
    refuse(fmt::format("a first step of at most half the shortest fundamental period, {:g} s / 2", period));
  TransientOptions t = scene.analysis.transient;
  int runs = 0;  // the runs dt0, dt0/2, ... within the limits
  for (double dt = dt0; runs <= options.max_halvings; dt /= 2.0) {
    t.dt = dt;
    if (nominalSteps(t) > static_cast<double>(t.max_steps) ||
        historyValues(scene, dt) > scene.output.max_history_values)
      break;
    if (scene.output.record_history && !evenHistoryInterval(scene.output.history_interval, dt))
      refuse(fmt::format("a step whose halvings divide the history_interval {:g} s evenly ({:g} s does not)",
                         scene.output.history_interval, dt));
    ++runs;
  }
  const int halvings = runs - 1;
  if (halvings < 2)
    refuse(fmt::format("a first step whose quarter {:g} s stays within --max-steps {} and --max-history-values {:g} "
                       "(three runs are needed)",
                       dt0 / 4.0, t.max_steps, scene.output.max_history_values));
  return halvings;
}

}  // namespace

int RunRun(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> scene_path, out_dir, integrator, step_control, tolerance_text, tolerance_method, peaks;
  std::optional<double> dt, duration, tolerance, initial_dt, adaptive;
  std::optional<int> max_halvings, max_steps, max_law_segments;
  std::optional<double> max_history_values;
  bool uncoupled = false, no_pdelta = false, progress = true, with_plots = true;
  std::optional<bool> history;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintRunHelp(out);
      return 0;
    } else if (a == "--out") {
      out_dir = cursor.Value();
    } else if (a == "--dt") {
      dt = parsePositive(a, cursor.Value(), "s");
    } else if (a == "--duration") {
      duration = parsePositive(a, cursor.Value(), "s");
    } else if (a == "--tolerance") {
      tolerance_text = cursor.Value();
      tolerance = parseNumber(a, *tolerance_text, {.min = 0.0, .max = 1.0, .min_open = true, .max_open = true});
    } else if (a == "--tolerance-method") {
      tolerance_method = parseChoice(a, cursor.Value(), {"adaptive", "doubling"});
    } else if (a == "--adaptive") {
      adaptive = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 1.0, .min_open = true, .max_open = true});
    } else if (a == "--initial-dt") {
      initial_dt = parsePositive(a, cursor.Value(), "s");
    } else if (a == "--max-halvings") {
      max_halvings = parseInteger(a, cursor.Value(), 1);
    } else if (a == "--max-steps") {
      max_steps = parseInteger(a, cursor.Value(), 1);
    } else if (a == "--max-law-segments") {
      max_law_segments = parseInteger(a, cursor.Value(), 1);
    } else if (a == "--max-history-values") {
      max_history_values = parseNumber(a, cursor.Value(), {.min = 1.0});
    } else if (a == "--integrator") {
      integrator = parseChoice(a, cursor.Value(), integrators::integratorNames());
    } else if (a == "--step-control") {
      step_control = parseChoice(a, cursor.Value(), {"accept", "locate", "adaptive"});
    } else if (a == "--uncoupled") {
      uncoupled = true;
    } else if (a == "--no-pdelta") {
      no_pdelta = true;
    } else if (a == "--no-progress") {
      progress = false;
    } else if (a == "--no-plots") {
      with_plots = false;
    } else if (a == "--history" || a == "--no-history") {
      history = a == "--history";
    } else if (a == "--peaks") {
      peaks = parseChoice(a, cursor.Value(), {"interpolated", "sampled"});
    } else if (!a.empty() && a[0] == '-') {
      throw InputError(kCommandLine, "argument", a,
                       "--out, --dt, --tolerance, --tolerance-method, --adaptive, --initial-dt, --max-halvings, "
                       "--duration, --max-steps, --max-history-values, --max-law-segments, --integrator, "
                       "--step-control, --uncoupled, --no-pdelta, --no-progress, --no-plots, --history, --no-history, "
                       "--peaks or --help");
    } else if (scene_path) {
      throw InputError(kCommandLine, "argument", a, "one scene file (a second one was given)");
    } else {
      scene_path = a;
    }
  }
  if (!scene_path) throw InputError(kCommandLine, "SCENE.json", "(missing)", "a scene file (see `abut run --help`)");
  if (!out_dir) throw InputError(kCommandLine, "--out", "(missing)", "an output folder: --out DIR");
  if (tolerance && dt)
    throw InputError(kCommandLine, "--tolerance", *tolerance_text,
                     fmt::format("either --tolerance (the steps chosen to it) or --dt {:g}, not both", *dt));
  if (tolerance && adaptive)
    throw InputError(kCommandLine, "--adaptive", fmt::format("{:g}", *adaptive),
                     "either --adaptive (adaptive steps in one run) or --tolerance (with an error estimate), not both");
  if (!tolerance && tolerance_method)
    throw InputError(kCommandLine, "--tolerance-method", *tolerance_method, "only with --tolerance");
  const bool adaptive_tolerance = tolerance && tolerance_method.value_or("adaptive") == "adaptive";
  if (adaptive_tolerance && step_control && *step_control != "adaptive")
    throw InputError(kCommandLine, "--step-control", *step_control,
                     "none or adaptive with --tolerance (method adaptive; --tolerance-method doubling takes "
                     "accept or locate)");
  if (adaptive && step_control && *step_control != "adaptive")
    throw InputError(kCommandLine, "--step-control", *step_control, "none or adaptive with --adaptive");
  if (!tolerance && initial_dt)
    throw InputError(kCommandLine, "--initial-dt", fmt::format("{:g}", *initial_dt), "only with --tolerance");
  if (!tolerance && max_halvings)
    throw InputError(kCommandLine, "--max-halvings", fmt::format("{}", *max_halvings), "only with --tolerance");

  // The scene, with the command line's overrides applied to the document.
  nlohmann::json document = LoadJsonFile(*scene_path);
  SceneOverrides overrides;
  // adaptive: --dt is the largest step (the scene's "dt_max" when it has one).
  const bool dt_is_dt_max = (adaptive || adaptive_tolerance || step_control == "adaptive") && document.is_object() &&
                            document.contains("analysis") && document["analysis"].is_object() &&
                            document["analysis"].contains("dt_max");
  if (dt) overrides.push_back({dt_is_dt_max ? "/analysis/dt_max" : "/analysis/dt", *dt});
  if (adaptive) {
    overrides.push_back({"/analysis/step_control", std::string("adaptive")});
    overrides.push_back({"/analysis/tolerance", *adaptive});
  }
  if (adaptive_tolerance) {
    overrides.push_back({"/analysis/step_control", std::string("adaptive")});
    overrides.push_back({"/analysis/tolerance", *tolerance});
    if (initial_dt) overrides.push_back({dt_is_dt_max ? "/analysis/dt_max" : "/analysis/dt", *initial_dt});
  }
  if (duration) overrides.push_back({"/analysis/duration", *duration});
  if (integrator) {
    // Options written for another integrator do not apply to this one.
    if (document.is_object() && document.contains("analysis") && document["analysis"].is_object() &&
        document["analysis"].value("integrator", std::string("houbolt")) != *integrator)
      document["analysis"].erase("integrator_options");
    overrides.push_back({"/analysis/integrator", *integrator});
  }
  if (step_control) overrides.push_back({"/analysis/step_control", *step_control});
  if (max_steps) overrides.push_back({"/analysis/max_steps", *max_steps});
  if (max_history_values) overrides.push_back({"/output/max_history_values", *max_history_values});
  if (history) {
    if (document.is_object() && !document.contains("output")) document["output"] = nlohmann::json::object();
    overrides.push_back({"/output/history", *history});
  }
  if (peaks) {
    if (document.is_object() && !document.contains("output")) document["output"] = nlohmann::json::object();
    overrides.push_back({"/output/peaks", *peaks});
  }
  if (max_law_segments) overrides.push_back({"/analysis/max_law_segments", *max_law_segments});
  if (uncoupled) overrides.push_back({"/coupled", false});
  if (no_pdelta) overrides.push_back({"/pdelta", false});
  ApplySceneOverrides(document, overrides, *scene_path);
  Scene scene = ParseScene(document, *scene_path,
                           std::filesystem::absolute(std::filesystem::path(*scene_path)).parent_path());
  AtomicOutput output(*out_dir);  // checks the name; creates nothing yet

  SceneResult result;
  std::optional<StepDoublingResult> doubling;
  StepDoublingOptions doubling_options;
  std::optional<AdaptiveToleranceResult> refined;
  AdaptiveToleranceOptions refined_options;
  if (adaptive_tolerance) {
    refined_options.tolerance = *tolerance;
    if (max_halvings) refined_options.max_refinements = *max_halvings;
    // `result` is the SceneResult of the finer run, the one reported (its own history).
    refined = GuardSceneFile(*scene_path, [&] { return RunSceneAdaptiveToTolerance(scene, refined_options, &result); });
    if (!refined->converged) {
      const auto& e = refined->estimated_error;
      const auto worst = static_cast<std::size_t>(std::max_element(e.begin(), e.end()) - e.begin());
      throw NumericalError(fmt::format(
          "adaptive steps did not reach --tolerance {:g} within {} refinements (local-error tolerances {:g}): best "
          "estimated error {:.3e}{} at tolerance {:g}; try a larger --max-halvings or --tolerance, or "
          "--tolerance-method doubling",
          refined_options.tolerance, refined_options.max_refinements, fmt::join(refined->tolerances, ", "),
          refined->max_estimated_error, worst < refined->names.size() ? " (peak " + refined->names[worst] + ")" : "",
          refined->tolerances.back()));
    }
  } else if (tolerance) {
    doubling_options.tolerance = *tolerance;
    doubling_options.initial_dt = initial_dt ? *initial_dt : scene.analysis.transient.dt;
    if (max_halvings) doubling_options.max_halvings = *max_halvings;
    const int requested_halvings = doubling_options.max_halvings;
    doubling_options.max_halvings = GuardSceneFile(
        *scene_path, [&] { return stepDoublingHalvings(scene, doubling_options, initial_dt.has_value()); });
    // `result` is the SceneResult of the finest run, the one reported (its own history).
    doubling = GuardSceneFile(*scene_path, [&] { return RunSceneToTolerance(scene, doubling_options, &result); });
    if (!doubling->converged) {
      const auto& e = doubling->estimated_error;
      const auto worst = static_cast<std::size_t>(std::max_element(e.begin(), e.end()) - e.begin());
      throw NumericalError(fmt::format(
          "step doubling did not reach --tolerance {:g} within {} halvings (dts {:g} s): best estimated error "
          "{:.3e}{} at dt = {:g} s; try a larger --max-halvings or --tolerance{}",
          doubling_options.tolerance, doubling_options.max_halvings, fmt::join(doubling->dts, ", "),
          doubling->max_estimated_error, worst < doubling->names.size() ? " (peak " + doubling->names[worst] + ")" : "",
          doubling->dt,
          doubling_options.max_halvings < requested_halvings
              ? fmt::format(" (the halvings stop at {} of the {} asked: one more would pass --max-steps {} or "
                            "--max-history-values {:g})",
                            doubling_options.max_halvings, requested_halvings, scene.analysis.transient.max_steps,
                            scene.output.max_history_values)
              : std::string()));
    }
  } else {
    // Errors the model finds (a structure without mass) name the file, not "<api>".
    const auto prepared = GuardSceneFile(*scene_path, [&] { return std::make_unique<const PreparedScene>(scene); });
    std::optional<ProgressRecorder> bar;
    if (progress && showProgressOnStderr())
      bar.emplace(err, ProgressRecorder::Options{scene.analysis.transient.duration, 30, scene.name});
    result = GuardSceneFile(*scene_path, [&] { return prepared->Run(scene.coupled, bar ? &*bar : nullptr); });
  }

  // A step coarse against the contacts or the shortest mode (lib/scene/step_size_check.hpp):
  // said on stderr and in summary.json ("warnings"), never silently.
  for (const auto& w : result.warnings) log().warn("{}", w);
  nlohmann::json summary = summaryJson(result);
  summary["scene_file"] = *scene_path;
  if (doubling) summary["step_doubling"] = stepDoublingJson(*doubling, doubling_options);
  if (refined) summary["adaptive_tolerance"] = adaptiveToleranceJson(*refined, refined_options);
  output.Add("summary.json", summary.dump(2) + "\n");
  if (result.history) {
    std::ostringstream csv;
    result.history->WriteCsv(csv);
    output.Add("history.csv", csv.str());
  }
  std::vector<std::string> plots;
  if (result.history && with_plots) {  // gnuplot missing: one line on stderr, no plots
    GnuplotPlotter plotter(&err);
    if (auto png = plotter.Render(roofHistoryFigure(result))) {
      output.Add("roof-histories.png", std::move(*png));
      plots.emplace_back("roof-histories.png");
      if (const auto pairs = pairForceFigure(result))
        if (auto forces = plotter.Render(*pairs)) output.Add("pair-forces.png", std::move(*forces)), plots.emplace_back("pair-forces.png");
    }
  }
  output.Commit();
  PrintSummary(out, result);
  if (doubling) PrintStepDoubling(out, *doubling, doubling_options);
  if (refined) PrintAdaptiveTolerance(out, *refined, refined_options);
  out << "wrote " << (output.folder() / "summary.json").string() << (result.history ? " and history.csv" : "");
  for (const auto& plot : plots) out << ", " << plot;
  out << "\n";
  return 0;
}

}  // namespace abut::cli
