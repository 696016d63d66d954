// abut_bench: speed against accuracy, law knobs, per-step cost and city-block
// scaling (issue 6). Results: docs/benchmarks.md.
//
//   abut_bench [--json] [--quick] [--only=osc,paper,knobs,scaling] [--plot-dir=DIR]
//
// Sections (each prints a table; --json prints one JSON document instead):
//  (a) two oscillators, variant D (../shared/scenes/two-oscillators.md): error of
//      the peak contact force and of peak |uA|, |uB| against the event-driven exact
//      solution (lib/studies/exact_pounding_solver.hpp), CPU time per run and per step, for
//      integrator x dt x step control;
//  (b) the paper scene C-H-0 (apps/models/liolios_two_buildings): errors of the six
//      Table-1 peaks and of the peak pair force against a converged reference
//      (Newmark, event location, dt_ref; its change from 2 dt_ref is printed);
//  (c) law knobs: Hertz segments N, friction polygon directions n_d (3D pair), PGS
//      tolerance;
//  (d) the Pareto front and the cheapest setting for 1 %, 0.1 %, 0.01 %;
//  (e) the oscillators against OpenSees 3.8 (../shared/peers): per step, and the
//      cheapest step that keeps 0.1 % at every finer step too (OpenSees: 8750 steps, 45 ms);
//  (f) per-step time of the paper scene (target < 1 us/step);
//  scaling: city blocks of N buildings x S storeys (apps/models/city_block.hpp), time per
//      step and memory against N and S with the fitted exponents.
// Timing: steady clock around TransientAnalysis::Run() (the stepping loop alone,
// as the OpenSees figure is the analysis alone); short runs are repeated and the
// minimum is kept.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <ctime>
#include <fmt/format.h>
#include <fstream>
#include <malloc.h>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli/arguments.hpp"
#include "apps/models/city_block.hpp"
#include "apps/models/liolios_two_buildings.hpp"
#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace {

using namespace abut;
using models::buildCityBlock;
using models::CityBlockSpec;
using models::CityBlockStatistics;
using models::cityBlockStatisticsOf;
using json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
double paperGroundAcc(double t) {
  return 0.01 * std::exp(-2 * t) * ((4 - 16 * kPi * kPi) * std::sin(4 * kPi * t) - 16 * kPi * std::cos(4 * kPi * t));
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of the calling thread [s]: unlike the wall clock it does not count the
// time the shared machine gives to other processes (used by the scaling section).
double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string controlName(StepControl c) { return c == StepControl::kLocate ? "locate" : "accept"; }

double relErr(double value, double ref) { return std::abs(value - ref) / std::max(std::abs(ref), 1e-300); }

// Repeats `run` (which returns the seconds of the part to time) until `budget`
// seconds are spent or 7 repetitions, and returns the minimum.
double MinTime(const std::function<double()>& run, double budget) {
  double best = run(), spent = best;
  for (int k = 1; k < 7 && spent < budget; ++k) {
    const double t = run();
    best = std::min(best, t);
    spent += t;
  }
  return best;
}

// ---------------------------------------------------------------------------
// The two oscillators (variant D), built directly as a 2-DOF system.
struct Oscillators {
  Matrix Md = Matrix::Zero(2, 2), Cd = Matrix::Zero(2, 2), Kd = Matrix::Zero(2, 2);
  SparseMatrix M, C, K;
  Vector bN = Vector::Zero(2);
  double gap = 0.005, kc = 1e6;
  Oscillators() {
    Md.diagonal() << 100.0, 300.0;
    Kd.diagonal() << 40000.0, 60000.0;
    Cd.diagonal() << 2.0 * 100.0, std::sqrt(2.0) * 300.0;  // alpha_M m, 5 % of each omega
    M = Md.sparseView(), C = Cd.sparseView(), K = Kd.sparseView();
    bN << 1.0, -1.0;
  }
};

// Peaks of |u_0|, |u_1|, the first interface force and its tangential part (every
// committed step; between the samples by EnvelopeRecorder's parabola, as `abut run`).
class PeakRecorder final : public Recorder {
 public:
  PeakRecorder()
      : envelopes_({{"uA", "m", [](const StepSample& s) { return (*s.u)(0); }},
                    {"uB", "m", [](const StepSample& s) { return (*s.u)(s.u->size() > 3 ? 3 : 1); }},
                    {"N", "kN", [](const StepSample& s) { return s.r && s.r->size() > 0 ? std::max(0.0, (*s.r)(0)) : 0.0; }},
                    {"T", "kN",
                     [](const StepSample& s) { return s.r && s.r->size() >= 3 ? std::hypot((*s.r)(1), (*s.r)(2)) : 0.0; }}}) {}
  void Record(const StepSample& s) override { envelopes_.Record(s); }
  double uA() const { return envelopes_["uA"].peak; }
  double uB() const { return envelopes_["uB"].peak; }
  double N() const { return envelopes_["N"].peak; }
  double T() const { return envelopes_["T"].peak; }

 private:
  EnvelopeRecorder envelopes_;  // the peaks interpolated between the samples, as `abut run` reports them
};

struct RunStats {
  double uA = 0, uB = 0, N = 0, T = 0;
  double cpu = 0;  // [s] the stepping loop
  TransientStatistics stats;
};

// control kAdaptive: dt is dt_max, `tolerance` the adaptive tolerance.
RunStats RunOscillators(const Oscillators& o, const materials::NormalLaw& law, const std::string& integrator,
                        double dt, StepControl control, double duration = 5.0, double tolerance = 1e-3) {
  contact::Interface iface("AB", 2);
  iface.AddPair("p", o.bN, o.gap, law.clone());
  static const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, Vector::Ones(2)}}, B, &coupling,
                             *integ, {.dt = dt, .duration = duration, .step_control = control, .tolerance = tolerance});
  PeakRecorder peaks;
  RunStats out;
  const double t0 = now();
  out.stats = analysis.Run(peaks);
  out.cpu = now() - t0;
  out.uA = peaks.uA(), out.uB = peaks.uB(), out.N = peaks.N();
  return out;
}

RunStats TimedOscillators(const Oscillators& o, const materials::NormalLaw& law, const std::string& integrator,
                          double dt, StepControl control, double budget) {
  RunStats best;
  best.cpu = MinTime(
      [&] {
        best = RunOscillators(o, law, integrator, dt, control);
        return best.cpu;
      },
      budget);
  return best;
}

