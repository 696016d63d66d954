// `abut accuracy`: spectral accuracy of a time integrator on the undamped
// oscillator, from its amplification matrix (integrators/accuracy.hpp).
//
// Sample runs:
//   abut accuracy --integrator houbolt --dt-over-T 0.1
//   abut accuracy --integrator generalized-alpha --rho-inf 0.8 --json
//   abut accuracy --integrator newmark --dt-over-T 0.01,0.1 --dt-over-T 1
//   abut accuracy --integrator houbolt --scene scenes/liolios-two-buildings.json [--dt 0.001]
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "integrators/accuracy.hpp"
#include "integrators/generalized_alpha.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/model/modal_analysis.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::cli {

namespace {

void PrintAccuracyHelp(std::ostream& out) {
  out << "usage: abut accuracy --integrator NAME [--dt-over-T X[,X...]]... [--rho-inf R] [--json]\n"
         "       abut accuracy --integrator NAME --scene SCENE.json [--dt S] [--json]\n\n"
         "Period elongation (T_num - T)/T, amplitude decay per cycle (fraction of the\n"
         "amplitude lost in one numerical period) and spectral radius of the integrator's\n"
         "amplification matrix for the undamped oscillator, at each ratio dt/T\n"
         "(default 0.01,0.05,0.1,0.2,0.5).\n\n"
      << "  --integrator NAME   " << integrators::integratorRegistry().list() << "\n" <<
         "  --dt-over-T X       step over natural period, > 0 (repeatable, comma lists)\n"
         "  --rho-inf R         generalized-alpha high-frequency spectral radius in [0, 1] (default 0.9)\n"
         "  --scene FILE        every mode of every structure of a scene (K + G when P-Delta is on)\n"
         "  --dt S              step for --scene [s] (default: the scene's analysis dt)\n"
         "  --json              machine-readable output: one object, or an array for several ratios\n";
}

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::string cell(double x, const char* fmt_spec) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return "inf";
  return fmt::format(fmt::runtime(fmt_spec), x);
}

}  // namespace

int RunAccuracy(const Args& args, std::ostream& out, std::ostream&) {
  std::string name;
  std::vector<double> ratios;
  bool json = false, have_rho = false;
  std::string scene_path;
  double scene_dt = 0.0;
  double rho_inf = 0.0;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintAccuracyHelp(out);
      return 0;
    } else if (a == "--integrator") {
      name = cursor.Value();
    } else if (a == "--dt-over-T") {
      for (double x : parseNumberList(a, cursor.Value(), kPositive)) ratios.push_back(x);
    } else if (a == "--rho-inf") {
      rho_inf = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 1.0});
      have_rho = true;
    } else if (a == "--scene") {
      scene_path = cursor.Value();
    } else if (a == "--dt") {
      scene_dt = parsePositive(a, cursor.Value(), "s");
    } else if (a == "--json") {
      json = true;
    } else {
      throw InputError(kCommandLine, "argument", a, "--integrator, --dt-over-T, --rho-inf, --scene, --dt, --json or --help");
    }
  }
  if (name.empty())
    throw InputError(kCommandLine, "--integrator", "", "an integrator name (" + integrators::integratorRegistry().list() + ")");
  if (!integrators::integratorRegistry().contains(name))
    throw InputError(kCommandLine, "--integrator", name, "one of " + integrators::integratorRegistry().list());
  if (have_rho && name != "generalized-alpha")
    throw InputError(kCommandLine, "--rho-inf", fmt::format("{}", rho_inf), "only with --integrator generalized-alpha");
  ParameterSet options(kCommandLine, "--integrator options: ");
  if (have_rho) options.Set("rho_inf", rho_inf);
  const auto integrator = integrators::makeIntegrator(name, options);
  // Per mode of a scene: dt / T_i for every structure's modes.
  struct ModeLabel {
    std::string structure;
    int mode;
    double period;
  };
  std::vector<ModeLabel> modes;
  if (!scene_path.empty()) {
    if (!ratios.empty()) throw InputError(kCommandLine, "--dt-over-T", "given with --scene", "one of --scene or --dt-over-T");
    const Scene scene = ReadSceneFile(scene_path);
    const auto prepared_ptr = GuardSceneFile(scene_path, [&] { return std::make_unique<PreparedScene>(scene); });
    const PreparedScene& prepared = *prepared_ptr;
    const double dt = scene_dt > 0.0 ? scene_dt : scene.analysis.transient.dt;
    for (const auto& s : prepared.model().structures) {
      const ModalResult m = ModalAnalysis(prepared.model(), s.id);
      for (int i = 0; i < m.periods.size(); ++i) {
        modes.push_back({s.name, i + 1, m.periods(i)});
        ratios.push_back(dt / m.periods(i));
      }
    }
  } else if (scene_dt > 0.0) {
    throw InputError(kCommandLine, "--dt", fmt::format("{}", scene_dt), "--dt only with --scene");
  }
  const bool default_list = ratios.empty();
  if (default_list) ratios = {0.01, 0.05, 0.1, 0.2, 0.5};

  std::vector<integrators::AccuracyResult> results;
  for (double x : ratios) results.push_back(integrators::analyzeAccuracy(name, x, options));

  if (json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& r : results) {
      nlohmann::json o;
      o["integrator"] = name;
      o["dt_over_T"] = r.dt_over_T;
      o["period_elongation"] = finiteOrNull(r.period_elongation);
      o["amplitude_decay"] = finiteOrNull(r.amplitude_decay);
      o["spectral_radius"] = finiteOrNull(r.spectral_radius);
      if (!modes.empty()) {
        const auto& m = modes[static_cast<std::size_t>(arr.size())];
        o["structure"] = m.structure;
        o["mode"] = m.mode;
        o["period"] = m.period;
      }
      arr.push_back(o);
    }
    out << (results.size() == 1 && !default_list && modes.empty() ? arr[0].dump(2) : arr.dump(2)) << "\n";
    return 0;
  }
  out << "integrator: " << name;
  if (const auto* g = dynamic_cast<const integrators::GeneralizedAlpha*>(integrator.get()))
    out << fmt::format(" (rho_inf = {:g})", g->options().rho_inf);
  out << "\nundamped oscillator, amplification-matrix eigenvalues\n";
  if (!modes.empty()) out << fmt::format("{:>10}  {:>5}  {:>10}  ", "structure", "mode", "T [s]");
  out << fmt::format("{:>10}  {:>18}  {:>16}  {:>16}\n", "dt/T", "period elongation", "amplitude decay", "spectral radius");
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    if (!modes.empty()) out << fmt::format("{:>10}  {:>5}  {:>10.6f}  ", modes[k].structure, modes[k].mode, modes[k].period);
    out << fmt::format("{:>10g}  {:>18}  {:>16}  {:>16}\n", r.dt_over_T, cell(r.period_elongation, "{:.6e}"),
                       cell(r.amplitude_decay, "{:.6e}"), cell(r.spectral_radius, "{:.6f}"));
  }
  out << "period elongation = (T_num - T)/T; amplitude decay = fraction of the amplitude lost per cycle\n";
  return 0;
}

}  // namespace abut::cli
