// Robustness matrix: every interface LCP that has a solution gets one. The
// shipped scenes (scenes/*.json) perturbed over step control x integrator x
// LCP solver (each as the configured one) x dt x gap x friction f x fracture
// memory x record (the paper's pulse; El Centro shared/ground-motions/elCentro.AT2
// at scale 0.5) must all run to the end, with the fallback chain
// (contact/lcp_fallback_chain.hpp) and the step split (lib/transient_analysis.hpp)
// at their defaults. Before the chain about 7 % of such runs failed with
// "LCP ... not solved by 'lemke': ray termination" (README.md, "LCP fallback chain").
//
// The normal run is a representative subset (short durations, two dt) that takes
// well under a minute in Release; the full grid is opt-in:
//   ABUT_ROBUSTNESS_FULL=1 ./build/tests/lib/test_lib --gtest_filter='RobustnessMatrix.*'
// or `make robustness`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut {
namespace robustness_matrix_test {

using nlohmann::json;

// One perturbation of a scene's physics and step.
struct Variant {
  double dt, gap, f;  // f < 0: the scene's pairs are frictionless (no f to set)
  bool fracture_memory;
  std::string record;  // "pulse" (the scene's own motion) or "elcentro"
};

struct Grid {
  std::vector<std::string> scenes{"liolios-two-buildings.json", "two-oscillators.json"};
  std::vector<std::string> step_controls{"accept", "locate"};
  std::vector<std::string> integrators{"houbolt", "newmark", "generalized-alpha"};
  std::vector<std::string> solvers{"lemke", "murty", "bpp", "pgs", "enum"};
  // Empty: the full product of the lists below; else only these.
  std::vector<Variant> variants;
  std::vector<double> dts{0.002, 0.001, 0.0005, 0.0002, 0.0001};
  std::vector<double> gaps{0.0, 0.002, 0.005};
  std::vector<double> frictions{0.0, 0.4, 1.0};  // only for scenes whose pairs have a tangential law
  std::vector<bool> fracture_memory{false, true};
  std::vector<std::string> records{"pulse", "elcentro"};
  double duration = 5.0;
};

struct Tally {
  long runs = 0, rescued = 0, splits = 0;
  std::vector<std::string> failures;
};

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// The scene document with one perturbation applied.
json perturbed(json d, const std::string& solver, double gap, const double* f, bool fm, const std::string& record) {
  for (auto& itf : d["interfaces"])
    for (auto& p : itf["pairs"]) {
      p["gap"] = gap;
      if (f != nullptr && p.contains("tangential_law")) p["tangential_law"]["f"] = *f;
      if (p["normal_law"]["type"] == "piecewise_linear") p["normal_law"]["fracture_memory"] = fm;
    }
  if (record == "elcentro")
    d["ground_motions"] = json::array({{{"type", "at2"},
                                        {"file", std::string(ABUT_SHARED_DIR) + "/ground-motions/elCentro.AT2"},
                                        {"scale", 0.5},
                                        {"direction", "x"}}});
  d["analysis"]["lcp_solver"] = solver;
  d["output"] = {{"history", false}};
  return d;
}

bool anyPair(const json& d, bool (*test)(const json& pair)) {
  for (const auto& itf : d["interfaces"])
    for (const auto& p : itf["pairs"])
      if (test(p)) return true;
  return false;
}
bool isFrictional(const json& p) { return p.contains("tangential_law"); }
// Fracture memory is an option of the piecewise-linear (crushing) law only.
bool isSoftening(const json& p) { return p["normal_law"]["type"] == "piecewise_linear"; }

void RunOne(const json& doc, const std::string& label, const std::string& sc, const std::string& integrator,
            double dt, double duration, Tally& tally) {
  ++tally.runs;
  try {
    Scene scene = ParseScene(doc, label, ABUT_SOURCE_DIR "/scenes");
    scene.analysis.integrator = integrator;
    scene.analysis.transient.dt = dt;
    scene.analysis.transient.duration = duration;
    scene.analysis.transient.step_control = sc == "locate" ? StepControl::kLocate : StepControl::kAccept;
    const SceneResult r = RunScene(scene);
    tally.rescued += r.stats.lcp_rescues.total();
    tally.splits += r.stats.lcp_step_splits;
  } catch (const Error& e) {
    tally.failures.push_back(label + ": " + e.what());
  }
}

// The variants of one scene: the given ones (f and fracture memory dropped where
// the scene has no friction / no softening law, duplicates removed), or the product.
std::vector<Variant> gridVariants(const Grid& g, bool frictional, bool softening) {
  std::vector<Variant> all;
  if (g.variants.empty()) {
    for (const auto& record : g.records)
      for (double dt : g.dts)
        for (double gap : g.gaps)
          for (double f : frictional ? g.frictions : std::vector<double>{-1.0})
            for (bool fm : softening ? g.fracture_memory : std::vector<bool>{false})
              all.push_back({dt, gap, f, fm, record});
    return all;
  }
  for (Variant v : g.variants) {
    if (!frictional) v.f = -1.0;
    if (!softening) v.fracture_memory = false;
    const bool seen = std::any_of(all.begin(), all.end(), [&](const Variant& o) {
      return o.dt == v.dt && o.gap == v.gap && o.f == v.f && o.fracture_memory == v.fracture_memory &&
             o.record == v.record;
    });
    if (!seen) all.push_back(v);
  }
  return all;
}

Tally RunGrid(const Grid& g) {
  Tally tally;
  for (const std::string& file : g.scenes) {
    const json base = ReadJson(std::string(ABUT_SOURCE_DIR) + "/scenes/" + file);
    for (const Variant& v : gridVariants(g, anyPair(base, isFrictional), anyPair(base, isSoftening)))
      for (const auto& solver : g.solvers) {
        const json doc = perturbed(base, solver, v.gap, v.f >= 0.0 ? &v.f : nullptr, v.fracture_memory, v.record);
        for (const auto& sc : g.step_controls)
          for (const auto& integrator : g.integrators) {
            const std::string label = fmt::format("{} {} {} {} dt={} gap={} f={} fm={} {}", file, sc, integrator,
                                                  solver, v.dt, v.gap, v.f, v.fracture_memory, v.record);
            RunOne(doc, label, sc, integrator, v.dt, g.duration, tally);
          }
      }
  }
  return tally;
}

void Report(const Tally& t) {
  for (const auto& f : t.failures) ADD_FAILURE() << f;
  std::printf("robustness matrix: %ld runs, %zu failures, %ld LCPs rescued by a fallback, %ld step splits\n", t.runs,
              t.failures.size(), t.rescued, t.splits);
}

// Runs that stopped before the chain with "LCP of order 5 (1 pairs) not solved by
// 'lemke': ray termination" (the times in the comments), on the paper's scene
// (scenes/liolios-two-buildings.json, the example's C-H-g cases with f = 0.4):
// they now run through, and the summary shows the fallback was needed.
struct PaperRun {
  const char* integrator;
  double dt, gap, duration;
};
Scene PaperScene(const PaperRun& run) {
  const json base = ReadJson(std::string(ABUT_SOURCE_DIR) + "/scenes/liolios-two-buildings.json");
  const double f = 0.4;
  Scene scene = ParseScene(perturbed(base, "lemke", run.gap, &f, false, "pulse"), "paper", ABUT_SOURCE_DIR "/scenes");
  scene.analysis.integrator = run.integrator;
  scene.analysis.transient.dt = run.dt;
  scene.analysis.transient.duration = run.duration;
  scene.analysis.transient.step_control = StepControl::kLocate;
  return scene;
}

TEST(RobustnessMatrix, RunsThatFailedBeforeTheChainNowPassAndCountTheirRescues) {
  const PaperRun runs[] = {
      {"newmark", 0.0001, 0.002, 1.4},           // failed at t = 1.36504 s
      {"houbolt", 0.002, 0.005, 0.9},            // failed at t = 0.844414 s (`abut example liolios` C-H-5)
      {"generalized-alpha", 0.001, 0.005, 1.75},  // failed at t = 1.7036 s
  };
  for (const PaperRun& run : runs) {
    SCOPED_TRACE(fmt::format("{} dt = {}", run.integrator, run.dt));
    SceneResult r;
    ASSERT_NO_THROW(r = RunScene(PaperScene(run)));
    EXPECT_GT(r.stats.lcp_rescues.total() + r.stats.lcp_step_splits, 0);
    EXPECT_EQ(r.stats.lcp_rescues.by_method[0], 0);  // lemke is the configured solver, never its own rescuer
  }
}

// Rigid-stick Coulomb under event location (the third class): the paper's
// scene with the south pair rigid (the north one elastic: two rigid pairs on the
// facade x = 0 would be one redundant constraint, refused as singular stick
// equations). Before the chain 54 of 72 located runs of this scene (3 integrators x
// dt 2, 1, 0.5, 0.2 ms x lemke, murty, bpp x f 0.4, 1) stopped with "inaccurate" or
// "singular pivot"; these two stopped at the first contact steps.
TEST(RobustnessMatrix, RigidStickUnderEventLocationRunsThrough) {
  struct RigidRun {
    const char* integrator;
    const char* solver;
    double dt, duration;
  };
  const RigidRun runs[] = {
      {"generalized-alpha", "lemke", 0.0002, 0.01},  // failed at t = 0.0002 s: lemke inaccurate (3.5e-10)
      {"generalized-alpha", "murty", 0.0005, 0.7},   // failed at t = 0.6325 s: murty singular pivot
  };
  const json base = ReadJson(std::string(ABUT_SOURCE_DIR) + "/scenes/liolios-two-buildings.json");
  for (const RigidRun& run : runs) {
    SCOPED_TRACE(fmt::format("{} {} dt = {}", run.integrator, run.solver, run.dt));
    const double f = 0.4;
    json doc = perturbed(base, run.solver, 0.0, &f, false, "pulse");
    doc["interfaces"][0]["pairs"][0]["tangential_law"] = {{"type", "coulomb"}, {"f", f}, {"stick", "rigid"}};
    Scene scene = ParseScene(doc, "paper-rigid", ABUT_SOURCE_DIR "/scenes");
    scene.analysis.integrator = run.integrator;
    scene.analysis.transient.dt = run.dt;
    scene.analysis.transient.duration = run.duration;
    scene.analysis.transient.step_control = StepControl::kLocate;
    SceneResult r;
    ASSERT_NO_THROW(r = RunScene(scene));
    EXPECT_GT(r.stats.lcp_rescues.total() + r.stats.lcp_step_splits, 0);
  }
}

// The same run without the chain stops, and the error names the pairs, not "interfaces".
TEST(RobustnessMatrix, WithoutTheChainTheErrorNamesThePairsAndTheCounts) {
  Scene scene = PaperScene({"newmark", 0.0001, 0.002, 1.4});
  scene.analysis.contact.fallback.enabled = false;
  scene.analysis.transient.split_on_lcp_failure = false;
  try {
    (void)RunScene(scene);
    FAIL() << "no LcpNotSolvedError";
  } catch (const LcpNotSolvedError& e) {
    const std::string msg = e.what();
    EXPECT_NEAR(e.time(), 1.36504, 1e-5) << msg;
    EXPECT_NE(msg.find("not solved by 'lemke': ray termination"), std::string::npos) << msg;
    EXPECT_NE(msg.find("of the 2 pairs in the LCP: 'J-J y="), std::string::npos) << msg;
    EXPECT_EQ(msg.find("'interfaces'"), std::string::npos) << msg;
  }
}

// The representative subset: every scene, step control, integrator and solver,
// with ten perturbations, most where the full grid failed before the chain
// (Lemke, event location, at 0.65 s to 2.7 s: El Centro with gap 0, f = 0.4 and
// 1.0; the pulse with gap 5 mm, f = 0.4 at 2 and 1 ms, gap 2 mm, f = 1.0 at 1 ms,
// gap 2 mm, f = 0.4 at 0.1 ms), plus frictionless and fracture-memory variants,
// over the first 3 s.
TEST(RobustnessMatrix, RepresentativeSubsetHasNoFailure) {
  Grid g;
  g.variants = {{0.002, 0.0, 0.4, false, "elcentro"},  {0.002, 0.005, 0.4, false, "pulse"},
                {0.002, 0.0, 1.0, false, "pulse"},      {0.001, 0.002, 1.0, false, "pulse"},
                {0.001, 0.005, 0.4, false, "pulse"},    {0.001, 0.0, 1.0, false, "elcentro"},
                {0.0001, 0.002, 0.4, false, "pulse"},   {0.0005, 0.002, 1.0, true, "pulse"},
                {0.001, 0.005, 1.0, true, "elcentro"},  {0.0005, 0.0, 0.0, true, "elcentro"}};
  g.duration = 3.0;
  const Tally t = RunGrid(g);
  Report(t);
  EXPECT_TRUE(t.failures.empty());
  // The chain is exercised here (else this test would prove nothing about it).
  EXPECT_GT(t.rescued + t.splits, 0);
}

TEST(RobustnessMatrix, FullGridHasNoFailure) {
  const char* full = std::getenv("ABUT_ROBUSTNESS_FULL");
  if (full == nullptr || std::string(full) != "1") GTEST_SKIP() << "opt-in: ABUT_ROBUSTNESS_FULL=1 (make robustness)";
  const Tally t = RunGrid(Grid{});
  Report(t);
  EXPECT_TRUE(t.failures.empty());
}

}  // namespace robustness_matrix_test
}  // namespace abut
