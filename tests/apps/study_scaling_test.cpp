// A study over target intensities (docs/study-format.md): an axis on
// /ground_motions/0/scale_to/sa with the target at structure A's T1; the rows carry
// ground0.scale_factor, .pga and .target, the target hit and the factor proportional
// to it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <variant>

#include "lib/io/study_database.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace study_scaling_test {

namespace fs = std::filesystem;
using nlohmann::json;

class StudyScalingTest : public testing::CliTest {
 protected:
  StudyScalingTest() : CliTest("abut-study-scaling-test") {}
};

TEST_F(StudyScalingTest, RowsCarryTheScaleFactorAndTheTarget) {
  const std::string record = std::string(ABUT_SHARED_DIR) + "/ground-motions/elCentro.AT2";
  const fs::path study = root_ / "study.json";
  std::ofstream(study) << json{{"format", "abut-study-1"},
                               {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                               {"set",
                                {{"/analysis/duration", 0.5},
                                 {"/ground_motions/0",
                                  {{"type", "at2"},
                                   {"file", record},
                                   {"direction", "x"},
                                   {"scale_to", {{"sa", 1.0}, {"period", {{"structure", "A"}}}}}}}}},
                               {"axes", {{{"name", "sa"}, {"pointer", "/ground_motions/0/scale_to/sa"}, {"values", {1.5, 3.0}}}}}}
                              .dump();
  const auto r = Run({"study", study.string(), "--out", (root_ / "out").string(), "--jobs", "1", "--no-progress"});
  ASSERT_EQ(r.code, 0) << r.err;
  const StudyDatabase db = StudyDatabase::OpenExisting(root_ / "out" / "study.sqlite");
  const auto value = [&](const StudyRow& row, const std::string& name) {
    for (std::size_t c = 0; c < db.columns().size(); ++c)
      if (db.columns()[c].name == name) return std::get<double>(row.values[c]);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  const auto rows = db.rows();
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) EXPECT_EQ(value(row, "ground0.target"), value(row, "sa"));
  EXPECT_NEAR(value(rows[1], "ground0.scale_factor"), 2.0 * value(rows[0], "ground0.scale_factor"),
              1e-12 * value(rows[1], "ground0.scale_factor"));
  EXPECT_NEAR(value(rows[1], "ground0.pga"), 2.0 * value(rows[0], "ground0.pga"), 1e-12 * value(rows[1], "ground0.pga"));
  EXPECT_GT(value(rows[0], "ground0.scale_factor"), 0.0);
  // A bad target is found before any run: exit 2 naming the study, the task and the field.
  json bad = json::parse(std::ifstream(study));
  bad["axes"][0]["values"] = {1.5, -3.0};
  std::ofstream(root_ / "bad.json") << bad.dump();
  const auto b = Run({"study", (root_ / "bad.json").string(), "--out", (root_ / "bad").string(), "--no-progress"});
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("/ground_motions/0/scale_to/sa"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("-3"), std::string::npos) << b.err;
}

}  // namespace study_scaling_test
}  // namespace abut::cli
