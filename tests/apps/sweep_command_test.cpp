// `abut sweep` (apps/cli/sweep_command.cpp) on the scenes README.md says it works
// for: the shipped two oscillators (damping per structure) and a row whose pairs
// sit at intermediate floors (scenes/row-of-three.json); its output target is
// checked before the sweep runs, and a coarse step is warned about.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/command.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace sweep_command_test {

namespace fs = std::filesystem;
const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

class SweepCli : public testing::CliTest {
 protected:
  SweepCli() : CliTest("abut-sweep-command-test") {}
  static nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }
};

TEST_F(SweepCli, WorksOnTheShippedTwoOscillators) {
  const fs::path out = root_ / "osc";
  const Outcome r = Run({"sweep", kScenes + "two-oscillators.json", "--gap", "0:0.01:0.005", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = ReadJson(out / "summary.json");
  const auto& p = s["gap_sweep"]["separation"]["pairs"].at(0);
  EXPECT_NEAR(p["zeta_a"].get<double>(), 0.05, 1e-12);  // Rayleigh alpha = 2 zeta omega per structure
  EXPECT_NEAR(p["zeta_b"].get<double>(), 0.05, 1e-12);
  EXPECT_TRUE(s["warnings"].empty());
}

TEST_F(SweepCli, WorksWithPairsAtIntermediateFloorsAndWarnsOfACoarseStep) {
  const fs::path out = root_ / "row";
  ::testing::internal::CaptureStderr();  // the log (spdlog) writes to the process's stderr
  const Outcome r = Run({"sweep", kScenes + "row-of-three.json", "--gap", "0:0.004:0.004", "--out", out.string()});
  const std::string log = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = ReadJson(out / "summary.json");
  const auto& pairs = s["gap_sweep"]["separation"]["pairs"];
  ASSERT_EQ(pairs.size(), 8u);
  for (const auto& p : pairs) EXPECT_GT(p["u_a"].get<double>(), 0.0) << p["pair"];
  // dt = 5 ms is coarse for these contacts and the shortest mode
  // (lib/scene/step_size_check.hpp): said, not silent.
  ASSERT_EQ(s["warnings"].size(), 2u);
  EXPECT_NE(s["warnings"][0].get<std::string>().find("coarse for the contacts"), std::string::npos);
  EXPECT_NE(log.find("coarse for the contacts"), std::string::npos) << log;
  EXPECT_NE(s["warnings"][1].get<std::string>().find("coarse for the shortest mode: structure 'B3'"),
            std::string::npos);
}

TEST_F(SweepCli, AnUnusableOutputIsExitTwoBeforeTheSweep) {
  std::ofstream(root_ / "plain-file") << "x";
  for (const fs::path& bad : {root_ / "plain-file", root_ / "plain-file" / "sub"}) {
    const Outcome r = Run({"sweep", kScenes + "two-oscillators.json", "--gap", "0:0.01:0.005", "--out", bad.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // nothing computed, nothing printed
  }
}

}  // namespace sweep_command_test
}  // namespace abut::cli
