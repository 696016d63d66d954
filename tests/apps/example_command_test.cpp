// `abut example liolios` and `abut sweep` end to end (in-process), and the gap
// study core (lib/studies/gap_sweep.hpp) on the paper's scene: output files and their
// contents, all-or-nothing output, bad input, and the gap study against its
// ground truth (no contact iff gap >= max approach of the uncoupled run).
// Coarse steps (5 ms) keep it fast: these tests check the plumbing and exact
// identities, the numbers themselves are checked in liolios_table1_test.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/command.hpp"
#include "apps/models/liolios_two_buildings.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/studies/gap_sweep.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::cli {
namespace example_command_test {

namespace fs = std::filesystem;
using abut::testing::TempFolder;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool gnuplotAvailable() {
  GnuplotPlotter p(nullptr);
  return p.available();
}

TEST(ExampleCommand, WritesSummaryHistoryAndPlots) {
  TempFolder dir("abut-example-test-full");
  const fs::path out_dir = dir.path() / "liolios";
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"example", "liolios", "--out", out_dir.string(), "--dt", "0.005"}, out, err), 0) << err.str();
  const std::string text = out.str();
  for (const char* s : {"Table 1", "abut U0", "abut C-H-0", "n/a", "All cases", "C-F-20", "Convergence",
                        "newmark against houbolt"})
    EXPECT_NE(text.find(s), std::string::npos) << s;

  const auto j = nlohmann::json::parse(readFile(out_dir / "summary.json"));
  EXPECT_EQ(j.at("integrator"), "houbolt");
  EXPECT_EQ(j.at("dt").get<double>(), 0.005);
  ASSERT_EQ(j.at("cases").size(), models::lioliosCases().size());
  for (const auto& c : models::lioliosCases())
    for (const char* b : {"A", "B"})
      for (const char* q : {"Hx", "Hy", "Mz"}) {
        const double v = j.at("cases").at(c.id).at(b).at(q).get<double>();
        EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << c.id << " " << b << " " << q;
      }
  // Peaks of absolute values, positive where the physics says so.
  EXPECT_GT(j["cases"]["C-H-0"]["A"]["Hy"].get<double>(), 1.0);
  EXPECT_LE(j["cases"]["U0"]["A"]["Hy"].get<double>(), 1e-9 * j["cases"]["U0"]["A"]["Hx"].get<double>());
  EXPECT_TRUE(j["influence"]["abut"]["A"]["Hy"].is_null());
  EXPECT_EQ(j["convergence"]["dt"].size(), 3u);

  // The history of the main case with the columns of the spec's section 10.
  std::ifstream csv(out_dir / "C-H-0.csv");
  std::string header;
  std::getline(csv, header);
  std::string names;
  for (std::size_t pos = 0; pos < header.size();) {
    const std::size_t comma = header.find(',', pos);
    const std::string col = header.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    names += (names.empty() ? "" : ",") + col.substr(0, col.rfind(" ["));
    pos = comma == std::string::npos ? header.size() : comma + 1;
  }
  // Pairs by their names, as in summary.json (README.md, C-H-0.csv).
  EXPECT_EQ(names,
            "t,ag,UxA,UyA,RzA,UxB,UyB,RzB,HxA,HyA,MzA,HxB,HyB,MzB,N J-J y=14.25,N J-J y=36.75,T J-J y=14.25,"
            "T J-J y=36.75,pen J-J y=14.25,pen J-J y=36.75");
  for (const auto& p : j["pairs"]["C-H-0"])
    EXPECT_NE(names.find("N " + p["name"].get<std::string>()), std::string::npos) << p["name"];
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 1001);  // every 5 ms (the step) over 0-5 s, t = 0 included

  if (gnuplotAvailable()) {
    for (const char* png : {"roof-displacements.png", "base-forces.png", "pair-forces.png",
                            "normal-force-penetration.png"})
      EXPECT_GT(fs::file_size(out_dir / png), 10000u) << png;
  } else {
    EXPECT_NE(err.str().find("gnuplot not found"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out_dir / "gap-sweep.csv"));
  // Nothing but the output folder itself next to it (no staging leftovers).
  int siblings = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) siblings += e.path() != out_dir;
  EXPECT_EQ(siblings, 0);
}

