// `abut run` (apps/cli/run_command.cpp): the summary and history it writes, the
// command-line overrides, the step chosen by --tolerance and the error it reports,
// the exit codes, and no output folder unless the run succeeds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/command.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/scene_file_reader.hpp"
#include "lib/scene/scene_runner.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace run_command_test {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kOscillators = std::string(ABUT_SOURCE_DIR) + "/scenes/two-oscillators.json";

class RunCommand : public testing::CliTest {
 protected:
  RunCommand() : CliTest("abut-run-command-test") {}
  // The shipped oscillators scene with one change, written to the test folder.
  std::string SceneWith(const std::string& pointer, const json& value, const std::string& name = "scene.json") {
    json doc = LoadJsonFile(kOscillators);
    doc[json::json_pointer(pointer)] = value;
    const fs::path p = root_ / name;
    std::ofstream(p) << doc.dump(2);
    return p.string();
  }
  static json ReadJson(const fs::path& p) { return LoadJsonFile(p.string()); }
};

// History is written only when asked for: by the scene ("output": {"history": true},
// as the shipped scenes do) or by --history; --no-history overrides the scene.
TEST_F(RunCommand, WritesHistoryOnlyWhenAskedFor) {
  json doc = LoadJsonFile(kOscillators);
  doc.erase("output");
  const fs::path bare = root_ / "bare.json";
  std::ofstream(bare) << doc.dump(2);
  const auto files = [&](const std::vector<std::string>& extra, const std::string& scene, const std::string& name) {
    const fs::path out = root_ / name;
    std::vector<std::string> args = {"run", scene, "--out", out.string(), "--duration", "0.2", "--no-plots"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "summary.json")) << name;
    return fs::exists(out / "history.csv");
  };
  EXPECT_FALSE(files({}, bare.string(), "bare"));
  EXPECT_TRUE(files({"--history"}, bare.string(), "bare-history"));
  EXPECT_TRUE(files({}, kOscillators, "shipped"));
  EXPECT_FALSE(files({"--no-history"}, kOscillators, "shipped-no-history"));
  EXPECT_FALSE(ReadSceneFile(bare.string()).output.record_history);
}

TEST_F(RunCommand, WritesTheSummaryAndHistoryOfTheScene) {
  const fs::path out = root_ / "osc";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--duration", "1.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "history.csv"));
  if (GnuplotPlotter(nullptr).available()) {  // the plots: PNG files (signature \x89PNG)
    for (const char* png : {"roof-histories.png", "pair-forces.png"}) {
      std::ifstream in(out / png, std::ios::binary);
      char head[4] = {};
      in.read(head, 4);
      EXPECT_EQ(std::string(head + 1, 3), "PNG") << png;
    }
    EXPECT_NE(r.out.find("roof-histories.png, pair-forces.png"), std::string::npos) << r.out;
  }
  const json s = ReadJson(out / "summary.json");
  EXPECT_TRUE(s["pairs"]["AB"]["impulse"].get<double>() > 0.0);
  EXPECT_TRUE(s["pairs"]["AB"]["fracture_time"].is_null());  // a linear law never breaks
  EXPECT_EQ(s["pairs"]["AB"]["gap"], 0.005);  // the input, reported
  EXPECT_EQ(s["scene"], "two-oscillators");
  EXPECT_EQ(s["integrator"], "houbolt");
  EXPECT_EQ(s["dt"], 0.0005);
  EXPECT_EQ(s["coupled"], true);
  for (const char* b : {"A", "B"})
    for (const char* q : {"Hx", "Hy", "Mz", "Ux", "Uy", "Rz"}) {
      EXPECT_TRUE(s["structures"][b][q]["peak"].is_number()) << b << q;
      EXPECT_TRUE(s["structures"][b][q]["time"].is_number()) << b << q;
    }
  EXPECT_EQ(s["structures"]["A"]["periods"].size(), 1u);
  for (const char* q : {"N", "T", "penetration"}) EXPECT_TRUE(s["pairs"]["AB"][q]["peak"].is_number()) << q;
  EXPECT_TRUE(s["pairs"]["AB"]["impacts"].is_number_integer());
  EXPECT_TRUE(s["pairs"]["AB"]["contact_time"].is_number());
  EXPECT_EQ(s["statistics"]["steps"], 3000);  // 1.5 s / 0.5 ms
  EXPECT_TRUE(s["cpu_seconds"].is_number());

  // The same numbers as the library run of the same scene (deterministic).
  const Scene scene = ReadSceneFile(kOscillators, {{"/analysis/duration", 1.5}});
  const SceneResult direct = RunScene(scene);
  EXPECT_EQ(s["structures"]["A"]["Ux"]["peak"].get<double>(), direct.structure("A").Ux.peak);
  EXPECT_EQ(s["structures"]["B"]["Hx"]["peak"].get<double>(), direct.structure("B").Hx.peak);
  EXPECT_EQ(s["pairs"]["AB"]["N"]["peak"].get<double>(), direct.pairs[0].N.peak);
  EXPECT_EQ(s["pairs"]["AB"]["impacts"].get<int>(), direct.pairs[0].impacts);

  // History: header naming columns and units, one row per 2 ms from t = 0.
  std::ifstream csv(out / "history.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* col : {"t [s]", "UxA", "UxB", "HxA", "N AB [kN]", "T AB [kN]", "pen AB [m]"})
    EXPECT_NE(header.find(col), std::string::npos) << header;
  EXPECT_EQ(header.find("N1"), std::string::npos) << header;  // pairs by name, as in summary.json
  int rows = 0;
  for (std::string line; std::getline(csv, line);) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 751);  // 1.5 s / 2 ms + the initial state
  EXPECT_NE(r.out.find("AB"), std::string::npos);  // the printed table names the pair
  EXPECT_TRUE(r.err.empty()) << r.err;              // no progress bar off a terminal
}