// ---------------------------------------------------------------------------
// A 3D frictional pair: two 3-DOF point masses (x normal, y and z tangents),
// ground motion along (1, 0.6, 0.3), gap 0: the friction disc is a polygon of n_d
// directions.
struct FrictionPair3D {
  SparseMatrix M, C, K;
  Vector bN = Vector::Zero(6), iota = Vector::Zero(6);
  Matrix bT = Matrix::Zero(6, 2);
  FrictionPair3D() {
    Vector m(6), k(6);
    m << 100, 100, 100, 300, 300, 300;
    k << 40000, 30000, 50000, 60000, 80000, 20000;
    Matrix Md = m.asDiagonal(), Kd = k.asDiagonal(), Cd = (1.5 * m).asDiagonal();
    M = Md.sparseView(), K = Kd.sparseView(), C = Cd.sparseView();
    bN << 1, 0, 0, -1, 0, 0;
    bT(1, 0) = 1, bT(4, 0) = -1, bT(2, 1) = 1, bT(5, 1) = -1;
    iota << 1, 0.6, 0.3, 1, 0.6, 0.3;
  }
};

RunStats RunFriction3D(int directions, const contact::LcpSolver& solver, double dt, double duration = 2.0) {
  const FrictionPair3D s;
  contact::Interface iface("AB", 6);
  materials::CoulombFriction::Options fo;
  fo.f = 0.4;
  fo.k_t = 1e6;
  fo.tangents = 2;
  fo.directions = directions;
  iface.AddPair("p", s.bN, s.bT, 0.0, std::make_unique<materials::LinearElasticLaw>(1e6),
                std::make_unique<materials::CoulombFriction>(fo));
  ContactCoupling coupling(iface, solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator("newmark");
  const integrators::SecondOrderSystem sys{&s.M, &s.C, &s.K};
  TransientAnalysis analysis(sys, {{0, 3, "A"}, {3, 3, "B"}}, {{paperGroundAcc, s.iota}}, B, &coupling, *integ,
                             {.dt = dt, .duration = duration, .step_control = StepControl::kAccept});
  PeakRecorder peaks;
  RunStats out;
  const double t0 = now();
  out.stats = analysis.Run(peaks);
  out.cpu = now() - t0;
  out.uA = peaks.uA(), out.uB = peaks.uB(), out.N = peaks.N(), out.T = peaks.T();
  return out;
}

// ---------------------------------------------------------------------------
// The paper scene C-H-0.
struct PaperPeaks {
  std::array<double, 6> table1{};  // HxA HyA MzA HxB HyB MzB
  double pair_force = 0;          // max over the pairs of the peak normal force
  double cpu = 0;
  TransientStatistics stats;
};
const char* kTable1Names[] = {"HxA", "HyA", "MzA", "HxB", "HyB", "MzB"};

// control kAdaptive: dt is dt_max, `tolerance` the adaptive tolerance.
PaperPeaks RunPaper(const std::string& integrator, double dt, StepControl control, double budget,
                    const std::string& lcp = "lemke", double tolerance = 1e-3) {
  models::LioliosSettings settings;
  settings.integrator = integrator;
  settings.dt = dt;
  settings.step_control = control;
  settings.lcp_solver = lcp;
  Scene scene = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), settings);
  scene.output.record_history = false;
  scene.analysis.transient.tolerance = tolerance;
  const PreparedScene prepared(scene);
  PaperPeaks out;
  out.cpu = MinTime(
      [&] {
        const SceneResult r = prepared.Run(true);
        const auto& A = r.structure("A");
        const auto& B = r.structure("B");
        out.table1 = {A.Hx.peak, A.Hy.peak, A.Mz.peak, B.Hx.peak, B.Hy.peak, B.Mz.peak};
        out.pair_force = 0;
        for (const auto& p : r.pairs) out.pair_force = std::max(out.pair_force, p.N.peak);
        out.stats = r.stats;
        return r.cpu_seconds;
      },
      budget);
  return out;
}

// ---------------------------------------------------------------------------
struct GridPoint {
  std::string integrator, control;
  double dt = 0, cpu = 0, us_per_step = 0, err = 0;  // err: max relative error over the peaks
  std::map<std::string, double> errors;
  long steps = 0, substeps = 0, trial_steps = 0;
  int factorizations = 0;
  json toJson() const {
    json j = {{"integrator", integrator}, {"control", control}, {"dt", dt}, {"cpu_s", cpu},
              {"us_per_step", us_per_step}, {"max_rel_error", err}, {"steps", steps}, {"substeps", substeps},
              {"trial_steps", trial_steps}, {"factorizations", factorizations}};
    for (const auto& [k, v] : errors) j["rel_error"][k] = v;
    return j;
  }
  std::string label() const { return fmt::format("{} {} dt={:g}", integrator, control, dt); }
};

// The Pareto front (no other point is both cheaper and more accurate), by CPU time.
std::vector<GridPoint> paretoFront(std::vector<GridPoint> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.cpu < b.cpu; });
  std::vector<GridPoint> front;
  double best = INFINITY;
  for (const auto& p : pts)
    if (p.err < best) {
      front.push_back(p);
      best = p.err;
    }
  return front;
}

json Recommend(const std::vector<GridPoint>& pts, std::ostream& os) {
  json out = json::array();
  for (double target : {1e-2, 1e-3, 1e-4}) {
    const GridPoint* best = nullptr;
    for (const auto& p : pts)
      if (p.err <= target && (!best || p.cpu < best->cpu)) best = &p;
    if (best) {
      os << fmt::format("  {:>7}: {:<36} err {:.2e}  cpu {:.4f} s\n", fmt::format("{:g} %", target * 100),
                        best->label(), best->err, best->cpu);
      out.push_back({{"target", target}, {"setting", best->toJson()}});
    } else {
      os << fmt::format("  {:>7}: not reached on this grid\n", fmt::format("{:g} %", target * 100));
      out.push_back({{"target", target}, {"setting", nullptr}});
    }
  }
  return out;
}

void PrintGrid(const std::vector<GridPoint>& pts, const std::vector<std::string>& cols, std::ostream& os) {
  os << fmt::format("  {:<18} {:<6} {:>9} {:>8} {:>6} {:>9} {:>10}", "integrator", "ctrl", "dt [s]", "steps", "fact",
                    "cpu [s]", "us/step");
  for (const auto& c : cols) os << fmt::format(" {:>9}", c);
  os << fmt::format(" {:>9}\n", "max");
  for (const auto& p : pts) {
    os << fmt::format("  {:<18} {:<6} {:>9.3g} {:>8} {:>6} {:>9.4f} {:>10.3f}", p.integrator, p.control, p.dt,
                      p.steps, p.factorizations, p.cpu, p.us_per_step);
    for (const auto& c : cols) os << fmt::format(" {:>9.2e}", p.errors.at(c));
    os << fmt::format(" {:>9.2e}\n", p.err);
  }
}