TEST(ExampleCommand, BadInputWritesNothing) {
  TempFolder dir("abut-example-test-bad");
  const fs::path parent = dir.path() / "parent";
  const std::string out_dir = (parent / "x").string();
  const std::vector<std::pair<Args, std::string>> cases = {
      {{"example", "liolios", "--out", out_dir, "--dt", "-1"}, "--dt"},
      {{"example", "liolios", "--out", out_dir, "--integrator", "euler"}, "--integrator"},
      {{"example", "liolios", "--out", out_dir, "--step-control", "maybe"}, "--step-control"},
      {{"example", "liolios", "--out", out_dir, "--sweep-gap", "0:0.01"}, "--sweep-gap"},
      {{"example", "liolios", "--out", out_dir, "--sweep-gap", "0.02:0.01:0.001"}, "--sweep-gap"},
      {{"example", "liolios"}, "--out"},
      {{"example", "paper"}, "example"},
  };
  for (const auto& [args, field] : cases) {
    std::ostringstream out, err;
    EXPECT_EQ(RunMain(args, out, err), 2) << field;
    EXPECT_NE(err.str().find("field '" + field + "'"), std::string::npos) << err.str();
  }
  EXPECT_FALSE(fs::exists(parent));  // not even the parent folder
}

// An output folder that cannot be created is exit 2 at once, naming the path: no
// case is computed (nothing printed) before it is found out.
TEST(ExampleCommand, AnUnusableOutputIsExitTwoBeforeAnyCase) {
  TempFolder dir("abut-example-test-target");
  std::ofstream(dir.path() / "plain-file") << "x";
  const fs::path bad = dir.path() / "plain-file" / "liolios";
  std::ostringstream out, err;
  EXPECT_EQ(RunMain({"example", "liolios", "--out", bad.string(), "--dt", "0.005"}, out, err), 2);
  EXPECT_NE(err.str().find(bad.string()), std::string::npos) << err.str();
  EXPECT_TRUE(out.str().empty()) << out.str();
}

TEST(ExampleCommand, SweepGapWritesTheStudy) {
  TempFolder dir("abut-example-test-sweep");
  const fs::path out_dir = dir.path() / "liolios";
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"example", "liolios", "--out", out_dir.string(), "--dt", "0.005", "--sweep-gap", "0.02:0.035:0.005"},
                    out, err),
            0)
      << err.str();
  EXPECT_NE(out.str().find("Smallest swept gap without contact"), std::string::npos);
  const auto j = nlohmann::json::parse(readFile(out_dir / "summary.json"));
  ASSERT_TRUE(j.contains("gap_sweep"));
  EXPECT_EQ(j["gap_sweep"]["points"].size(), 4u);
  EXPECT_TRUE(fs::exists(out_dir / "gap-sweep.csv"));
  if (gnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(out_dir / "gap-sweep.png"));
  }
}

// The gap study of the scene FILE and of the C++ model script agree exactly
// (same scene, same runs).
TEST(SweepCommand, SceneFileAgreesWithTheModelScript) {
  const std::string scene = std::string(ABUT_SOURCE_DIR) + "/scenes/liolios-two-buildings.json";
  TempFolder dir("abut-example-test-scenefile");
  std::ostringstream out, err;
  ASSERT_EQ(
      RunMain({"sweep", scene, "--gap", "0.02:0.03:0.01", "--dt", "0.005", "--out", (dir / "out").string()}, out, err), 0)
      << err.str();
  const auto j = nlohmann::json::parse(readFile(dir.path() / "out" / "summary.json"));
  models::LioliosSettings s;
  s.dt = 0.005;
  Scene script = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), s);
  const GapSweepResult r = RunGapSweep(script, {0.02, 0.03});
  ASSERT_EQ(j["gap_sweep"]["points"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k)
    for (const char* b : {"A", "B"}) {
      const auto& p = r.points[k].peaks[b[0] == 'A' ? 0 : 1];
      const auto& jp = j["gap_sweep"]["points"][k]["peaks"][b];
      // Both are the same floating-point computation; allow the last digits for
      // a differently ordered assembly of the same matrices.
      EXPECT_NEAR(jp["Hx"].get<double>(), p.Hx, 1e-9 * p.Hx);
      EXPECT_NEAR(jp["Mz"].get<double>(), p.Mz, 1e-9 * std::max(1.0, p.Mz));
    }
  EXPECT_NEAR(j["gap_sweep"]["separation"]["governing"]["exact"].get<double>(), r.exact, 1e-12);
}

TEST(SweepCommand, BadInput) {
  std::ostringstream out, err;
  EXPECT_EQ(RunMain({"sweep", "no-such-scene.json", "--gap", "0:0.01:0.001"}, out, err), 2);
  EXPECT_EQ(RunMain({"sweep", "x.json"}, out, err), 2);
  EXPECT_NE(err.str().find("--gap"), std::string::npos) << err.str();
}

// --- lib/studies/gap_sweep.hpp on the paper's scene ------------------------------------------