TEST_F(RunCommand, CommandLineOptionsOverrideTheScene) {
  const fs::path out = root_ / "newmark";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--dt", "0.001", "--duration", "0.5",
                         "--integrator", "newmark", "--step-control", "accept", "--uncoupled"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = ReadJson(out / "summary.json");
  EXPECT_EQ(s["integrator"], "newmark");
  EXPECT_EQ(s["dt"], 0.001);
  EXPECT_EQ(s["coupled"], false);
  EXPECT_TRUE(s["pairs"].empty());
  EXPECT_EQ(s["statistics"]["steps"], 500);
  EXPECT_EQ(s["statistics"]["substeps"], 0);  // accept: no event sub-steps
}

TEST_F(RunCommand, ARerunReplacesTheFiles) {
  const fs::path out = root_ / "again";
  ASSERT_EQ(Run({"run", kOscillators, "--out", out.string(), "--duration", "0.2"}).code, 0);
  // With gnuplot the first run also wrote its plots; the second, without, leaves none behind.
  if (GnuplotPlotter(nullptr).available()) EXPECT_TRUE(fs::exists(out / "roof-histories.png"));
  ASSERT_EQ(Run({"run", kOscillators, "--out", out.string(), "--duration", "0.4", "--no-plots"}).code, 0);
  EXPECT_EQ(ReadJson(out / "summary.json")["statistics"]["steps"], 800);
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(out)) entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  // summary.json, history.csv, the set's manifest and no temporaries, in the folder or beside it.
  EXPECT_EQ(entries, (std::vector<std::string>{".abut-output", "history.csv", "summary.json"}));
  int siblings = 0;
  for (const auto& e : fs::directory_iterator(root_)) siblings += e.path() != out;
  EXPECT_EQ(siblings, 0);
}