// Error against CPU time, log-log, one curve per integrator x control, through
// the library's plotter (lib/io/gnuplot.hpp) into `png` (its folder is created).
void Plot(const std::vector<GridPoint>& pts, const std::string& title, const std::string& png) {
  std::map<std::string, std::vector<const GridPoint*>> curves;
  for (const auto& p : pts) curves[p.integrator + " " + p.control].push_back(&p);
  PlotPanel panel;
  panel.title = title;
  panel.xlabel = "CPU time per run [s]";
  panel.ylabel = "max relative error of the peaks";
  panel.key = "outside right";
  panel.log_x = panel.log_y = true;
  int index = 0;
  for (auto& [name, list] : curves) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->cpu < b->cpu; });
    PlotSeries series;
    series.title = name;
    series.style = "linespoints";
    series.width = 2.0;
    series.point_type = 4 + index++;
    for (const auto* p : list) {
      series.x.push_back(p->cpu);
      series.y.push_back(std::max(p->err, 1e-12));
    }
    panel.series.push_back(std::move(series));
  }
  Figure figure;
  figure.width = 960;
  figure.height = 640;
  figure.panels.push_back(std::move(panel));
  std::filesystem::create_directories(std::filesystem::path(png).parent_path());
  GnuplotPlotter plotter(&std::cerr);
  if (plotter.Plot(figure, png) == PlotStatus::kWritten) std::cout << "plot: " << png << "\n";
}

// ---------------------------------------------------------------------------
struct Config {
  bool json = false, quick = false;
  std::set<std::string> only;
  std::string plot_dir = "out/bench";  // --plot-dir=docs refreshes the figures of docs/benchmarks.md
  std::string city;  // --city=N,S[,row_length]: one city-block loop (for callgrind, apps/bench/scaling_instructions.sh)
  bool want(const std::string& s) const { return only.empty() || only.count(s) > 0; }
};

std::vector<double> gridDts(bool quick) {
  if (quick) return {2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5};
  return {2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5};
}
// Every registered integrator but the conditionally stable linear-acceleration
// Newmark (unstable at the coarse end of the dt ladders below).
const std::vector<std::string> kIntegrators = [] {
  std::vector<std::string> names;
  for (const auto& n : integrators::integratorNames())
    if (n != "newmark-linear") names.push_back(n);
  return names;
}();

