// `abut design` end to end (apps/cli/design_command.cpp, lib/batch/interface_design.hpp):
// the smallest gap without any impact is the uncoupled runs' largest approach (an
// independent computation: above it the buildings never touch, below they do),
// a minimisation never reports worse than what it evaluated, every evaluation is a
// study folder, and bad design files exit 2 naming the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lib/io/gnuplot.hpp"
#include "lib/io/study_database.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace design_command_test {

namespace fs = std::filesystem;
using nlohmann::json;

class DesignCommandTest : public testing::CliTest {
 protected:
  DesignCommandTest() : CliTest("abut-design-command-test") {}

  fs::path Write(const json& design) {
    const json file = {{"format", "abut-study-1"},
                       {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                       {"set", {{"/analysis/duration", 2.0}}},
                       {"axes", {{{"name", "omega"}, {"pointer", "/ground_motions/0/omega"}, {"values", {9, 12.566, 15}}}}},
                       {"design", design}};
    const fs::path path = root_ / "design.json";
    std::ofstream(path) << file.dump(2);
    return path;
  }
  static json Gap(double high = 0.03) {
    return {{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"range", {0.0, high}}};
  }
};

TEST_F(DesignCommandTest, SmallestGapWithoutImpactsIsTheUncoupledLargestApproach) {
  const fs::path file = Write({{"variable", Gap()}, {"measure", "AB.impacts"}, {"goal", "below"}, {"limit", 0},
                               {"tolerance", 1e-6}, {"scan", 7}});
  const auto r = Run({"design", file.string(), "--out", (root_ / "out").string(), "--json", "--jobs", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j, json::parse(std::ifstream(root_ / "out" / "design.json")));
  if (GnuplotPlotter(nullptr).available()) EXPECT_TRUE(fs::is_regular_file(root_ / "out" / "design.png"));
  const double design = j["value"].get<double>(), exact = j["code_rules"]["no_contact_uncoupled"].get<double>();
  EXPECT_GT(exact, 0.01);
  EXPECT_NEAR(design, exact, 1e-6);  // the bisection's tolerance
  EXPECT_GE(design, exact);          // the design itself has no impact
  EXPECT_EQ(j["response"], 0);
  // The code rules bracket nothing in particular, but ABS >= SRSS >= DDC.
  EXPECT_GE(j["code_rules"]["abs"].get<double>(), j["code_rules"]["srss"].get<double>());
  EXPECT_GE(j["code_rules"]["srss"].get<double>(), j["code_rules"]["ddc"].get<double>());
  // Every evaluation is a study of 3 runs in its own folder.
  for (const auto& e : j["evaluations"]) {
    EXPECT_EQ(e["runs"], 3);
    EXPECT_EQ(StudyDatabase::OpenExisting(root_ / "out" / e["folder"].get<std::string>() / "study.sqlite").rowCount(), 3);
  }
}

TEST_F(DesignCommandTest, MinimiseReportsTheBestValueItEvaluated) {
  const fs::path file = Write({{"variable", Gap(0.02)}, {"measure", "B.Ux"}, {"goal", "minimise"}, {"tolerance", 1e-4}});
  const auto r = Run({"design", file.string(), "--out", (root_ / "min").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  double best = 1e300, at = 0;
  for (const auto& e : j["evaluations"])
    if (e["response"].get<double>() < best) best = e["response"].get<double>(), at = e["value"].get<double>();
  EXPECT_EQ(j["response"].get<double>(), best);
  EXPECT_EQ(j["value"].get<double>(), at);
  EXPECT_GT(j["evaluations"].size(), 9u);  // the scan and the minimiser
}

TEST_F(DesignCommandTest, NoValueInTheRangeIsExitOneAndBadFilesExitTwo) {
  const fs::path none = Write({{"variable", Gap(0.01)}, {"measure", "AB.impacts"}, {"goal", "below"}, {"limit", 0}});
  const auto r = Run({"design", none.string(), "--out", (root_ / "none").string()});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("no value in [0, 0.01] keeps AB.impacts <= 0"), std::string::npos) << r.out;

  const auto expect = [&](const json& design, const std::string& named) {
    const auto e = Run({"design", Write(design).string(), "--out", (root_ / "bad").string()});
    EXPECT_EQ(e.code, 2) << e.out;
    EXPECT_NE(e.err.find(named), std::string::npos) << e.err;
  };
  json bad_range = Gap();
  bad_range["range"] = {0.02, 0.01};
  expect({{"variable", bad_range}, {"measure", "A.Ux"}, {"goal", "minimise"}}, "/design/variable/range");
  json axis_name = Gap();
  axis_name["name"] = "omega";
  expect({{"variable", axis_name}, {"measure", "A.Ux"}, {"goal", "minimise"}}, "/design/variable/name");
  expect({{"variable", Gap()}, {"measure", "A.Ux"}, {"goal", "below"}}, "/design/limit");
  expect({{"variable", Gap()}, {"measure", "A.Ux"}, {"goal", "up"}}, "/design/goal");
  expect({{"variable", Gap()}, {"measure", "A.Uq"}, {"goal", "minimise"}, {"scan", 2}}, "/design/measure");
  expect({{"variable", Gap()}, {"measure", "A.Ux"}, {"goal", "minimise"}, {"tolerance", 1}}, "/design/tolerance");
}

}  // namespace design_command_test
}  // namespace abut::cli
