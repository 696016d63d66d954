// `abut example liolios`: the seed paper's two-building example end to end.
// Runs every case of the scene specification's section 9
// (../shared/scenes/liolios-two-buildings.md; model script
// apps/models/liolios_two_buildings.cpp), prints Table 1 next to the paper's, a
// table of all cases and the convergence check (dt halved twice; a second
// integrator), optionally the gap study, and writes summary.json, the main case's
// history C-H-0.csv and the PNG plots into the output folder (all or nothing).
//
// Sample runs:
//   abut example liolios --out out/liolios
//   abut example liolios --out out/liolios-newmark --integrator newmark --dt 0.0005
//   abut example liolios --out out/liolios-gaps --sweep-gap 0:0.03:0.001
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/gap_sweep_report.hpp"
#include "apps/cli/table1.hpp"
#include "apps/models/liolios_two_buildings.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/gap_sweep.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::cli {

namespace {

namespace fs = std::filesystem;

void PrintExampleHelp(std::ostream& out) {
  out << "usage: abut example liolios --out DIR [--integrator NAME] [--dt S]\n"
         "                            [--step-control accept|locate] [--sweep-gap FROM:TO:STEP]\n\n"
         "The seed paper's example: two adjacent one-storey RC buildings A (symmetric) and B\n"
         "(asymmetric) pounding with friction, crushing and P-Delta under the ground motion\n"
         "u_g = 10 mm exp(-2t) sin(4 pi t) along X (scene: shared/scenes/liolios-two-buildings.md).\n"
         "Runs the 12 cases U0, U1, C-H-0/2/5/10/20, C-F-0/2/5/10/20, prints Table 1 next to the\n"
         "paper's, all cases, and the convergence check (U0 and C-H-0 at dt/2 and dt/4; C-H-0 with a\n"
         "second integrator). Writes into DIR (only if everything succeeds):\n"
         "  summary.json        peaks of |Hx|, |Hy| [kN], |Mz| [kNm] of A and B per case, and more\n"
         "  C-H-0.csv           time histories of the main case, every 2 ms\n"
         "  table1.txt          the printed tables\n"
         "  *.png               plots (through gnuplot; skipped with a notice if gnuplot is missing)\n"
         "  gap-sweep.csv/.png  with --sweep-gap\n\n"
         "  --out DIR            output folder (replaced as a whole)\n"
      << "  --integrator NAME    houbolt (default), or one of " << integrators::integratorRegistry().list() << "\n" <<
         "  --dt S               time step [s], 0 < S <= 0.01 (default 0.001)\n"
         "  --step-control M     accept (default): contact changes take effect at the step end;\n"
         "                       locate: steps are split at contact events\n"
         "  --sweep-gap F:T:S    also the gap study: the coupled holonomic case for each gap F, F+S, ..., T [m]\n";
}

struct ExampleOptions {
  fs::path out;
  models::LioliosSettings settings;
  std::vector<double> gaps;  // empty: no gap study
};

// Progress on a terminal only (not in CI logs, not when piped, not in tests).
class Progress {
 public:
  Progress(std::ostream& err, int total) : on_(&err == &std::cerr && isatty(STDERR_FILENO)), err_(err), total_(total) {}
  void Step(const std::string& what) {
    ++done_;
    if (on_) err_ << fmt::format("\r[{:>3}/{}] {:<40}", done_, total_, what) << std::flush;
  }
  ~Progress() {
    if (on_) err_ << "\r" << std::string(60, ' ') << "\r" << std::flush;
  }