json SectionOscillators(const Config& cfg, std::ostream& os) {
  json out;
  const Oscillators o;
  const auto exact = ExactPoundingSolver::decayingSine(o.Md, o.Cd, o.Kd, Vector::Ones(2), {{o.bN, o.gap, o.kc}})
                         .Solve({});
  const materials::LinearElasticLaw law(o.kc);
  os << "\n(a) Two oscillators, variant D, 5 s: error against the exact event-driven solution\n";
  os << fmt::format("  exact: peak N {:.6f} kN at {:.6f} s, |uA| {:.6f} mm, |uB| {:.6f} mm, {} impacts\n",
                    exact.peak_force[0], exact.peak_force_time[0], 1e3 * exact.peak_abs_u(0),
                    1e3 * exact.peak_abs_u(1), exact.impacts[0]);
  out["exact"] = {{"peak_force_kN", exact.peak_force[0]}, {"peak_uA_m", exact.peak_abs_u(0)},
                  {"peak_uB_m", exact.peak_abs_u(1)}, {"impacts", exact.impacts[0]}};
  std::vector<GridPoint> pts;
  for (const auto& integ : kIntegrators)
    for (auto control : {StepControl::kAccept, StepControl::kLocate})
      for (double dt : gridDts(cfg.quick)) {
        const RunStats r = TimedOscillators(o, law, integ, dt, control, cfg.quick ? 0.02 : 0.1);
        GridPoint p;
        p.integrator = integ, p.control = controlName(control), p.dt = dt, p.cpu = r.cpu;
        p.us_per_step = 1e6 * r.cpu / double(r.stats.steps);
        p.errors["N"] = relErr(r.N, exact.peak_force[0]);
        p.errors["uA"] = relErr(r.uA, exact.peak_abs_u(0));
        p.errors["uB"] = relErr(r.uB, exact.peak_abs_u(1));
        p.err = std::max({p.errors["N"], p.errors["uA"], p.errors["uB"]});
        p.steps = r.stats.steps, p.substeps = r.stats.substeps, p.trial_steps = r.stats.trial_steps;
        p.factorizations = r.stats.factorizations;
        pts.push_back(p);
      }
  PrintGrid(pts, {"N", "uA", "uB"}, os);
  for (const auto& p : pts) out["grid"].push_back(p.toJson());

  os << "\n(d) Pareto front, two oscillators (max error of N, |uA|, |uB|):\n";
  for (const auto& p : paretoFront(pts))
    os << fmt::format("  {:<36} err {:.2e} cpu {:.5f} s\n", p.label(), p.err, p.cpu);
  out["pareto"] = json::array();
  for (const auto& p : paretoFront(pts)) out["pareto"].push_back(p.toJson());
  os << " cheapest setting for a target error:\n";
  out["recommendation"] = Recommend(pts, os);

  // (e) against OpenSees 3.8: its figures as measured on this machine, interleaved run
  // by run with abut (../shared/peers/opensees-two-oscillators.md, fast machine state).
  // Accuracy per second, not per step, is the comparison that counts: OpenSees' cheapest
  // setting whose every finer step also keeps the peak contact force within 0.1 %.
  constexpr double kOpenSeesUsPerStep = 5.1;            // Newmark, dt 1 ms, with its 3 recorders
  constexpr double kOpenSeesRobustAnalysis = 0.045;     // [s] Newmark, 8750 steps (dt 0.571 ms)
  constexpr double kOpenSeesRobustProcess = 0.119;      // [s] the same, whole process
  constexpr double kOpenSeesRecorderShare = 0.40;       // of its analysis time: abut's loop here records no history
  os << fmt::format("\n(e) Two oscillators against OpenSees 3.8 ({} us/step; 0.1 % on the peak force robustly: "
                    "{:.0f} ms analysis, {:.0f} ms process)\n",
                    kOpenSeesUsPerStep, 1e3 * kOpenSeesRobustAnalysis, 1e3 * kOpenSeesRobustProcess);
  for (const auto& p : pts)
    if (p.control == "accept" && (p.dt == 1e-3 || p.dt == 1e-4)) {
      os << fmt::format("  {:<18} dt {:g}: {:.3f} us/step (1/{:.0f} of OpenSees' {})\n", p.integrator, p.dt,
                        p.us_per_step, kOpenSeesUsPerStep / p.us_per_step, kOpenSeesUsPerStep);
      out["per_step"].push_back({{"integrator", p.integrator}, {"dt", p.dt}, {"us_per_step", p.us_per_step},
                                 {"speedup_vs_opensees", kOpenSeesUsPerStep / p.us_per_step}});
    }
  // The robust cheapest step: dt = 5 s / n on n = 2500, 2750, ..., 20000 (the peers' grid),
  // the coarsest n whose every finer n also passes (a single coarse point may pass by luck,
  // where a grid point falls on the peak). Against the force alone (OpenSees' criterion)
  // and against the force and both peak displacements (issue 16's).
  const RunStats fixed_8750 = TimedOscillators(o, law, "newmark", 5.0 / 8750, StepControl::kAccept, 0.1);
  os << fmt::format("  abut newmark accept at OpenSees' 8750 steps: {:.2f} ms analysis\n", 1e3 * fixed_8750.cpu);
  out["newmark_8750_cpu"] = fixed_8750.cpu;
  const std::vector<std::pair<std::string, StepControl>> settings = {
      {"newmark", StepControl::kAccept}, {"newmark", StepControl::kLocate}, {"houbolt", StepControl::kLocate}};
  for (const bool all_three : {false, true})
    for (const auto& [integ, control] : settings) {
      int robust = 0;  // the coarsest passing n with every finer n passing
      for (int n = 20000; n >= 2500; n -= 250) {
        const RunStats r = RunOscillators(o, law, integ, 5.0 / n, control);
        double e = relErr(r.N, exact.peak_force[0]);
        if (all_three) e = std::max({e, relErr(r.uA, exact.peak_abs_u(0)), relErr(r.uB, exact.peak_abs_u(1))});
        if (e > 1e-3) break;
        robust = n;
      }
      const std::string label = fmt::format("{} {}", integ, controlName(control));
      const char* criterion = all_three ? "force and displacements" : "force";
      if (robust == 0) {
        os << fmt::format("  0.1 % ({}), {:<16}: not reached at 20000 steps\n", criterion, label);
        continue;
      }
      const RunStats t = TimedOscillators(o, law, integ, 5.0 / robust, control, 0.1);
      const double opensees_quiet = (1.0 - kOpenSeesRecorderShare) * kOpenSeesRobustAnalysis;
      os << fmt::format("  0.1 % ({}), {:<16}: {} steps (dt {:.3f} ms) {:.2f} ms analysis = 1/{:.1f} of OpenSees' "
                        "{:.0f} ms (1/{:.1f} of its ~{:.0f} ms without recorders), {:.2f}x abut's 8750 fixed Newmark "
                        "steps\n",
                        criterion, label, robust, 5e3 / robust, 1e3 * t.cpu, kOpenSeesRobustAnalysis / t.cpu,
                        1e3 * kOpenSeesRobustAnalysis, opensees_quiet / t.cpu, 1e3 * opensees_quiet,
                        t.cpu / fixed_8750.cpu);
      out["robust_0.1pct"][all_three ? "force_and_displacements" : "force"][label] = {
          {"steps", robust}, {"cpu", t.cpu}, {"opensees_ratio", kOpenSeesRobustAnalysis / t.cpu},
          {"opensees_without_recorders_ratio", opensees_quiet / t.cpu},
          {"ratio_to_newmark_8750", t.cpu / fixed_8750.cpu}};
    }
  // Adaptive steps (issue 16): the largest tolerance TOL = 0.32 / 2^k, k = 0 .. 15, whose every
  // smaller one keeps the force and both displacements within 0.1 % (the robust
  // criterion above), dt_max 5 ms, timed beside the fixed 8750-step Newmark run; Newmark
  // (Zienkiewicz-Xie estimate) and Houbolt (Milne's device on its cubic).
  for (const char* integ : {"newmark", "houbolt"}) {
    double robust_tol = 0.0;
    for (int k = 15; k >= 0; --k) {
      const double tol = std::ldexp(0.32, -k);
      const RunStats r = RunOscillators(o, law, integ, 0.005, StepControl::kAdaptive, 5.0, tol);
      const double e = std::max({relErr(r.N, exact.peak_force[0]), relErr(r.uA, exact.peak_abs_u(0)),
                                 relErr(r.uB, exact.peak_abs_u(1))});
      if (e > 1e-3) break;
      robust_tol = tol;
    }
    if (robust_tol == 0.0) {
      os << fmt::format("  0.1 % (force and displacements), {} adaptive: not reached at tolerance 0.32 / 2^15\n",
                        integ);
    } else {
      RunStats t;
      t.cpu = MinTime(
          [&] {
            t = RunOscillators(o, law, integ, 0.005, StepControl::kAdaptive, 5.0, robust_tol);
            return t.cpu;
          },
          0.1);
      // The machine's state moves: the faster of the two timings of the fixed run in this process.
      RunStats fixed = TimedOscillators(o, law, "newmark", 5.0 / 8750, StepControl::kAccept, 0.1);
      fixed.cpu = std::min(fixed.cpu, fixed_8750.cpu);
      const double e = std::max({relErr(t.N, exact.peak_force[0]), relErr(t.uA, exact.peak_abs_u(0)),
                                 relErr(t.uB, exact.peak_abs_u(1))});
      const long taken = t.stats.steps + t.stats.substeps;
      os << fmt::format("  0.1 % (force and displacements), {} adaptive: tolerance {:.3g}, {} steps + {} rejected "
                        "(dt {:.3g} to {:.3g} ms, {} factorizations), max error {:.2e}: {:.2f} ms analysis = {:.2f}x "
                        "the fixed 8750-step Newmark run ({:.2f} ms, same run)\n",
                        integ, robust_tol, taken, t.stats.rejected_steps, 1e3 * t.stats.smallest_step,
                        1e3 * t.stats.largest_step, t.stats.factorizations, e, 1e3 * t.cpu, t.cpu / fixed.cpu,
                        1e3 * fixed.cpu);
      out["robust_0.1pct"]["force_and_displacements"][fmt::format("{} adaptive", integ)] = {
          {"tolerance", robust_tol}, {"steps", taken}, {"rejected", t.stats.rejected_steps}, {"cpu", t.cpu},
          {"max_error", e}, {"ratio_to_newmark_8750", t.cpu / fixed.cpu}};
    }
  }
  Plot(pts, "Two pounding oscillators (variant D): error vs CPU time",
       cfg.plot_dir + "/bench-two-oscillators.png");
  return out;
}

