// `abut ida` end to end (apps/cli/ida_command.cpp, lib/batch/ida_tracing.hpp): hunt and
// fill bracket every curve's limit intensity by its own runs, the bracket halves with
// each fill, all runs are one study that `abut fragility --method ida` reads (its limit
// intensities inside the brackets), and bad IDA files exit 2 naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lib/io/study_database.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace ida_command_test {

namespace fs = std::filesystem;
using nlohmann::json;

class IdaCommandTest : public testing::CliTest {
 protected:
  IdaCommandTest() : CliTest("abut-ida-command-test") {}

  fs::path Write(const json& ida) {
    const json file = {{"format", "abut-study-1"},
                       {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                       {"set", {{"/analysis/duration", 2.0}}},
                       {"axes", {{{"name", "omega"}, {"pointer", "/ground_motions/0/omega"}, {"values", {9, 12.566, 15}}}}},
                       {"ida", ida}};
    const fs::path path = root_ / "ida.json";
    std::ofstream(path) << file.dump(2);
    return path;
  }
  static json Spec(int fill = 4) {
    return {{"intensity", {{"name", "u0"}, {"pointer", "/ground_motions/0/u0"}, {"first", 0.002}, {"step", 0.002},
                           {"growth", 1.5}, {"max", 0.05}}},
            {"limit", {{"measure", "A.Ux"}, {"value", 0.005}}},
            {"fill", fill}};
  }
};

TEST_F(IdaCommandTest, HuntAndFillBracketEachCurveAndFeedTheFragility) {
  const auto r = Run({"ida", Write(Spec()).string(), "--out", (root_ / "out").string(), "--json", "--jobs", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["curves"].size(), 3u);
  int runs = 0;
  for (const auto& c : j["curves"]) {
    ASSERT_TRUE(c["reached"].get<bool>()) << c["curve"];
    const double below = c["below"].get<double>(), above = c["above"].get<double>();
    // The bracket is the curve's own evidence: below the limit at `below`, at or above it at `above`.
    bool below_seen = below == 0.0, above_seen = false;
    double hunt_width = 0.0, last_hunt = 0.0;
    for (const auto& p : c["points"]) {
      const double x = p[0].get<double>(), m = p[1].get<double>();
      if (x == below) below_seen = below_seen || m < 0.005;
      if (x == above) above_seen = m >= 0.005;
      if (hunt_width == 0.0 && m >= 0.005) hunt_width = x - last_hunt;  // the hunt's last step
      if (hunt_width == 0.0) last_hunt = x;
    }
    EXPECT_TRUE(below_seen && above_seen) << c["curve"];
    // Four fills halve the hunt's bracket four times.
    EXPECT_NEAR(above - below, hunt_width / 16.0, 1e-12) << c["curve"];
    runs += static_cast<int>(c["points"].size());
  }
  EXPECT_EQ(j["runs"], runs);
  EXPECT_EQ(StudyDatabase::OpenExisting(root_ / "out" / "study.sqlite").rowCount(), runs);

  const auto f = Run({"fragility", (root_ / "out").string(), "--method", "ida", "--record", "omega", "--intensity",
                      "u0", "--measure", "A.Ux", "--limit", "0.005", "--json"});
  ASSERT_EQ(f.code, 0) << f.err;
  const json fj = json::parse(f.out);
  ASSERT_EQ(fj["records"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const double x = fj["records"][k]["limit_intensity"].get<double>();
    EXPECT_GE(x, j["curves"][k]["below"].get<double>());
    EXPECT_LE(x, j["curves"][k]["above"].get<double>());
  }
  // A second IDA into the same folder is refused (its study.sqlite would mix).
  EXPECT_EQ(Run({"ida", Write(Spec()).string(), "--out", (root_ / "out").string()}).code, 2);
}

TEST_F(IdaCommandTest, ACurveThatNeverReachesTheLimitIsCensoredAtItsLastIntensity) {
  json spec = Spec();
  spec["limit"]["value"] = 10.0;  // 10 m: never
  spec["intensity"]["max"] = 0.01;
  const auto r = Run({"ida", Write(spec).string(), "--out", (root_ / "out").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& c : json::parse(r.out)["curves"]) {
    EXPECT_FALSE(c["reached"].get<bool>());
    EXPECT_LE(c["points"].back()[0].get<double>(), 0.01 * (1 + 1e-12));
    EXPECT_EQ(c["points"].size(), 3u);  // 0.002, 0.004, 0.007 (the next, 0.0115, passes max)
  }
}

TEST_F(IdaCommandTest, BadIdaFilesExitTwoNamingTheField) {
  const auto expect = [&](const json& spec, const std::string& named) {
    const auto e = Run({"ida", Write(spec).string(), "--out", (root_ / "bad").string()});
    EXPECT_EQ(e.code, 2) << e.out;
    EXPECT_NE(e.err.find(named), std::string::npos) << e.err;
  };
  json s = Spec();
  s["intensity"]["growth"] = 0.5;
  expect(s, "/ida/intensity/growth");
  s = Spec();
  s["intensity"]["first"] = 0;
  expect(s, "/ida/intensity/first");
  s = Spec();
  s["intensity"]["name"] = "omega";
  expect(s, "/ida/intensity/name");
  s = Spec();
  s.erase("limit");
  expect(s, "/ida/limit");
  s = Spec();
  s["limit"]["measure"] = "A.Uq";
  expect(s, "/ida/limit/measure");
  s = Spec();
  s["fill"] = 99;
  expect(s, "/ida/fill");
}

}  // namespace ida_command_test
}  // namespace abut::cli