// --peaks: the pair force's peak at dt = 2 ms (located events) against the exact
// 2045.658028 kN of ../shared/peers: the largest sample misses it by 2.0e-3, the
// parabola through the three samples around it by 5.4e-4 (measured); sampled, it
// is the largest value of history.csv's column (every step, 9 digits).
TEST_F(RunCommand, PeaksAreInterpolatedUnlessSampledIsAsked) {
  const auto peakN = [&](const std::vector<std::string>& extra, const std::string& name) {
    const fs::path out = root_ / name;
    std::vector<std::string> args = {"run", kOscillators, "--out", out.string(), "--integrator", "newmark", "--dt",
                                     "0.002", "--step-control", "locate", "--no-plots", "--history"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return ReadJson(out / "summary.json")["pairs"].begin().value()["N"]["peak"].get<double>();
  };
  const double exact = 2045.658028;
  const double interpolated = peakN({}, "interpolated"), sampled = peakN({"--peaks", "sampled"}, "sampled");
  EXPECT_EQ(peakN({"--peaks", "interpolated"}, "asked"), interpolated);
  EXPECT_LT(std::abs(interpolated / exact - 1), 1e-3);
  EXPECT_GT(std::abs(sampled / exact - 1), 1.5e-3);
  EXPECT_GT(interpolated, sampled);
  // The sampled peak is history.csv's largest N.
  std::ifstream csv(root_ / "sampled" / "history.csv");
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::string> names;
  for (std::stringstream hs(header); std::getline(hs, line, ',');) names.push_back(line);
  const auto column = std::find_if(names.begin(), names.end(), [](const std::string& n) { return n.rfind("N ", 0) == 0; });
  ASSERT_NE(column, names.end()) << header;
  double largest = 0.0;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (auto k = names.begin(); std::getline(ls, cell, ','); ++k)
      if (k == column) largest = std::max(largest, std::stod(cell));
  }
  EXPECT_NEAR(sampled, largest, 1e-8 * largest);
  const Outcome bad = Run({"run", kOscillators, "--out", (root_ / "bad").string(), "--peaks", "nearest"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--peaks"), std::string::npos) << bad.err;
}

TEST_F(RunCommand, ABadSceneIsExitTwoAndWritesNothing) {
  const std::string scene = SceneWith("/interfaces/0/pairs/0/normal_law/stiffness", 5);
  const fs::path out = root_ / "bad";
  const Outcome r = Run({"run", scene, "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scene.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/interfaces/0/pairs/0/normal_law/stiffness"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RunCommand, ANumericalFailureIsExitOneAndWritesNothing) {
  // |u| beyond a 0.1 mm divergence limit: DivergenceError mid-run.
  const std::string scene = SceneWith("/analysis/divergence_limit", 1e-4);
  const fs::path out = root_ / "parent" / "diverged";
  const Outcome r = Run({"run", scene, "--out", out.string()});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("numerical failure"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "parent"));
}

TEST_F(RunCommand, BadArgumentsAreExitTwo) {
  const fs::path out = root_ / "x";
  for (const Args& args : {Args{"run", kOscillators}, Args{"run", "--out", out.string()},
                           Args{"run", kOscillators, "--out", out.string(), "--dt", "-1"},
                           Args{"run", kOscillators, "--out", out.string(), "--integrator", "euler"},
                           Args{"run", kOscillators, "--out", out.string(), "--step-control", "halve"},
                           Args{"run", kOscillators, "--out", out.string(), "--frobnicate"},
                           Args{"run", (root_ / "absent.json").string(), "--out", out.string()}}) {
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 2) << fmt::format("{}", fmt::join(args, " "));
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_FALSE(fs::exists(out));
  const Outcome help = Run({"run", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--step-control"), std::string::npos);
}

// --adaptive: one run with local error control; summary.json reports the steps and
// their range, the peak force is as close to a fine fixed-step run as the tolerance
// asks (measured: 3e-4 at 1e-3); Houbolt (the scene's integrator) runs adaptively
// too, newmark-linear (no estimate) is refused with exit 2, and so is --adaptive
// beside --tolerance.
TEST_F(RunCommand, AdaptiveRunsOnceAndReportsItsSteps) {
  const fs::path out = root_ / "adaptive";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--duration", "1.5", "--adaptive", "1e-3",
                         "--integrator", "newmark", "--dt", "0.005", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = ReadJson(out / "summary.json");
  const json& a = s["statistics"]["adaptive"];
  ASSERT_TRUE(a.is_object()) << s["statistics"].dump();
  EXPECT_EQ(a["steps_taken"].get<long>(), s["statistics"]["steps"].get<long>() + s["statistics"]["substeps"].get<long>());
  EXPECT_GT(s["statistics"]["substeps"].get<long>(), 0);  // the contact events end steps
  for (const char* key : {"largest_dt", "smallest_dt"}) {  // rungs 5 ms / 2^k
    const double k = std::log2(0.005 / a[key].get<double>());
    EXPECT_NEAR(k, std::round(k), 1e-9) << key;
  }
  EXPECT_LE(a["largest_dt"].get<double>(), 0.005);
  EXPECT_LT(a["smallest_dt"].get<double>(), 0.005 / 8);
  EXPECT_GE(a["rejected_steps"].get<long>(), 0);
  const Outcome fine = Run({"run", kOscillators, "--out", (root_ / "fine").string(), "--duration", "1.5", "--dt",
                            "0.0001", "--integrator", "newmark", "--no-plots"});
  ASSERT_EQ(fine.code, 0) << fine.err;
  const double n_fine = ReadJson(root_ / "fine" / "summary.json")["pairs"]["AB"]["N"]["peak"].get<double>();
  const double n = s["pairs"]["AB"]["N"]["peak"].get<double>();
  EXPECT_LT(std::abs(n / n_fine - 1.0), 2e-3) << n << " vs " << n_fine;
  EXPECT_LT(a["steps_taken"].get<long>(), 15000 / 4);  // a quarter of the 0.1 ms run's steps

  const Outcome houbolt = Run({"run", kOscillators, "--out", (root_ / "hb").string(), "--duration", "1.5",
                                "--adaptive", "1e-3", "--dt", "0.005", "--no-plots"});
  ASSERT_EQ(houbolt.code, 0) << houbolt.err;
  const json hs = ReadJson(root_ / "hb" / "summary.json");
  EXPECT_EQ(hs["integrator"], "houbolt");
  EXPECT_TRUE(hs["statistics"]["adaptive"].is_object());
  EXPECT_LT(std::abs(hs["pairs"]["AB"]["N"]["peak"].get<double>() / n_fine - 1.0), 2e-3);
  const Outcome linear = Run({"run", kOscillators, "--out", (root_ / "h").string(), "--adaptive", "1e-3",
                              "--integrator", "newmark-linear"});
  EXPECT_EQ(linear.code, 2);
  EXPECT_NE(linear.err.find("step_control"), std::string::npos) << linear.err;
  EXPECT_NE(linear.err.find("newmark-linear"), std::string::npos) << linear.err;
  const Outcome both = Run({"run", kOscillators, "--out", (root_ / "b").string(), "--adaptive", "1e-3",
                            "--tolerance", "1e-3", "--integrator", "newmark"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--adaptive"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(root_ / "h"));
  EXPECT_FALSE(fs::exists(root_ / "b"));
}

// --tolerance --tolerance-method doubling: step doubling from --initial-dt 16 ms (T_A = 0.31 s, so dt0/T ~ 0.05:
// coarse enough that the estimate matters; 2 ms history rows: every halving of
// 16 ms divides them evenly, 20 ms would not at 1.25 ms) on the first 1.5 s, which
// hold the three impacts of the oscillators.
TEST_F(RunCommand, ToleranceChoosesTheStepAndReportsTheEstimatedError) {
  constexpr double kTolerance = 1e-2, kInitialDt = 0.016, kDuration = 1.5;
  const fs::path out = root_ / "tol";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--duration", "1.5", "--tolerance", "1e-2",
                         "--tolerance-method", "doubling", "--initial-dt", "0.016"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = ReadJson(out / "summary.json");
  const json& d = s["step_doubling"];
  ASSERT_TRUE(d.is_object()) << s.dump(2);
  EXPECT_EQ(d["converged"], true);
  EXPECT_EQ(d["tolerance"].get<double>(), kTolerance);
  EXPECT_EQ(d["initial_dt"].get<double>(), kInitialDt);
  EXPECT_LE(d["max_estimated_error"].get<double>(), kTolerance);

  // dt is initial_dt / 2^k, with dts = initial_dt / 2^i, i = 0..k (exact: powers of two),
  // and k >= 2 (at least three runs, lib/studies/step_doubling.hpp); the summary's own dt and
  // step count are those of that run.
  const double dt = d["dt"].get<double>();
  const std::vector<double> dts = d["dts"].get<std::vector<double>>();
  const int k = static_cast<int>(dts.size()) - 1;
  ASSERT_GE(k, 2);
  for (int i = 0; i <= k; ++i) EXPECT_EQ(dts[i], std::ldexp(kInitialDt, -i)) << i;
  EXPECT_EQ(dt, dts.back());
  EXPECT_EQ(s["dt"].get<double>(), dt);
  EXPECT_EQ(s["statistics"]["steps"].get<long>(), std::lround(kDuration / dt));

  // Per peak: Hx, Hy, Mz of A and B, N of the pair; Hy and Mz are zero (the roofs move
  // along x only) and so is their estimate; every estimate is within the tolerance,
  // measured against its kind's scale (shears: the larger Hx; torques: that x 1 m).
  const std::vector<std::string> names = {"HxA", "HyA", "MzA", "HxB", "HyB", "MzB", "N AB"};
  ASSERT_EQ(d["peaks"].size(), names.size());
  double n_estimate = 0.0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const json& p = d["peaks"][i];
    EXPECT_EQ(p["name"], names[i]);
    const double shear_scale = std::max(d["peaks"][0]["peak"].get<double>(), d["peaks"][3]["peak"].get<double>());
    EXPECT_EQ(p["scale"].get<double>(), i == 6 ? p["peak"].get<double>() : shear_scale) << names[i];
    if (names[i].substr(0, 2) == "Hy" || names[i].substr(0, 2) == "Mz") {
      EXPECT_EQ(p["peak"].get<double>(), 0.0) << names[i];
      EXPECT_EQ(p["estimated_error"].get<double>(), 0.0) << names[i];
      continue;
    }
    EXPECT_GT(p["estimated_error"].get<double>(), 0.0) << names[i];
    EXPECT_LE(p["estimated_error"].get<double>(), kTolerance) << names[i];
    if (names[i] == "N AB") n_estimate = p["estimated_error"].get<double>();
  }
  EXPECT_EQ(d["peaks"][6]["peak"].get<double>(), s["pairs"]["AB"]["N"]["peak"].get<double>());
  EXPECT_EQ(d["peaks"][0]["peak"].get<double>(), s["structures"]["A"]["Hx"]["peak"].get<double>());

  // Against a run at dt/8: its error is ~1/64 of ours, so |N(dt) - N(dt/8)| is the error
  // of N(dt). The estimate (N(dt) - N(2 dt))/3 assumes a ratio 4 of successive
  // differences; if the impacts degrade it to 2 (first order), the error is
  // |N(dt) - N(2 dt)| = 3 x the estimate. So: within 3 x the estimate <= 3 x tolerance.
  const Scene fine_scene = ReadSceneFile(kOscillators, {{"/analysis/duration", kDuration}, {"/analysis/dt", dt / 8}});
  const double n_fine = RunScene(fine_scene).pairs.at(0).N.peak;
  const double n = s["pairs"]["AB"]["N"]["peak"].get<double>();
  const double actual = std::abs(n - n_fine) / std::abs(n_fine);
  std::printf("dt %.3e after %d halvings of %g s: N %.4f kN, estimated error %.3e, |N(dt) - N(dt/8)|/N %.3e (%.2f x)\n",
              dt, k, kInitialDt, n, n_estimate, actual, actual / n_estimate);
  EXPECT_LE(actual, 3.0 * n_estimate) << "N(dt) = " << n << ", N(dt/8) = " << n_fine;
  EXPECT_LE(actual, 3.0 * kTolerance);

  // The history is that of the chosen run: the same file as a run at that dt.
  const Scene chosen = ReadSceneFile(kOscillators, {{"/analysis/duration", kDuration}, {"/analysis/dt", dt}});
  std::ostringstream expected_csv;
  RunScene(chosen).history->WriteCsv(expected_csv);
  std::ifstream csv(out / "history.csv");
  std::stringstream written;
  written << csv.rdbuf();
  EXPECT_EQ(written.str(), expected_csv.str());

  // The printed summary: the step chosen, the steps tried, the largest estimate, the table.
  EXPECT_NE(r.out.find(fmt::format("step doubling: dt = {:g} s chosen (tried {:g} s)", dt, fmt::join(dts, ", "))),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(fmt::format("max estimated error {:.3e} <= tolerance 0.01",
                                   d["max_estimated_error"].get<double>())),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(fmt::format("{:.3e}", n_estimate)), std::string::npos) << r.out;
  // An initial step whose halvings would space the history rows unevenly (2 ms rows
  // at 1.25 ms) is refused before any run.
  const Outcome uneven = Run({"run", kOscillators, "--out", (root_ / "uneven").string(), "--duration", "1.5",
                              "--tolerance", "1e-2", "--tolerance-method", "doubling", "--initial-dt", "0.02"});
  EXPECT_EQ(uneven.code, 2) << uneven.err;
  EXPECT_NE(uneven.err.find("history_interval 0.002 s evenly (0.00125 s does not)"), std::string::npos) << uneven.err;
}

// --tolerance (method adaptive, the default): adaptive runs at 1e-2 and 2.5e-3 (the
// scene's Houbolt; the largest step --initial-dt 5 ms, then 2.5 ms), the
// outputs those of the finer run, an estimate per peak in the format of step
// doubling's; the estimate is within the tolerance, and the peak force agrees with
// step doubling's (the check of the estimate) within their two estimates.
TEST_F(RunCommand, ToleranceByAdaptiveStepsReportsAnEstimatePerPeak) {
  constexpr double kTolerance = 1e-2;
  const fs::path out = root_ / "adaptive-tol";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--duration", "1.5", "--tolerance", "1e-2",
                         "--initial-dt", "0.005"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = ReadJson(out / "summary.json");
  EXPECT_FALSE(s.contains("step_doubling"));
  const json& a = s["adaptive_tolerance"];
  ASSERT_TRUE(a.is_object()) << s.dump(2);
  EXPECT_EQ(a["method"], "adaptive");
  EXPECT_EQ(a["converged"], true);
  EXPECT_EQ(a["tolerance"].get<double>(), kTolerance);
  EXPECT_EQ(a["tolerances"].get<std::vector<double>>(), (std::vector<double>{kTolerance, kTolerance / 4}));
  EXPECT_EQ(a["run_tolerance"].get<double>(), kTolerance / 4);
  ASSERT_EQ(a["steps"].size(), 2u);
  EXPECT_GT(a["steps"][1].get<long>(), a["steps"][0].get<long>());  // the finer run takes more steps
  EXPECT_LE(a["max_estimated_error"].get<double>(), kTolerance);
  // The reported run's steps: statistics.adaptive of the finer run.
  const json& st = s["statistics"]["adaptive"];
  ASSERT_TRUE(st.is_object());
  EXPECT_EQ(st["steps_taken"].get<long>() + st["rejected_steps"].get<long>(), a["steps"][1].get<long>());
  EXPECT_LE(st["largest_dt"].get<double>(), 0.0025);
  EXPECT_EQ(a["dt_max"].get<std::vector<double>>(), (std::vector<double>{0.005, 0.0025}));
  const std::vector<std::string> names = {"HxA", "HyA", "MzA", "HxB", "HyB", "MzB", "N AB"};
  ASSERT_EQ(a["peaks"].size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(a["peaks"][i]["name"], names[i]);
    EXPECT_LE(a["peaks"][i]["estimated_error"].get<double>(), kTolerance) << names[i];
  }
  const double n = s["pairs"]["AB"]["N"]["peak"].get<double>();
  EXPECT_EQ(a["peaks"][6]["peak"].get<double>(), n);
  const double n_estimate = a["peaks"][6]["estimated_error"].get<double>();
  EXPECT_GT(n_estimate, 0.0);
  EXPECT_NE(r.out.find("adaptive steps: local-error tolerance 0.0025 reported (runs at 0.01, 0.0025 with dt_max "
                       "0.005, 0.0025 s"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(fmt::format("{:.3e}", n_estimate)), std::string::npos) << r.out;

  // The history is that of the finer run: the same file as one adaptive run at 2.5e-3.
  const Scene finer = ReadSceneFile(kOscillators, {{"/analysis/duration", 1.5},
                                                   {"/analysis/dt", 0.0025},
                                                   {"/analysis/dt_min", 0.005 / 2048},
                                                   {"/analysis/step_control", "adaptive"},
                                                   {"/analysis/tolerance", kTolerance / 4}});
  std::ostringstream expected_csv;
  RunScene(finer).history->WriteCsv(expected_csv);
  std::ifstream csv(out / "history.csv");
  std::stringstream written;
  written << csv.rdbuf();
  EXPECT_EQ(written.str(), expected_csv.str());

  // Step doubling (from 16 ms, as above) on the same scene: the two peak forces agree
  // within the sum of their estimates (x 3, the margin of the doubling test above).
  const fs::path d_out = root_ / "doubling-tol";
  const Outcome d = Run({"run", kOscillators, "--out", d_out.string(), "--duration", "1.5", "--tolerance", "1e-2",
                         "--tolerance-method", "doubling", "--initial-dt", "0.016"});
  ASSERT_EQ(d.code, 0) << d.err;
  const json ds = ReadJson(d_out / "summary.json");
  const double n_d = ds["pairs"]["AB"]["N"]["peak"].get<double>();
  const double d_estimate = ds["step_doubling"]["peaks"][6]["estimated_error"].get<double>();
  std::printf("adaptive N %.4f kN (estimate %.3e), doubling N %.4f kN (estimate %.3e), apart %.3e\n", n, n_estimate,
              n_d, d_estimate, std::abs(n - n_d) / n_d);
  EXPECT_LE(std::abs(n - n_d) / n_d, 3.0 * (n_estimate + d_estimate));
}

// A target that cannot take the output is exit 2, naming the path, before any
// computing: the scene diverges at its first step (exit 1 if it were run).
TEST_F(RunCommand, TheOutputTargetIsCheckedBeforeTheAnalysis) {
  const std::string scene = SceneWith("/analysis/divergence_limit", 1e-12);
  ASSERT_EQ(Run({"run", scene, "--out", (root_ / "ok").string()}).code, 1);  // it would fail if run
  std::ofstream(root_ / "plain-file") << "x";
  fs::create_directories(root_ / "with-sub" / "sub");
  for (const fs::path& bad : {root_ / "plain-file", root_ / "plain-file" / "out", root_ / "with-sub"}) {
    const Outcome r = Run({"run", scene, "--out", bad.string()});
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
  }
  EXPECT_EQ(std::ifstream(root_ / "plain-file").get(), 'x');
}

// A coarse step is said (stderr) and kept with the results (summary.json "warnings");
// the shipped dt of the oscillators is fine.
TEST_F(RunCommand, ACoarseStepIsWarnedAbout) {
  const Outcome fine = Run({"run", kOscillators, "--out", (root_ / "fine").string(), "--duration", "0.2"});
  ASSERT_EQ(fine.code, 0) << fine.err;
  EXPECT_TRUE(ReadJson(root_ / "fine" / "summary.json")["warnings"].empty());
  ::testing::internal::CaptureStderr();  // the log (spdlog) writes to the process's stderr
  const Outcome coarse =
      Run({"run", kOscillators, "--out", (root_ / "coarse").string(), "--duration", "0.2", "--dt", "0.008"});
  const std::string log = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(coarse.code, 0) << coarse.err;
  const json w = ReadJson(root_ / "coarse" / "summary.json")["warnings"];
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].get<std::string>().find("dt = 8 ms is coarse for the contacts"), std::string::npos) << w[0];
  EXPECT_NE(log.find("[warning] dt = 8 ms is coarse for the contacts"), std::string::npos) << log;
}

TEST_F(RunCommand, ToleranceNotReachedIsExitOneAndWritesNothing) {
  // 1e-7 is out of reach of two halvings of 20 ms (the estimate is ~5e-3 at 1.25 ms).
  const fs::path out = root_ / "parent" / "unconverged";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--duration", "1.5", "--tolerance", "1e-7",
                         "--tolerance-method", "doubling", "--initial-dt", "0.02", "--max-halvings", "2"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("did not reach --tolerance 1e-07 within 2 halvings (dts 0.02, 0.01, 0.005 s)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("best estimated error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at dt = 0.005 s"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "parent"));
}

TEST_F(RunCommand, BadToleranceArgumentsAreExitTwoAndNameTheOptionAndValue) {
  const fs::path out = root_ / "y";
  const std::string base = kOscillators;
  struct Case {
    Args args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--tolerance", "0"}, "'--tolerance' has value '0'; expected a number in (0, 1)"},
      {{"--tolerance", "1.5"}, "'--tolerance' has value '1.5'; expected a number in (0, 1)"},
      {{"--tolerance", "abc"}, "'--tolerance' has value 'abc'; expected a number in (0, 1)"},
      {{"--tolerance"}, "'--tolerance' has value '(missing)'; expected a value after --tolerance"},
      {{"--tolerance", "1e-2", "--dt", "0.001"},
       "'--tolerance' has value '1e-2'; expected either --tolerance (the steps chosen to it) or --dt 0.001"},
      {{"--dt", "0.001", "--tolerance", "1e-2"}, "or --dt 0.001, not both"},
      {{"--initial-dt", "0.01"}, "'--initial-dt' has value '0.01'; expected only with --tolerance"},
      {{"--tolerance", "1e-2", "--initial-dt", "0"}, "'--initial-dt' has value '0'; expected a number > 0 [s]"},
      {{"--tolerance", "1e-2", "--max-halvings", "0"}, "'--max-halvings' has value '0'; expected an integer >= 1"},
      {{"--max-halvings", "3"}, "'--max-halvings' has value '3'; expected only with --tolerance"},
      {{"--tolerance-method", "doubling"}, "'--tolerance-method' has value 'doubling'; expected only with --tolerance"},
      {{"--tolerance", "1e-2", "--tolerance-method", "halving"}, "'--tolerance-method' has value 'halving'"},
      {{"--tolerance", "1e-2", "--step-control", "locate"},
       "'--step-control' has value 'locate'; expected none or adaptive with --tolerance (method adaptive"},
  };
  for (const auto& c : cases) {
    Args args = {"run", base, "--out", out.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 2) << fmt::format("{}", fmt::join(args, " "));
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  const Outcome help = Run({"run", "--help"});
  EXPECT_NE(help.out.find("--tolerance TOL"), std::string::npos);
  EXPECT_NE(help.out.find("--initial-dt S"), std::string::npos);
  EXPECT_NE(help.out.find("--tolerance-method"), std::string::npos);
}

// ---------------------------------------------------------------- bad input (issue 11, section 2)

TEST_F(RunCommand, AnInitialDtBeyondTheDurationIsRefused) {
  // --initial-dt 100 on a 5 s scene picked dt = 25 s (every run one step, estimated
  // error 0) and reported HxA = 350.6 kN instead of 447.7.
  const fs::path out = root_ / "coarse";
  const Outcome r = Run({"run", kOscillators, "--out", out.string(), "--tolerance", "0.01", "--tolerance-method",
                         "doubling", "--initial-dt", "100"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("'--initial-dt' has value '100'; expected a first step of at most a tenth of the duration 5 s"),
            std::string::npos)
      << r.err;
  // Within the duration but past half the shortest fundamental period (T_A = 0.31 s).
  const Outcome p = Run({"run", kOscillators, "--out", out.string(), "--tolerance", "0.01", "--tolerance-method",
                         "doubling", "--initial-dt", "0.3"});
  EXPECT_EQ(p.code, 2) << p.err;
  EXPECT_NE(p.err.find("half the shortest fundamental period"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RunCommand, LimitsAreOptionsNamedInTheirMessages) {
  // 0.2 s / 0.5 ms = 400 steps.
  const fs::path out = root_ / "limits";
  const Outcome steps = Run({"run", kOscillators, "--out", out.string(), "--duration", "0.2", "--max-steps", "399"});
  EXPECT_EQ(steps.code, 2);
  EXPECT_NE(steps.err.find("two-oscillators.json: field '/analysis/dt'"), std::string::npos) << steps.err;
  EXPECT_NE(steps.err.find("at most 399 steps"), std::string::npos) << steps.err;
  EXPECT_NE(steps.err.find("--max-steps"), std::string::npos) << steps.err;
  EXPECT_EQ(Run({"run", kOscillators, "--out", out.string(), "--duration", "0.2", "--max-steps", "400"}).code, 0);
  const Outcome history =
      Run({"run", kOscillators, "--out", out.string(), "--duration", "0.2", "--max-history-values", "100"});
  EXPECT_EQ(history.code, 2);
  EXPECT_NE(history.err.find("--max-history-values"), std::string::npos) << history.err;
  const Outcome law = Run({"run", kOscillators, "--out", out.string(), "--max-law-segments", "1"});
  EXPECT_EQ(law.code, 0) << law.err;  // the linear law is one segment
}

TEST_F(RunCommand, ModelErrorsNameTheFileAndTheStructure) {
  // A structure without mass was "<api>: field 'structure 'B''": no file, no pointer.
  const std::string scene = SceneWith("/structures/1/nodes/1/mass", json::array({0, 0, 0}), "massless.json");
  const Outcome r = Run({"run", scene, "--out", (root_ / "m").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("massless.json: field '/structures/1'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("<api>"), std::string::npos) << r.err;
}

TEST_F(RunCommand, ANumberBeyondADoubleIsExitTwoWithFileAndField) {
  std::string text = LoadJsonFile(kOscillators).dump();
  const std::string dt = "\"dt\":0.0005";
  ASSERT_NE(text.find(dt), std::string::npos);
  text.replace(text.find(dt), dt.size(), "\"dt\":1e400");
  const fs::path p = root_ / "overflow.json";
  std::ofstream(p) << text;
  const Outcome r = Run({"run", p.string(), "--out", (root_ / "o").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("overflow.json: field '/analysis/dt' has value '1e400'"), std::string::npos) << r.err;
}

}  // namespace run_command_test
}  // namespace abut::cli