json SectionPaper(const Config& cfg, std::ostream& os) {
  json out;
  // Reference: Newmark with fixed steps at dt_ref, checked against 2 dt_ref (fixed
  // steps: the reference must not depend on the event location it is used to rate;
  // the located runs converge to it, see the grid).
  const double dt_ref = cfg.quick ? 5e-5 : 1.25e-5;
  const PaperPeaks ref = RunPaper("newmark", dt_ref, StepControl::kAccept, 0.0);
  const PaperPeaks ref2 = RunPaper("newmark", 2 * dt_ref, StepControl::kAccept, 0.0);
  os << fmt::format("\n(b) Paper scene C-H-0, 5 s: reference Newmark fixed steps dt = {:g} s ({} steps, {:.2f} s)\n",
                    dt_ref, ref.stats.steps, ref.cpu);
  double ref_change = 0;
  for (int i = 0; i < 6; ++i) {
    const double ch = relErr(ref2.table1[i], ref.table1[i]);
    ref_change = std::max(ref_change, ch);
    os << fmt::format("  {:<4} {:>12.4f}  (change from dt = {:g}: {:.1e})\n", kTable1Names[i], ref.table1[i],
                      2 * dt_ref, ch);
    out["reference"][kTable1Names[i]] = ref.table1[i];
    out["reference_change_from_2dt"][kTable1Names[i]] = ch;
  }
  const double ch_n = relErr(ref2.pair_force, ref.pair_force);
  ref_change = std::max(ref_change, ch_n);
  os << fmt::format("  N    {:>12.4f}  (change from dt = {:g}: {:.1e})\n", ref.pair_force, 2 * dt_ref, ch_n);
  out["reference"]["N"] = ref.pair_force;
  out["reference_change_from_2dt"]["N"] = ch_n;
  out["reference_dt"] = dt_ref;
  // For a second-order scheme the reference's own error is about change / 3.
  os << fmt::format("  estimated reference error (Richardson, change/3): {:.1e}\n", ref_change / 3);
  out["reference_error_estimate"] = ref_change / 3;

  std::vector<GridPoint> pts;
  for (const auto& integ : kIntegrators)
    for (auto control : {StepControl::kAccept, StepControl::kLocate})
      for (double dt : gridDts(cfg.quick)) {
        PaperPeaks r;
        try {
          r = RunPaper(integ, dt, control, cfg.quick ? 0.02 : 0.1);
        } catch (const std::exception& e) {
          os << fmt::format("  {:<18} {:<6} {:>9.3g} failed: {}\n", integ, controlName(control), dt, e.what());
          out["failed"].push_back({{"integrator", integ}, {"control", controlName(control)}, {"dt", dt},
                                   {"error", e.what()}});
          continue;
        }
        GridPoint p;
        p.integrator = integ, p.control = controlName(control), p.dt = dt, p.cpu = r.cpu;
        p.us_per_step = 1e6 * r.cpu / double(r.stats.steps);
        for (int i = 0; i < 6; ++i) p.errors[kTable1Names[i]] = relErr(r.table1[i], ref.table1[i]);
        p.errors["N"] = relErr(r.pair_force, ref.pair_force);
        p.err = 0;
        for (const auto& [k, v] : p.errors) p.err = std::max(p.err, v);
        p.steps = r.stats.steps, p.substeps = r.stats.substeps, p.trial_steps = r.stats.trial_steps;
        p.factorizations = r.stats.factorizations;
        pts.push_back(p);
      }
  PrintGrid(pts, {"HxA", "HyA", "MzA", "HxB", "HyB", "MzB", "N"}, os);
  for (const auto& p : pts) out["grid"].push_back(p.toJson());
  os << "\n(d) Pareto front, paper scene (max error of the six peaks and N):\n";
  out["pareto"] = json::array();
  for (const auto& p : paretoFront(pts)) {
    os << fmt::format("  {:<36} err {:.2e} cpu {:.5f} s\n", p.label(), p.err, p.cpu);
    out["pareto"].push_back(p.toJson());
  }
  os << " cheapest setting for a target error:\n";
  out["recommendation"] = Recommend(pts, os);
  os << "\n(f) Paper scene per step (target < 1 us/step):\n";
  for (const auto& p : pts)
    if (p.dt == 1e-3)
      os << fmt::format("  {:<18} {:<6} dt 1e-3: {:.3f} us/step\n", p.integrator, p.control, p.us_per_step);
  Plot(pts, "Paper scene C-H-0: error vs CPU time", cfg.plot_dir + "/bench-paper-scene.png");

  // Issue 16's goal: all six Table-1 peaks within 0.1 % of the reference in under
  // 5 ms of analysis. Adaptive Newmark at TOL = 0.32 / 2^k, dt_max 5 ms; "robust" is
  // the largest TOL whose every smaller TOL tried also passes (as in section (e)).
  os << "\n(g) Paper scene, adaptive Newmark (dt_max 5 ms; max error of the six peaks and N):\n";
  struct Adaptive {
    double tol, err, err6, cpu;
    PaperPeaks r;
  };
  std::vector<Adaptive> runs;
  for (int k = 0; k <= (cfg.quick ? 8 : 12); ++k) {
    const double tol = 0.32 / std::pow(2.0, k);
    Adaptive a{tol, 0, 0, 0, {}};
    try {
      a.r = RunPaper("newmark", 5e-3, StepControl::kAdaptive, cfg.quick ? 0.02 : 0.1, "lemke", tol);
    } catch (const std::exception& e) {
      os << fmt::format("  tol {:<9.3g} failed: {}\n", tol, e.what());
      continue;
    }
    for (int i = 0; i < 6; ++i) a.err6 = std::max(a.err6, relErr(a.r.table1[i], ref.table1[i]));
    a.err = std::max(a.err6, relErr(a.r.pair_force, ref.pair_force));
    a.cpu = a.r.cpu;
    os << fmt::format("  tol {:<9.3g} steps {:>6} + {:>3} rejected  max err {:.2e} (six peaks {:.2e})  {:.2f} ms\n",
                      tol, a.r.stats.steps + a.r.stats.substeps, a.r.stats.rejected_steps, a.err, a.err6,
                      1e3 * a.cpu);
    out["adaptive"].push_back({{"tolerance", tol}, {"max_rel_error", a.err}, {"max_rel_error_table1", a.err6},
                               {"cpu_s", a.cpu}, {"steps", a.r.stats.steps + a.r.stats.substeps},
                               {"rejected", a.r.stats.rejected_steps}});
    runs.push_back(a);
  }
  std::size_t robust = runs.size();
  for (std::size_t i = runs.size(); i-- > 0;) {
    if (runs[i].err6 > 1e-3) break;
    robust = i;
  }
  if (robust < runs.size())
    os << fmt::format("  0.1 % on the six peaks, robustly: tol {:.3g}, {:.2f} ms analysis (goal < 5 ms)\n",
                      runs[robust].tol, 1e3 * runs[robust].cpu);
  else
    os << "  0.1 % on the six peaks: not reached robustly on this grid\n";
  return out;
}