TEST(GapSweep, NoContactExactlyFromTheUncoupledMaxApproach) {
  models::LioliosSettings s;
  s.dt = 0.005;
  Scene scene = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), s);
  // First a sweep that locates the exact requirement, then gaps just below/above it.
  const GapSweepResult first = RunGapSweep(scene, {0.0});
  ASSERT_GT(first.exact, 0.0);
  const double g_below = first.exact * (1 - 1e-3), g_above = first.exact * (1 + 1e-6);
  const GapSweepResult r = RunGapSweep(scene, {0.0, g_below, g_above, 2 * first.exact});
  EXPECT_TRUE(r.points[0].contact());
  EXPECT_TRUE(r.points[1].contact());
  EXPECT_FALSE(r.points[2].contact());
  EXPECT_FALSE(r.points[3].contact());
  ASSERT_TRUE(r.smallest_gap_without_contact.has_value());
  EXPECT_EQ(*r.smallest_gap_without_contact, g_above);
  // Without contact the coupled run IS the uncoupled one: c = 0 to round-off.
  for (std::size_t b = 0; b < 2; ++b) EXPECT_NEAR(*r.points[3].influence[b].Hx, 0.0, 1e-12);
  EXPECT_NEAR(*r.points[3].influence[1].Hy, 0.0, 1e-12);
  EXPECT_NEAR(*r.points[3].influence[1].Mz, 0.0, 1e-12);
  // A (symmetric) alone: Hy and Mz zero, c undefined.
  EXPECT_FALSE(r.points[0].influence[0].Hy.has_value());
  EXPECT_FALSE(r.points[0].influence[0].Mz.has_value());
  // The scene's own gaps are restored.
  for (const auto& p : scene.interfaces[0].pairs) EXPECT_EQ(p.gap, 0.0);
}

TEST(GapSweep, PairDisplacementsFollowTheRigidSlab) {
  // Each side's displacement at pair k is Ux - (y_k - yc) Rz of its roof
  // (rigid slab, spec section 1): check the peaks against that by hand from an
  // uncoupled history, and the rules' ordering.
  models::LioliosSettings s;
  s.dt = 0.005;
  s.history_interval = 0.0;
  Scene scene = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), s);
  scene.output.record_history = true;
  const PreparedScene prepared(scene);
  SceneResult u;  // the uncoupled run the separation made, its history at every step
  const auto sep = UncoupledSeparation(prepared, &u);
  ASSERT_TRUE(u.history);
  ASSERT_EQ(sep.size(), 2u);
  const double yk[] = {14.25, 36.75};
  for (int k = 0; k < 2; ++k) {
    double ua = 0, ub = 0, approach = -1e300;
    const auto& h = *u.history;
    const auto UxA = h.column("UxA"), RzA = h.column("RzA"), UxB = h.column("UxB"), RzB = h.column("RzB");
    const double ycA = u.structure("A").centre.y(), ycB = u.structure("B").centre.y();
    for (std::size_t i = 0; i < UxA.size(); ++i) {
      const double a = UxA[i] - (yk[k] - ycA) * RzA[i], b = UxB[i] - (yk[k] - ycB) * RzB[i];
      ua = std::max(ua, std::abs(a));
      ub = std::max(ub, std::abs(b));
      approach = std::max(approach, a - b);
    }
    // Same arithmetic in a different order: round-off of the displacements (1e-2 m).
    EXPECT_NEAR(sep[k].u_a, ua, 1e-14);
    EXPECT_NEAR(sep[k].u_b, ub, 1e-14);
    EXPECT_NEAR(sep[k].max_approach, approach, 1e-14);
    // ABS >= exact (the bound); SRSS >= DDC (rho > 0).
    EXPECT_GE(sep[k].rules.abs, sep[k].exact());
    EXPECT_GE(sep[k].rules.srss, sep[k].rules.ddc);
    EXPECT_GT(sep[k].rules.rho, 0.0);
    EXPECT_NEAR(sep[k].zeta_a, 0.05, 0.0);
  }
}

TEST(GapSweep, parseGapRange) {
  const auto g = parseGapRange("0:0.03:0.001", "src", "--gap");
  ASSERT_EQ(g.size(), 31u);
  EXPECT_EQ(g.front(), 0.0);
  EXPECT_NEAR(g.back(), 0.03, 1e-15);
  EXPECT_EQ(parseGapRange("0.01:0.01:0.5", "src", "--gap").size(), 1u);
  for (const char* bad : {"", "0:1", "0:1:0", "1:0:0.1", "a:1:0.1", "0:1:0.1:2", "0:1:1e-9"})
    EXPECT_THROW((void)parseGapRange(bad, "src", "--gap"), InputError) << bad;
}

}  // namespace example_command_test
}  // namespace abut::cli