 private:
  bool on_;
  std::ostream& err_;
  int total_, done_ = 0;
};

SceneResult RunCase(const models::LioliosCase& c, models::LioliosSettings s, bool history, double interval) {
  s.history_interval = interval;
  Scene scene = models::buildLioliosScene(c, s);
  scene.output.record_history = history;
  return RunScene(scene);
}

nlohmann::json rowJson(const Table1Row& r) {
  return {{"A", {{"Hx", r.HxA}, {"Hy", r.HyA}, {"Mz", r.MzA}}}, {"B", {{"Hx", r.HxB}, {"Hy", r.HyB}, {"Mz", r.MzB}}}};
}

nlohmann::json coefficientsJson(const std::array<std::optional<double>, 6>& c) {
  auto v = [&](int i) { return c[i] ? nlohmann::json(*c[i]) : nlohmann::json(nullptr); };
  return {{"A", {{"Hx", v(0)}, {"Hy", v(1)}, {"Mz", v(2)}}}, {"B", {{"Hx", v(3)}, {"Hy", v(4)}, {"Mz", v(5)}}}};
}

// --- plots --------------------------------------------------------------------

constexpr const char* kCoupledColor = "#1f4e9c";
constexpr const char* kUncoupledColor = "#e07b00";

PlotSeries series(std::string title, const std::vector<double>& x, const std::vector<double>& y, double scale,
                  const char* color, int dash = 1, double width = 1.5) {
  PlotSeries s;
  s.title = std::move(title);
  s.x = x;
  s.y.reserve(y.size());
  for (double v : y) s.y.push_back(scale * v);
  s.color = color;
  s.dash = dash;
  s.width = width;
  return s;
}

const char* kNote =
    "Ground: u_g = 10 mm exp(-2t) sin(4 pi t) along +X (east).  A (west, symmetric 15 x 22.5 m, 16 columns 30/30) and "
    "B (east, asymmetric 25.5 x 51 m, 21 columns 40/60)\nshare the facade x = 0; contact pairs at its ends: pair 1 "
    "at y = 14.25 m (south), pair 2 at y = 36.75 m (north).  Rz > 0: counter-clockwise seen from above.";

// Six panels: quantities q0..q2 (rows) of buildings A and B (columns), coupled vs uncoupled.
Figure responseFigure(const std::string& title, const HistoryRecorder& c, const HistoryRecorder& u,
                      const std::array<const char*, 3>& names, const std::array<const char*, 3>& labels,
                      const std::array<double, 3>& scales) {
  Figure f;
  f.title = title;
  f.rows = 3, f.cols = 2;
  f.width = 1500, f.height = 1100;
  f.note = kNote;
  for (int q = 0; q < 3; ++q)
    for (const char* b : {"A", "B"}) {
      PlotPanel p;
      p.title = fmt::format("building {}: {}", b, labels[q]);
      p.xlabel = "time t [s]";
      p.ylabel = labels[q];
      p.zero_line = true;
      const std::string col = std::string(names[q]) + b;
      p.series.push_back(series("uncoupled U1", u.times(), u.column(col), scales[q], kUncoupledColor, 1, 2.5));
      p.series.push_back(series("coupled C-H-0", c.times(), c.column(col), scales[q], kCoupledColor, 1, 1.3));
      f.panels.push_back(p);
    }
  return f;
}

// pairs: the names of the two pairs (their history columns, lib/scene/scene_runner.hpp pairColumnName).
Figure pairForceFigure(const HistoryRecorder& h, const std::vector<std::string>& pairs, double friction) {
  Figure f;
  f.title = "Contact forces at the two pairs of the common facade, main case C-H-0 (gap 0, holonomic crushing law, "
            "Coulomb friction f = " + fmt::format("{:g}", friction) + ")";
  f.rows = 2, f.cols = 2;
  f.width = 1500, f.height = 900;
  f.note = "N: normal (compressive) force on B along +X; T: friction force on B along +Y; "
           "dashed: Coulomb limit +-f N (stick inside, slip on it).";
  const char* where[] = {"pair 1 (south, y = 14.25 m)", "pair 2 (north, y = 36.75 m)"};
  for (int k = 1; k <= 2; ++k) {
    PlotPanel p{fmt::format("{}: normal force", where[k - 1]), "time t [s]", "N [kN]", {}, {}, true, "top right",
                {}, {}, {}, {}};
    const std::string n = pairColumnName("N", pairs.at(k - 1));
    p.series.push_back(series(n, h.times(), h.column(n), 1.0, "#b2182b"));
    f.panels.push_back(p);
  }
  for (int k = 1; k <= 2; ++k) {
    PlotPanel p{fmt::format("{}: tangential (friction) force", where[k - 1]), "time t [s]", "T [kN]", {}, {}, true,
                "top right", {}, {}, {}, {}};
    const auto N = h.column(pairColumnName("N", pairs.at(k - 1)));
    const std::string t = pairColumnName("T", pairs.at(k - 1));
    p.series.push_back(series("+f N", h.times(), N, friction, "#888888", 2, 1.0));
    p.series.push_back(series("-f N", h.times(), N, -friction, "#888888", 2, 1.0));
    p.series.push_back(series(t, h.times(), h.column(t), 1.0, "#2166ac"));
    f.panels.push_back(p);
  }
  return f;
}

Figure loopFigure(const HistoryRecorder& h, const std::vector<std::string>& pairs, const materials::NormalLaw& law,
                  double dt) {
  Figure f;
  f.title = "Normal force against penetration at each pair, main case C-H-0: the crushing/fracture law (grey) and "
            "the path each pair actually took (red)";
  f.rows = 2, f.cols = 2;
  f.width = 1500, f.height = 1100;
  f.note = fmt::format(
      "Penetration d = approach - gap (gap 0 here; d < 0: open).  Law: elastic up to the crushing force, softening "
      "to zero at fracture; beyond it the corners carry nothing\nand the slab edges overlap (holonomic variant: the "
      "force comes back if d returns below the fracture penetration).  Points: every step (dt = {:g} ms).",
      dt * 1e3);
  double dmax = 0.0;
  for (int k = 1; k <= 2; ++k)
    for (double d : h.column(pairColumnName("pen", pairs.at(k - 1)))) dmax = std::max(dmax, d);
  // Where the law's force ends (fracture), sampled up to 1 m.
  double d_end = 0.0, n_max = 0.0;
  for (int i = 1; i <= 100000; ++i) n_max = std::max(n_max, law.force(1e-5 * i));
  for (int i = 1; i <= 100000; ++i)
    if (law.force(1e-5 * i) > 1e-6 * n_max) d_end = 1e-5 * i;  // above round-off of the summed slopes
  if (d_end == 0.0) d_end = 0.003;
  const char* where[] = {"pair 1 (south, y = 14.25 m)", "pair 2 (north, y = 36.75 m)"};
  for (int zoom = 0; zoom < 2; ++zoom) {
    const double xmax = 1e3 * (zoom ? 1.3 * d_end : std::max(1.1 * dmax, 1.3 * d_end));
    const double xmin = zoom ? -0.2 * xmax : -0.05 * xmax;
    PlotSeries backbone;
    backbone.title = "law N(d)";
    backbone.color = "#999999";
    backbone.width = 5.0;
    for (int i = 0; i <= 2000; ++i) {
      const double d = 1e-3 * (xmin + (xmax - xmin) * i / 2000.0);
      backbone.x.push_back(1e3 * d);
      backbone.y.push_back(law.force(d));
    }
    for (int k = 1; k <= 2; ++k) {
      PlotPanel p{fmt::format("{}{}", where[k - 1], zoom ? ": zoom on the law" : ": whole run"), "penetration d [mm]",
                  "normal force N [kN]", {backbone}, {}, true, "top right", xmin, xmax, -0.05 * n_max, 1.1 * n_max};
      PlotSeries path = series("C-H-0 path", h.column(pairColumnName("pen", pairs.at(k - 1))),
                               h.column(pairColumnName("N", pairs.at(k - 1))), 1.0, "#b2182b", 1, 1.0);
      for (double& x : path.x) x *= 1e3;
      path.style = "linespoints";
      path.point_size = 0.6;
      p.series.push_back(path);
      f.panels.push_back(p);
    }
  }
  return f;
}

void Plot(GnuplotPlotter& plotter, const Figure& figure, const std::string& name, AtomicOutput* output,
          std::vector<std::string>* written) {
  if (auto png = plotter.Render(figure)) {
    output->Add(name, std::move(*png));
    written->push_back(name);
  }
}

ExampleOptions parseArgs(const Args& args, std::ostream& out, bool* help) {
  ExampleOptions o;
  *help = false;
  if (args.empty()) throw InputError(kCommandLine, "example", "", "an example name: liolios");
  if (args[0] == "--help" || args[0] == "-h") {
    PrintExampleHelp(out);
    *help = true;
    return o;
  }
  if (args[0] != "liolios") throw InputError(kCommandLine, "example", args[0], "an example name: liolios");
  for (Arguments cursor(args, 1); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintExampleHelp(out);
      *help = true;
      return o;
    } else if (a == "--out") {
      o.out = cursor.Value();
      if (o.out.empty()) throw InputError(kCommandLine, a, "", "an output folder");
    } else if (a == "--integrator") {
      o.settings.integrator = parseChoice(a, cursor.Value(), integrators::integratorNames());
    } else if (a == "--dt") {
      o.settings.dt = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 0.01, .min_open = true}, "s");
    } else if (a == "--step-control") {
      o.settings.step_control =
          parseChoice(a, cursor.Value(), {"accept", "locate"}) == "locate" ? StepControl::kLocate : StepControl::kAccept;
    } else if (a == "--sweep-gap") {
      o.gaps = parseGapRange(cursor.Value(), kCommandLine, a);
    } else {
      throw InputError(kCommandLine, "argument", a, "--out, --integrator, --dt, --step-control, --sweep-gap or --help");
    }
  }
  if (o.out.empty()) throw InputError(kCommandLine, "--out", "", "an output folder (--out DIR)");
  return o;
}

}  // namespace