json SectionKnobs(const Config& cfg, std::ostream& os) {
  json out;
  const Oscillators o;
  // Hertz: k_h chosen so that the secant stiffness at d = 1 mm is the variant's k_c.
  const double kh = o.kc / std::sqrt(1e-3), d_max = 2e-3;
  const double dt = 1e-4;
  const auto hertz = [&](int n) { return materials::HertzLaw(kh, d_max, {.segments = n}); };
  // Every segment is a kink, i.e. one LCP variable and one event function: fixed
  // steps (event location would split the step at every kink), reference N = 256.
  const RunStats ref = RunOscillators(o, hertz(256), "newmark", dt, StepControl::kAccept);
  os << fmt::format("\n(c) Law knobs\n  Hertz, N segments (k_h = {:.3g} kN/m^1.5, d_max = {:g} m; Newmark fixed dt = "
                    "{:g}; reference N = 256: peak force {:.4f} kN)\n",
                    kh, d_max, dt, ref.N);
  os << fmt::format("  {:>6} {:>12} {:>10} {:>10} {:>10}\n", "N", "peak N [kN]", "err N", "err uA", "us/step");
  for (int n : {1, 2, 4, 8, 16, 32, 64}) {
    const RunStats r = RunOscillators(o, hertz(n), "newmark", dt, StepControl::kAccept);
    const double eN = relErr(r.N, ref.N), eA = relErr(r.uA, ref.uA);
    os << fmt::format("  {:>6} {:>12.4f} {:>10.2e} {:>10.2e} {:>10.3f}\n", n, r.N, eN, eA,
                      1e6 * r.cpu / double(r.stats.steps));
    out["hertz"].push_back({{"segments", n}, {"peak_force", r.N}, {"err_N", eN}, {"err_uA", eA},
                            {"us_per_step", 1e6 * r.cpu / double(r.stats.steps)}});
  }

  // Friction polygon directions on a 3D pair.
  const auto lemke = contact::makeLcpSolver("lemke");
  const double dtf = cfg.quick ? 5e-4 : 2e-4;
  const RunStats fref = RunFriction3D(720, *lemke, dtf);
  os << fmt::format("  Friction polygon, n_d directions (3D pair, f = 0.4, Newmark dt = {:g}, 2 s; reference n_d = "
                    "720: peak |T| {:.4f} kN, peak N {:.4f} kN)\n",
                    dtf, fref.T, fref.N);
  os << fmt::format("  {:>6} {:>12} {:>10} {:>10} {:>10} {:>10}\n", "n_d", "peak |T|", "err |T|", "err N", "err uA",
                    "us/step");
  for (int nd : {3, 4, 6, 8, 16, 32, 64}) {
    const RunStats r = RunFriction3D(nd, *lemke, dtf);
    const double eT = relErr(r.T, fref.T), eN = relErr(r.N, fref.N), eA = relErr(r.uA, fref.uA);
    os << fmt::format("  {:>6} {:>12.4f} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.3f}\n", nd, r.T, eT, eN, eA,
                      1e6 * r.cpu / double(r.stats.steps));
    out["friction_directions"].push_back({{"directions", nd}, {"peak_T", r.T}, {"err_T", eT}, {"err_N", eN},
                                          {"err_uA", eA}, {"us_per_step", 1e6 * r.cpu / double(r.stats.steps)}});
  }

  // PGS tolerance on the same 3D pair (n_d = 8) against Lemke.
  const RunStats pref = RunFriction3D(8, *lemke, dtf);
  os << fmt::format("  PGS tolerance (3D pair, n_d = 8, against Lemke: {:.3f} us/step)\n",
                    1e6 * pref.cpu / double(pref.stats.steps));
  os << fmt::format("  {:>8} {:>10} {:>10} {:>12} {:>10}\n", "tol", "err |T|", "err N", "sweeps/LCP", "us/step");
  for (double tol : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    const contact::ProjectedGaussSeidelSolver pgs({.relaxation = 1.0, .tolerance = tol, .max_sweeps = 100000});
    try {
      const RunStats r = RunFriction3D(8, pgs, dtf);
      const double eT = relErr(r.T, pref.T), eN = relErr(r.N, pref.N);
      const double sweeps = r.stats.lcp_solves ? double(r.stats.lcp_iterations) / double(r.stats.lcp_solves) : 0.0;
      os << fmt::format("  {:>8.0e} {:>10.2e} {:>10.2e} {:>12.1f} {:>10.3f}\n", tol, eT, eN, sweeps,
                        1e6 * r.cpu / double(r.stats.steps));
      out["pgs_tolerance"].push_back({{"tolerance", tol}, {"err_T", eT}, {"err_N", eN}, {"sweeps_per_lcp", sweeps},
                                      {"us_per_step", 1e6 * r.cpu / double(r.stats.steps)}});
    } catch (const std::exception& e) {
      os << fmt::format("  {:>8.0e} failed: {}\n", tol, e.what());
      out["pgs_tolerance"].push_back({{"tolerance", tol}, {"failed", e.what()}});
    }
  }
  return out;
}

// Least-squares slope of log y against log x.
double fitExponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

