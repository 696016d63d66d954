// The plan of a study (lib/batch/study_plan.hpp) and its rows (lib/batch/study_rows.hpp):
// the columns in order with their kinds, the union of the tasks' peak columns, and
// a result turned into a row (axis cells, status, NULL for what a run lacks).
#include "lib/batch/study_plan.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "lib/batch/study_rows.hpp"
#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace study_plan_test {

namespace fs = std::filesystem;
using nlohmann::json;

Study WriteStudy(const json& axes, const std::string& name, const json& set = json::object()) {
  const abut::testing::TempFolder dir("abut-study-plan-test");
  const fs::path path = dir / (name + ".json");
  std::ofstream(path) << json{{"format", "abut-study-1"},
                              {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                              {"set", set},
                              {"axes", axes}}
                             .dump();
  Study s = ReadStudyFile(path.string());
  return s;
}

std::vector<std::string> taskNames(const StudyPlan& plan) {
  std::vector<std::string> names;
  for (const auto& c : plan.columns) names.push_back(c.name);
  return names;
}

TEST(StudyPlan, ColumnsAreAxesStatusTimesThenPeaksWithTheirKinds) {
  const Study s = WriteStudy({{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.01}}},
                              {{"name", "solver"}, {"pointer", "/analysis/lcp_solver"}, {"values", {"lemke", "bpp"}}},
                              {{"name", "coupled"}, {"pointer", "/coupled"}, {"values", {true, false}}}},
                             "kinds");
  const StudyPlan plan = PlanStudy(s, 2);
  const std::vector<std::string> expected = {"gap", "solver", "coupled", "status", "message", "wall_s", "analysis_s",
                                             "A.Hx", "A.Hy", "A.Mz", "A.Ux", "A.Uy", "A.Rz",
                                             "B.Hx", "B.Hy", "B.Mz", "B.Ux", "B.Uy", "B.Rz",
                                             "AB.N", "AB.T", "AB.penetration", "AB.impacts", "AB.contact_time",
                                             "AB.impulse", "AB.fracture_time"};
  EXPECT_EQ(taskNames(plan), expected);
  EXPECT_EQ(plan.first_peak, 7u);
  EXPECT_EQ(plan.columns[0].kind, StudyColumn::Kind::kReal);
  EXPECT_EQ(plan.columns[1].kind, StudyColumn::Kind::kText);
  EXPECT_EQ(plan.columns[2].kind, StudyColumn::Kind::kText);  // booleans as JSON text
  EXPECT_EQ(plan.columns[22].kind, StudyColumn::Kind::kInteger);
  EXPECT_EQ(axisCell(json(0.01), StudyColumn::Kind::kReal), StudyValue(0.01));
  EXPECT_EQ(axisCell(json("bpp"), StudyColumn::Kind::kText), StudyValue(std::string("bpp")));
  EXPECT_EQ(axisCell(json{{"type", "linear"}}, StudyColumn::Kind::kText), StudyValue(std::string(R"({"type":"linear"})")));
}

TEST(StudyPlan, PeakColumnsAreTheUnionOverTheTasks) {
  // A second interface, replaced per task by one whose pair has another name.
  const json base = json::parse(std::ifstream(fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"))["interfaces"][0];
  json second = base, third = base;
  second["name"] = "AB2", second["pairs"][0]["name"] = "AB2";
  third["name"] = "AB3", third["pairs"][0]["name"] = "AB3";
  const json set = {{"/interfaces", {base, second}}};
  const auto names = taskNames(PlanStudy(
      WriteStudy({{{"name", "second"}, {"pointer", "/interfaces/1"}, {"values", {second, third}}}}, "union", set), 1));
  for (const char* pair : {"AB.N", "AB2.N", "AB3.N"}) EXPECT_EQ(std::count(names.begin(), names.end(), pair), 1) << pair;
  EXPECT_LT(std::find(names.begin(), names.end(), "AB2.N"), std::find(names.begin(), names.end(), "AB3.N"));
  // An interface that is null is no scene: refused before any run, naming the task.
  try {
    (void)PlanStudy(WriteStudy({{{"name", "second"}, {"pointer", "/interfaces/1"}, {"values", {second, nullptr}}}},
                               "null", set),
                    1);
    ADD_FAILURE() << "a null interface was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task 1"), std::string::npos) << e.what();
    EXPECT_EQ(e.field(), "/interfaces/1");
  }
}

TEST(StudyRows, AResultBecomesARowAndWhatARunLacksIsNull) {
  const Study s = WriteStudy({{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.01}}}}, "rows");
  const StudyPlan plan = PlanStudy(s, 1);
  StudyTaskResult ok{1, true, "", 0.25, 0.2, {{"A.Hx", 12.5, false}, {"AB.impacts", 3, true}}};
  const StudyRow row = studyRowOf(ok, s, plan);
  EXPECT_EQ(row.task, 1);
  ASSERT_EQ(row.values.size(), plan.columns.size());
  EXPECT_EQ(row.values[0], StudyValue(0.01));
  EXPECT_EQ(row.values[1], StudyValue(std::string("ok")));
  EXPECT_EQ(row.values[3], StudyValue(0.25));
  EXPECT_EQ(row.values[4], StudyValue(0.2));
  EXPECT_EQ(row.values[5], StudyValue(12.5));  // A.Hx
  EXPECT_TRUE(std::holds_alternative<std::monostate>(row.values[6]));  // A.Hy: not in this result
  const auto impacts = std::find_if(plan.columns.begin(), plan.columns.end(), [](const auto& c) { return c.name == "AB.impacts"; });
  EXPECT_EQ(row.values[static_cast<std::size_t>(impacts - plan.columns.begin())], StudyValue(3LL));
  const StudyRow failed = studyRowOf({0, false, "step diverged", 0.1, 0.0, {}}, s, plan);
  EXPECT_EQ(failed.values[1], StudyValue(std::string("failed")));
  EXPECT_EQ(failed.values[2], StudyValue(std::string("step diverged")));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(failed.values[4]));  // no analysis time
  EXPECT_THROW((void)studyRowOf({0, true, "", 0, 0, {{"nowhere.Hx", 1, false}}}, s, plan), LogicError);
}

}  // namespace study_plan_test
}  // namespace abut