int RunExample(const Args& args, std::ostream& out, std::ostream& err) {
  bool help = false;
  const ExampleOptions opt = parseArgs(args, out, &help);
  if (help) return 0;
  AtomicOutput output(opt.out);  // checks the target now, before the long part
  const auto& settings = opt.settings;
  const std::vector<double> dts = {settings.dt, settings.dt / 2, settings.dt / 4};
  const std::string other = settings.integrator == "newmark" ? "houbolt" : "newmark";
  const auto& cases = models::lioliosCases();
  Progress progress(err, static_cast<int>(cases.size()) + 1 + 2 * 2 + 3 + static_cast<int>(!opt.gaps.empty()));

  // --- 1. every case of the spec's section 9 --------------------------------------
  std::map<std::string, SceneResult> results;
  std::vector<CaseRow> rows;
  for (const auto& c : cases) {
    progress.Step(c.id);
    const bool history = c.id == "U1" || c.id == "C-H-0";
    results.emplace(c.id, RunCase(c, settings, history, 0.002));
    const SceneResult& r = results.at(c.id);
    CaseRow row{c, table1RowOf(r), {}, {}};
    for (const auto& p : r.pairs) row.impacts.push_back(p.impacts), row.peak_normal.push_back(p.N.peak);
    rows.push_back(row);
  }
  // Step-size warnings of the cases at the chosen dt (lib/scene/step_size_check.hpp), each once.
  std::vector<std::string> warnings;
  for (const auto& c : cases)
    for (const auto& w : results.at(c.id).warnings)
      if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  for (const auto& w : warnings) log().warn("{}", w);
  const SceneResult& u0 = results.at("U0");
  const SceneResult& u1 = results.at("U1");
  const SceneResult& main = results.at("C-H-0");
  // The main case once more with every step recorded: the force-penetration path.
  progress.Step("C-H-0 (every step)");
  const SceneResult main_fine = RunCase(models::lioliosCaseById("C-H-0"), settings, true, 0.0);

  // --- 2. convergence: dt/2, dt/4; the second integrator ---------------------------
  std::map<std::string, std::vector<Table1Row>> conv;
  for (const char* id : {"U0", "C-H-0"}) {
    conv[id].push_back(table1RowOf(results.at(id)));
    for (std::size_t k = 1; k < dts.size(); ++k) {
      progress.Step(fmt::format("{} dt = {:g} ms", id, dts[k] * 1e3));
      models::LioliosSettings s = settings;
      s.dt = dts[k];
      conv[id].push_back(table1RowOf(RunCase(models::lioliosCaseById(id), s, false, 0.002)));
    }
  }
  std::vector<Table1Row> other_rows;
  for (double dt : dts) {
    progress.Step(fmt::format("C-H-0 {} dt = {:g} ms", other, dt * 1e3));
    models::LioliosSettings s = settings;
    s.dt = dt;
    s.integrator = other;
    other_rows.push_back(table1RowOf(RunCase(models::lioliosCaseById("C-H-0"), s, false, 0.002)));
  }

  // --- 3. gap study ------------------------------------------------------------------
  std::optional<GapSweepResult> sweep;
  const std::string reference = "U1 (each building alone, with P-Delta)";
  if (!opt.gaps.empty()) {
    progress.Step(fmt::format("gap study, {} gaps", opt.gaps.size()));
    Scene scene = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), settings);
    sweep = RunGapSweep(scene, opt.gaps);
  }

  // --- 4. the report -----------------------------------------------------------------
  const std::string step_control = settings.step_control == StepControl::kLocate ? "locate" : "accept";
  std::string text;
  text += fmt::format(
      "abut example liolios: two adjacent one-storey RC buildings, frictional pounding with crushing + P-Delta\n"
      "(Liolios et al.; scene: shared/scenes/liolios-two-buildings.md). Integrator {}, dt = {:g} ms, step control {}, "
      "0-5 s.\n",
      settings.integrator, settings.dt * 1e3, step_control);
  for (const char* b : {"A", "B"}) {
    const auto& s0 = u0.structure(b);
    const auto& s1 = u1.structure(b);
    text += fmt::format("Periods of {} alone [s]: {:.4f} {:.4f} {:.4f} (without P-Delta), {:.4f} {:.4f} {:.4f} (with)\n",
                        b, s0.periods(0), s0.periods(1), s0.periods(2), s1.periods(0), s1.periods(1), s1.periods(2));
  }
  text += "\nTable 1: peak base shears Hx, Hy and base torque Mz about each building's own mass centre\n"
          "(peaks of |.| over 0-5 s). Uncoupled: U0 (no contact, no P-Delta). Coupled: C-H-0 (two pairs, gap 0,\n"
          "holonomic crushing law, Coulomb friction f = 0.4, P-Delta).\n\n";
  text += formatTable1(models::kPaperUncoupled, table1RowOf(u0), models::kPaperCoupled, table1RowOf(main));
  text += "(The paper's coupled row depends on its unknown contact layout and parameters: not expected to match.)\n";
  text += "\nAll cases (spec section 9):\n" + formatCaseTable(rows);
  text += fmt::format("\nConvergence ({}): peaks at dt, dt/2, dt/4 and the change per halving (% of the dt/4 value)\n",
                      settings.integrator);
  text += formatConvergence("U0", dts, conv["U0"]);
  text += formatConvergence("C-H-0", dts, conv["C-H-0"]);
  text += fmt::format("\nC-H-0 with {} against {} at the same steps:\n", other, settings.integrator);
  text += formatIntegratorComparison(settings.integrator, other, dts, conv["C-H-0"], other_rows);
  if (sweep) text += "\nGap study (coupled holonomic case C-H-g for each gap g):\n" + formatGapSweep(*sweep, reference);
  out << text;

  // --- 5. files: kept in memory, written all at once (lib/io/atomic_output.hpp) -------
  nlohmann::json summary;
  summary["integrator"] = settings.integrator;
  summary["dt"] = settings.dt;
  summary["step_control"] = step_control;
  summary["duration"] = settings.duration;
  summary["units"] = {{"Hx", "kN"}, {"Hy", "kN"}, {"Mz", "kNm"}, {"dt", "s"}, {"gap", "m"}, {"N", "kN"}};
  summary["warnings"] = warnings;
  summary["cases"] = nlohmann::json::object();
  nlohmann::json pairs = nlohmann::json::object();
  for (const auto& row : rows) {
    summary["cases"][row.c.id] = rowJson(row.peaks);
    const SceneResult& r = results.at(row.c.id);
    if (r.pairs.empty()) continue;
    pairs[row.c.id] = nlohmann::json::array();
    for (const auto& p : r.pairs)
      pairs[row.c.id].push_back({{"name", p.name},
                                 {"N_peak", p.N.peak},
                                 {"N_peak_time", p.N.time},
                                 {"T_peak", p.T.peak},
                                 {"penetration_max", p.penetration.max},
                                 {"impacts", p.impacts},
                                 {"contact_time", p.contact_time}});
  }
  summary["pairs"] = pairs;
  summary["paper"] = {{"uncoupled", rowJson(models::kPaperUncoupled)}, {"coupled", rowJson(models::kPaperCoupled)}};
  summary["influence"] = {{"paper", coefficientsJson(influenceOf(models::kPaperCoupled, models::kPaperUncoupled))},
                          {"abut", coefficientsJson(influenceOf(table1RowOf(main), table1RowOf(u0)))},
                          {"uncoupled_case", "U0"},
                          {"coupled_case", "C-H-0"}};
  nlohmann::json conv_json;
  conv_json["dt"] = dts;
  for (const char* id : {"U0", "C-H-0"}) {
    conv_json[settings.integrator][id] = nlohmann::json::array();
    for (const auto& r : conv[id]) conv_json[settings.integrator][id].push_back(rowJson(r));
  }
  conv_json[other]["C-H-0"] = nlohmann::json::array();
  for (const auto& r : other_rows) conv_json[other]["C-H-0"].push_back(rowJson(r));
  summary["convergence"] = conv_json;
  if (sweep) summary["gap_sweep"] = gapSweepJson(*sweep, reference);
  output.Add("summary.json", summary.dump(2) + "\n");
  {
    std::ostringstream csv;
    main.history->WriteCsv(csv);
    output.Add("C-H-0.csv", csv.str());
  }
  output.Add("table1.txt", text);
  if (sweep) {
    std::ostringstream g;
    WriteGapSweepCsv(*sweep, g);
    output.Add("gap-sweep.csv", g.str());
  }

  GnuplotPlotter plotter(&err);
  std::vector<std::string> pngs;
  const HistoryRecorder& hc = *main.history;
  const HistoryRecorder& hu = *u1.history;
  Plot(plotter,
       responseFigure("Roof displacements at each building's mass centre (relative to the ground): coupled C-H-0 "
                      "(pounding + friction + P-Delta, gap 0)\nvs uncoupled U1 (each building alone, with P-Delta)",
                      hc, hu, {"Ux", "Uy", "Rz"}, {"Ux [mm]", "Uy [mm]", "Rz [mrad]"}, {1e3, 1e3, 1e3}),
       "roof-displacements.png", &output, &pngs);
  Plot(plotter,
       responseFigure("Base shears Hx, Hy and base torque Mz about each building's mass centre: coupled C-H-0 "
                      "(pounding + friction + P-Delta, gap 0)\nvs uncoupled U1 (each building alone, with P-Delta)",
                      hc, hu, {"Hx", "Hy", "Mz"}, {"Hx [kN]", "Hy [kN]", "Mz [kNm]"}, {1.0, 1.0, 1.0}),
       "base-forces.png", &output, &pngs);
  {
    Scene scene = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), settings);
    const auto& pair = scene.interfaces.at(0).pairs.at(0);
    const auto* coulomb = dynamic_cast<const materials::CoulombFriction*>(pair.tangential_law.get());
    std::vector<std::string> pair_names;
    for (const auto& p : main.pairs) pair_names.push_back(p.name);
    Plot(plotter, pairForceFigure(hc, pair_names, coulomb ? coulomb->options().f : 0.0), "pair-forces.png", &output,
         &pngs);
    Plot(plotter, loopFigure(*main_fine.history, pair_names, *pair.normal_law, settings.dt),
         "normal-force-penetration.png", &output, &pngs);
  }
  if (sweep)
    Plot(plotter, gapSweepFigure(*sweep, "Liolios two buildings, holonomic law", reference), "gap-sweep.png",
         &output, &pngs);
  // A rerun into the same folder replaces the earlier set as a whole: what it wrote
  // and this run does not (no --sweep-gap now, no gnuplot now) goes with it.
  output.Commit();

  out << "\nWrote " << opt.out.string() << "/: summary.json, C-H-0.csv, table1.txt"
      << (sweep ? ", gap-sweep.csv" : "");
  for (const auto& p : pngs) out << ", " << p;
  out << "\n";
  return 0;
}

}  // namespace abut::cli