long peakRssKb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Returns the freed heap to the system and restarts the peak-RSS count (Linux
// >= 4.0: "5" > /proc/self/clear_refs resets VmHWM to the current RSS), so that
// VmHWM after a measurement is the peak of that measurement (plus the little the
// process holds anyway). False if the kernel refuses (then VmHWM stays monotone).
bool ResetPeakRss() {
  malloc_trim(0);
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

// The city block's stepping loop alone (TransientAnalysis with a recorder of the
// peak pair force only), as PreparedScene::Run() builds it.
struct BlockRun {
  double us_per_step = 0, step_us_per_step = 0, factor_s = 0, lcp_per_step = 0, peak_force = 0;
  int largest_component = 0;
  long steps = 0;
};
BlockRun RunBlockAnalysis(const PreparedScene& prepared) {
  const auto& m = prepared.model();
  const int n = m.size();
  contact::Interface iface("block", n);
  for (const auto& r : prepared.pairRows())
    iface.AddPair(r.name, r.bN, r.bT, r.spec->gap, r.spec->normal_law->clone(), r.spec->tangential_law->clone());
  const auto solver = contact::makeLcpSolver(prepared.scene().analysis.lcp_solver);
  ContactCoupling coupling(iface, *solver, prepared.scene().analysis.contact);
  std::vector<DofBlock> blocks;
  for (const auto& s : m.structures) blocks.push_back({s.range.offset, s.range.count, s.name});
  const SparseMatrix K = m.effectiveStiffness();
  const auto& g = prepared.scene().ground.front();
  std::vector<GroundInput> ground{{[mo = g.motion](double t) { return mo->acceleration(t); },
                                   m.influenceVector(Dof::kUx)}};
  auto integ = integrators::makeIntegrator(prepared.scene().analysis.integrator);
  const integrators::SecondOrderSystem sys{&m.M, &m.C, &K};
  const SparseMatrix& B = prepared.B();
  TransientAnalysis analysis(sys, blocks, ground, B, &coupling, *integ, prepared.scene().analysis.transient);
  struct MaxForce final : Recorder {
    double peak = 0;
    void Record(const StepSample& s) override {
      if (s.r && s.r->size() > 0) peak = std::max(peak, s.r->maxCoeff());
    }
  } rec;
  const double t0 = cpuNow();
  const TransientStatistics st = analysis.Run(rec);
  const double cpu = cpuNow() - t0;
  BlockRun out;
  out.steps = st.steps;
  out.us_per_step = 1e6 * cpu / double(st.steps);
  out.factor_s = st.factorization_seconds;
  out.step_us_per_step = 1e6 * (cpu - st.factorization_seconds) / double(st.steps);
  out.lcp_per_step = double(st.lcp_iterations) / double(st.steps);
  out.peak_force = rec.peak;
  out.largest_component = coupling.largestComponent();
  return out;
}

json SectionScaling(const Config& cfg, std::ostream& os) {
  json out;
  const double duration = cfg.quick ? 0.5 : 1.0;
  os << fmt::format("\n(scaling) City blocks: N buildings x S storeys, Houbolt dt = 1 ms, fixed steps, {} s\n",
                    duration);
  os << "  times are thread CPU times (the machine is shared), loop: the minimum of up to 3 runs\n";
  os << "  prep = PreparedScene (assembly, damping, rows, B); loop = the stepping loop alone;\n"
        "  fact s = the factorizations within the loop (K_hat, Phi, W: 3 for Houbolt at a fixed dt, at the start);\n"
        "  step us/st = loop without them, the cost of a step of a long run;\n"
        "  run us/st = SceneResult::cpu_seconds of PreparedScene::Run (wall clock of its loop with the\n"
        "  envelope recorders); run s = the whole Run call (CPU, its own set-up included);\n"
        "  rows = the interface rows (Interface::rowBytes); RSS = peak resident set of this size alone\n";
  os << fmt::format("  {:>4} {:>4} {:>6} {:>6} {:>7} {:>7} {:>10} {:>6} {:>10} {:>9} {:>10} {:>7} {:>7} {:>5} {:>8} {:>8} {:>9} {:>7}\n",
                    "N", "S", "DOF", "pairs", "nnz(B)", "prep s", "loop us/st", "fact s", "step us/st", "us/st/bld",
                    "run us/st", "run s",
                    "piv/st", "comp", "peak kN", "rows MB", "factor MB", "RSS MB");
  const auto measure = [&](int N, int S, int row_length) {
    const bool reset = ResetPeakRss();
    CityBlockSpec spec;
    spec.buildings = N;
    spec.storeys = S;
    spec.row_length = row_length;
    spec.duration = duration;
    Scene scene = buildCityBlock(spec);
    const double t_prep = cpuNow();
    const PreparedScene prepared(scene);
    const double prep_s = cpuNow() - t_prep;
    // The machine is shared: the minimum of up to 3 runs (within ~3 s) is kept.
    BlockRun b = RunBlockAnalysis(prepared);
    for (int rep = 1; rep < 3 && b.us_per_step * double(b.steps) < 1e6; ++rep) {
      const BlockRun again = RunBlockAnalysis(prepared);
      if (again.step_us_per_step < b.step_us_per_step) b = again;
    }
    const double t_run = cpuNow();
    const SceneResult r = prepared.Run(true);
    const double run_s = cpuNow() - t_run;
    const double run_us = 1e6 * r.cpu_seconds / double(r.stats.steps);
    const CityBlockStatistics st = cityBlockStatisticsOf(prepared);
    contact::Interface rows("rows", prepared.model().size());
    for (const auto& pr : prepared.pairRows())
      rows.AddPair(pr.name, pr.bN, pr.bT, pr.spec->gap, pr.spec->normal_law->clone(), pr.spec->tangential_law->clone());
    const double rss = double(peakRssKb()) / 1024.0;
    os << fmt::format("  {:>4} {:>4} {:>6} {:>6} {:>7} {:>7.3f} {:>10.1f} {:>6.3f} {:>10.1f} {:>9.2f} {:>10.1f} {:>7.2f} "
                      "{:>7.1f} {:>5} {:>8.1f} {:>8.3f} {:>9.2f} {:>7.1f}{}\n",
                      N, S, st.dof, st.pairs, prepared.B().nonZeros(), prep_s, b.us_per_step, b.factor_s,
                      b.step_us_per_step, b.step_us_per_step / N,
                      run_us, run_s, b.lcp_per_step, b.largest_component, b.peak_force, double(rows.rowBytes()) / 1e6,
                      double(st.factor_bytes) / 1e6, rss, reset ? "" : " (monotone)");
    return json{{"N", N}, {"S", S}, {"row_length", row_length}, {"dof", st.dof}, {"pairs", st.pairs}, {"nnz_B", prepared.B().nonZeros()},
                {"steps", b.steps}, {"prepare_s", prep_s}, {"loop_us_per_step", b.us_per_step},
                {"factorization_s", b.factor_s}, {"step_us_per_step", b.step_us_per_step},
                {"run_us_per_step", run_us}, {"run_s", run_s}, {"lcp_pivots_per_step", b.lcp_per_step},
                {"largest_component_pairs", b.largest_component}, {"peak_pair_force_kN", b.peak_force},
                {"interface_row_bytes", rows.rowBytes()}, {"factor_phi_w_bytes", st.factor_bytes},
                {"peak_rss_MB", rss}, {"peak_rss_per_size", reset}};
  };
  const auto fit = [&](const char* key, const std::vector<int>& sizes, int fixed, bool vary_n, int row_length = 0) {
    std::vector<double> xs, t, ts, tr, mem, prep, rss;
    json rows = json::array();
    for (int v : sizes) {
      const json j = vary_n ? measure(v, fixed, row_length) : measure(fixed, v, 0);
      rows.push_back(j);
      xs.push_back(v), t.push_back(j["loop_us_per_step"]), tr.push_back(j["run_us_per_step"]);
      ts.push_back(j["step_us_per_step"]);
      mem.push_back(j["factor_phi_w_bytes"]), prep.push_back(j["prepare_s"]), rss.push_back(j["peak_rss_MB"]);
    }
    const auto report = [&](std::size_t from, const std::string& suffix) {
      const auto tail = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + from, v.end()); };
      const std::vector<double> x = tail(xs);
      const double et = fitExponent(x, tail(t)), ets = fitExponent(x, tail(ts)), er = fitExponent(x, tail(tr)),
                   em = fitExponent(x, tail(mem)),
                   ep = fitExponent(x, tail(prep)), es = fitExponent(x, tail(rss));
      os << fmt::format("  fit over {} = {}..{}: step ~ {}^{:.2f}, loop ~ {}^{:.2f}, run ~ {}^{:.2f}, prep ~ {}^{:.2f}, "
                        "factor+Phi+W ~ {}^{:.2f}, RSS ~ {}^{:.2f}\n",
                        key, sizes[from], sizes.back(), key, ets, key, et, key, er, key, ep, key, em, key, es);
      out[std::string("exponent_step_time_vs_") + key + suffix] = ets;
      out[std::string("exponent_loop_time_vs_") + key + suffix] = et;
      out[std::string("exponent_run_time_vs_") + key + suffix] = er;
      out[std::string("exponent_prepare_time_vs_") + key + suffix] = ep;
      out[std::string("exponent_memory_vs_") + key + suffix] = em;
      out[std::string("exponent_rss_vs_") + key + suffix] = es;
    };
    report(0, "");
    // Without the smallest sizes (boundary effects: end buildings, little contact).
    if (xs.size() > 3) report(2, "_large");
    out[std::string("vs_") + key] = rows;
  };
  fit("N", cfg.quick ? std::vector<int>{2, 5, 10, 20} : std::vector<int>{2, 5, 10, 20, 50, 100}, 10, true);
  fit("S", cfg.quick ? std::vector<int>{2, 5, 10} : std::vector<int>{2, 5, 10, 20}, 10, false);
  // The same N, as independent rows of 10 (CityBlockSpec::row_length): the physics
  // per building no longer changes with N, so what is left is the implementation.
  os << "  independent rows of 10 buildings (the physics of one row, repeated N/10 times):\n";
  fit("Nrows", cfg.quick ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 50, 100}, 10, true, 10);
  return out;
}

