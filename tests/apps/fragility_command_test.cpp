// `abut fragility` end to end (apps/cli/fragility_command.cpp): a real study of the
// two oscillators (ground-motion frequency as the record, amplitude as the intensity),
// fitted as stripes and as IDA; the printed fit is the fit of the study's own counts
// and crossings; --out writes the same JSON; bad input exits 2 naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lib/io/study_database.hpp"
#include "lib/studies/fragility_fit.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace fragility_command_test {

namespace fs = std::filesystem;
using nlohmann::json;

class FragilityCommandTest : public testing::CliTest {
 protected:
  FragilityCommandTest() : CliTest("abut-fragility-command-test") {}

  void SetUp() override {
    const json study = {
        {"format", "abut-study-1"},
        {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
        {"set", {{"/analysis/duration", 2.0}}},
        {"axes",
         {{{"name", "omega"}, {"pointer", "/ground_motions/0/omega"}, {"values", {9, 11, 12.566, 15, 19}}},
          {{"name", "u0"}, {"pointer", "/ground_motions/0/u0"}, {"values", {0.002, 0.004, 0.006, 0.01, 0.016}}}}}};
    std::ofstream(root_ / "study.json") << study.dump();
    const auto r = Run({"study", (root_ / "study.json").string(), "--out", dir(), "--no-progress"});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  std::string dir() const { return (root_ / "out").string(); }

  // (omega, u0, A.Ux) of every run, read back from the database.
  std::vector<std::array<double, 3>> ReadRuns() {
    const StudyDatabase db = StudyDatabase::OpenExisting(root_ / "out" / "study.sqlite");
    std::size_t ux = 0;
    while (db.columns()[ux].name != "A.Ux") ++ux;
    std::vector<std::array<double, 3>> runs;
    for (const auto& row : db.rows())
      runs.push_back({std::get<double>(row.values[0]), std::get<double>(row.values[1]),
                      std::get<double>(row.values[ux])});
    return runs;
  }
};

TEST_F(FragilityCommandTest, StripesFitTheStudysCounts) {
  const auto r = Run({"fragility", dir(), "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0", "--record",
                      "omega", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  std::map<double, FragilityStripe> stripes;
  for (const auto& [omega, u0, ux] : ReadRuns()) {
    auto& s = stripes[u0];
    s.intensity = u0, ++s.runs, s.exceeded += ux >= 0.004;
  }
  std::vector<FragilityStripe> list;
  for (const auto& [u0, s] : stripes) list.push_back(s);
  const auto f = fitStripes(list);
  EXPECT_EQ(j["method"], "stripes");
  EXPECT_EQ(j["n_runs"], 25);
  EXPECT_DOUBLE_EQ(j["median"].get<double>(), f.median);
  EXPECT_DOUBLE_EQ(j["beta"].get<double>(), f.beta);
  ASSERT_EQ(j["stripes"].size(), 5u);
  EXPECT_EQ(j["stripes"][2]["exceeded"], list[2].exceeded);
  // The fit is not trivial: some stripe is mixed.
  EXPECT_TRUE(std::any_of(list.begin(), list.end(), [](const auto& s) { return s.exceeded > 0 && s.exceeded < s.runs; }));
}

TEST_F(FragilityCommandTest, IdaFitsTheFirstCrossingsOfEachRecord) {
  const fs::path out = root_ / "fit";
  const auto r = Run({"fragility", dir(), "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0", "--record",
                      "omega", "--method", "ida", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j, json::parse(std::ifstream(out / "fragility.json")));
  // The crossings by hand: the curve from the origin through the runs by u0.
  std::map<double, std::vector<std::pair<double, double>>> curves;
  for (const auto& [omega, u0, ux] : ReadRuns()) curves[omega].emplace_back(u0, ux);
  std::vector<LimitIntensity> limits;
  for (auto& [omega, points] : curves) {
    std::sort(points.begin(), points.end());
    LimitIntensity l{points.back().first, false};
    double x0 = 0, m0 = 0;
    for (const auto& [x, m] : points) {
      if (m >= 0.004) {
        l = {x0 + (0.004 - m0) * (x - x0) / (m - m0), true};
        break;
      }
      x0 = x, m0 = m;
    }
    limits.push_back(l);
  }
  ASSERT_EQ(j["records"].size(), limits.size());
  for (std::size_t k = 0; k < limits.size(); ++k) {
    EXPECT_NEAR(j["records"][k]["limit_intensity"].get<double>(), limits[k].intensity, 1e-15);
    EXPECT_EQ(j["records"][k]["reached"].get<bool>(), limits[k].reached);
  }
  const auto f = fitLimitIntensities(limits);
  EXPECT_DOUBLE_EQ(j["median"].get<double>(), f.median);
  EXPECT_DOUBLE_EQ(j["beta"].get<double>(), f.beta);
  EXPECT_EQ(j["interval_method"], f.interval_method);
}

TEST_F(FragilityCommandTest, BadInputExitsTwoNamingTheOption) {
  const auto expect = [&](const Args& args, const std::string& named) {
    Args all = {"fragility"};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = Run(all);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  };
  const std::string d = dir();
  expect({d, "--measure", "A.Ux", "--intensity", "u0"}, "'--limit' has value '(missing)'");
  expect({d, "--measure", "A.Ux", "--limit", "-1", "--intensity", "u0"}, "'--limit' has value '-1'");
  expect({d, "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0", "--method", "ida"}, "'--record'");
  expect({d, "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0"}, "field 'omega'");
  expect({d, "--measure", "A.Ux", "--limit", "9", "--intensity", "u0", "--record", "omega", "--method", "ida"},
         "no record of 5 reaches the limit");
  expect({d, "--measure", "A.Uq", "--limit", "0.004", "--intensity", "u0"}, "'--measure' has value 'A.Uq'");
  expect({(root_ / "nothing").string(), "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0"}, "study.sqlite");
  expect({d, "--measure", "A.Ux", "--limit", "0.004", "--intensity", "u0", "--where", "omega"}, "AXIS=VALUE");
}

}  // namespace fragility_command_test
}  // namespace abut::cli