// One city-block stepping loop (0.5 s of motion), for an instruction count under
// callgrind: the deterministic measure of the per-step work that the shared
// machine's timings scatter (apps/bench/scaling_instructions.sh).
int RunOneCityBlock(const std::string& arg) {
  std::vector<int> v;
  std::stringstream ss(arg);
  std::string item;
  try {
    while (std::getline(ss, item, ',')) v.push_back(abut::cli::parseInteger("--city", item, 0));
  } catch (const std::exception& e) {
    std::cerr << "abut_bench: " << e.what() << "\n";
    return 2;
  }
  if (v.size() < 2 || v.size() > 3) {
    std::cerr << "abut_bench: --city=" << arg << ": expected N,S[,row_length] (integers)\n";
    return 2;
  }
  CityBlockSpec spec;
  spec.buildings = v[0];
  spec.storeys = v[1];
  spec.row_length = v.size() == 3 ? v[2] : 0;
  spec.duration = 0.5;
  try {
    const Scene scene = buildCityBlock(spec);
    const PreparedScene prepared(scene);
    const BlockRun b = RunBlockAnalysis(prepared);
    fmt::print("city N={} S={} row_length={} steps={} loop_us_per_step={:.1f} factorization_s={:.4f} "
               "lcp_pivots_per_step={:.2f}\n",
               spec.buildings, spec.storeys, spec.row_length, b.steps, b.us_per_step, b.factor_s, b.lcp_per_step);
  } catch (const std::exception& e) {
    std::cerr << "abut_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

std::string machine() {
  std::ifstream f("/proc/cpuinfo");
  std::string line, model;
  int cpus = 0;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0 && model.empty()) model = line.substr(line.find(':') + 2);
    if (line.rfind("processor", 0) == 0) ++cpus;
  }
  return fmt::format("{} ({} logical CPUs)", model, cpus);
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      cfg.json = true;
    } else if (a == "--quick") {
      cfg.quick = true;
    } else if (a.rfind("--only=", 0) == 0) {
      std::stringstream ss(a.substr(7));
      std::string item;
      while (std::getline(ss, item, ',')) cfg.only.insert(item);
    } else if (a.rfind("--plot-dir=", 0) == 0) {
      cfg.plot_dir = a.substr(11);
    } else if (a.rfind("--city=", 0) == 0) {
      cfg.city = a.substr(7);
    } else {
      std::cerr << "usage: abut_bench [--json] [--quick] [--only=osc,paper,knobs,scaling] [--plot-dir=DIR]\n"
                   "       abut_bench --city=N,S[,row_length]   (one city-block loop of 0.5 s)\n";
      return 2;
    }
  }
  abut::log().set_level(spdlog::level::warn);
  if (!cfg.city.empty()) return RunOneCityBlock(cfg.city);
  std::cout << std::unitbuf;  // tables appear as they are measured
  std::ostringstream text;
  std::ostream& os = cfg.json ? static_cast<std::ostream&>(text) : std::cout;
  json out;
  out["machine"] = machine();
  out["quick"] = cfg.quick;
  os << "abut_bench on " << machine() << (cfg.quick ? " (quick)" : "") << "\n";
  try {
    if (cfg.want("osc")) out["two_oscillators"] = SectionOscillators(cfg, os);
    if (cfg.want("paper")) out["paper_scene"] = SectionPaper(cfg, os);
    if (cfg.want("knobs")) out["law_knobs"] = SectionKnobs(cfg, os);
    if (cfg.want("scaling")) out["scaling"] = SectionScaling(cfg, os);
  } catch (const std::exception& e) {
    std::cerr << "abut_bench: " << e.what() << "\n";
    return 1;
  }
  if (cfg.json) std::cout << out.dump(2) << "\n";
  return 0;
}
