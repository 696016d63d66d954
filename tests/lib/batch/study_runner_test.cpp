// Studies on threads and shards (lib/batch/study_runner.hpp): the rows hold each
// run's peaks exactly as a single run gives them, the database does not depend on
// the number of workers, shards merged equal the whole study, a rerun resumes, a
// failing run is a row, and an invalid task stops the study before any run.
#include "lib/batch/study_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "lib/batch/study_task.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/study_merge.hpp"
#include "lib/studies/run_peaks.hpp"
#include "tests/support/study_results.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace study_runner_test {

namespace fs = std::filesystem;
using nlohmann::json;

class StudyRunnerTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-study-runner-test"};
  const fs::path root_ = folder_.path();
  // Two oscillators for half a second: 2 gaps x 3 contact stiffnesses (a gap of
  // 1 mm pounds, 50 mm does not) and, with `failing`, a divergence limit that stops
  // the second half of the runs.
  Study Write(bool failing = false) {
    json axes = {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.001, 0.05}}},
                 {{"name", "kc"}, {"pointer", "/interfaces/0/pairs/0/normal_law/kc"}, {"values", {2e5, 1e6, 5e6}}}};
    if (failing)
      axes.push_back({{"name", "limit"}, {"pointer", "/analysis/divergence_limit"}, {"values", {1000, 1e-7}}});
    const json study = {{"format", "abut-study-1"},
                        {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                        {"set", {{"/analysis/duration", 0.5}}},
                        {"axes", axes}};
    const fs::path path = root_ / "study.json";
    std::ofstream(path) << study.dump(2);
    return ReadStudyFile(path.string());
  }
  StudyRunSummary Run(const Study& study, const fs::path& dir, int jobs, int shard = 0, int shards = 1) {
    std::ostringstream log;
    return RunStudy(study, dir, {.jobs = jobs, .shard = shard, .shards = shards}, log);
  }
  static std::vector<StudyRow> Timeless(const fs::path& db) { return abut::testing::timelessRows(db); }
};

TEST_F(StudyRunnerTest, RowsHoldThePeaksOfTheSingleRunBitForBit) {
  const Study study = Write();
  const auto summary = Run(study, root_ / "out", 2);
  EXPECT_EQ(summary.ran, 6);
  EXPECT_EQ(summary.failed, 0);
  EXPECT_GT(summary.reuses, 0u);  // runs that differ in laws and gaps share their prepared structures
  const StudyDatabase db = StudyDatabase::OpenExisting(summary.database);
  const auto rows = db.rows();
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    // A fresh, independent run of the task's scene (as `abut run` reads it).
    const Scene scene = ParseScene(study.taskDocument(row.task), "task", study.scene_file.parent_path());
    const auto peaks = runPeaksOf(RunScene(scene));
    for (const auto& p : peaks) {
      std::size_t c = 0;
      while (c < db.columns().size() && db.columns()[c].name != p.name) ++c;
      ASSERT_LT(c, db.columns().size()) << p.name;
      if (p.integer) EXPECT_EQ(std::get<long long>(row.values[c]), static_cast<long long>(p.value)) << p.name;
      else if (std::isnan(p.value)) EXPECT_TRUE(std::holds_alternative<std::monostate>(row.values[c])) << p.name;  // NULL
      else EXPECT_EQ(std::get<double>(row.values[c]), p.value) << p.name << " of task " << row.task;
    }
  }
  // The closer gap pounds, the wide one does not.
  std::size_t impacts = 0;
  while (db.columns()[impacts].name != "AB.impacts") ++impacts;
  EXPECT_GT(std::get<long long>(rows[0].values[impacts]), 0);
  EXPECT_EQ(std::get<long long>(rows[5].values[impacts]), 0);
  EXPECT_TRUE(fs::is_regular_file(summary.csv));
}

// Records read once per worker (lib/io/record_cache.hpp) and models shared: still
// each run's own peaks.
TEST_F(StudyRunnerTest, RecordStudiesHoldThePeaksOfTheSingleRunBitForBit) {
  const std::string records = std::string(ABUT_SHARED_DIR) + "/ground-motions/";
  const json document = {
      {"format", "abut-study-1"},
      {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
      {"set", {{"/analysis/duration", 3.0}, {"/ground_motions/0", {{"type", "at2"}, {"file", records + "TAK000.AT2"}, {"direction", "x"}}}}},
      {"axes",
       {{{"name", "record"}, {"pointer", "/ground_motions/0/file"}, {"values", {records + "TAK000.AT2", records + "ARL360.at2"}}},
        {{"name", "scale"}, {"pointer", "/ground_motions/0/scale"}, {"values", {0.25, 0.5}}}}}};
  std::ofstream(root_ / "records.json") << document.dump();
  const Study study = ReadStudyFile((root_ / "records.json").string());
  const auto summary = Run(study, root_ / "out", 1);
  ASSERT_EQ(summary.ran, 4);
  EXPECT_EQ(summary.failed, 0);
  const StudyDatabase db = StudyDatabase::OpenExisting(summary.database);
  for (const auto& row : db.rows()) {
    const auto peaks = runPeaksOf(RunScene(ParseScene(study.taskDocument(row.task), "task", study.scene_file.parent_path())));
    for (const auto& p : peaks) {
      std::size_t c = 0;
      while (db.columns()[c].name != p.name) ++c;
      if (std::isnan(p.value)) EXPECT_TRUE(std::holds_alternative<std::monostate>(row.values[c])) << p.name;  // NULL
      else if (!p.integer) EXPECT_EQ(std::get<double>(row.values[c]), p.value) << p.name << " of task " << row.task;
    }
  }
}

TEST_F(StudyRunnerTest, TheDatabaseDoesNotDependOnTheNumberOfWorkers) {
  const Study study = Write();
  const auto one = Run(study, root_ / "one", 1), two = Run(study, root_ / "two", 2), four = Run(study, root_ / "four", 4);
  EXPECT_EQ(Timeless(one.database), Timeless(two.database));
  EXPECT_EQ(Timeless(one.database), Timeless(four.database));
}

TEST_F(StudyRunnerTest, ShardsMergedEqualTheWholeStudy) {
  const Study study = Write();
  const auto whole = Run(study, root_ / "whole", 1);
  std::vector<fs::path> shards;
  for (int k = 0; k < 3; ++k) {
    const auto s = Run(study, root_ / "shards", 1, k, 3);
    EXPECT_EQ(s.ran, 2);
    EXPECT_EQ(s.database.filename(), fmt::format("study-shard-{}-of-3.sqlite", k));
    shards.push_back(s.database);
  }
  const auto merged = MergeStudyDatabases(shards, root_ / "merged.sqlite");
  EXPECT_EQ(merged.rows, 6);
  EXPECT_TRUE(merged.missing.empty());
  EXPECT_EQ(Timeless(root_ / "merged.sqlite"), Timeless(whole.database));
}

TEST_F(StudyRunnerTest, ARerunResumesAndAnotherStudyIsRefused) {
  const Study study = Write();
  const fs::path dir = root_ / "out";
  (void)Run(study, dir, 1, 1, 2);  // half of the tasks, as a shard, then the whole study in another folder
  const auto first = Run(study, root_ / "whole", 2);
  const auto again = Run(study, root_ / "whole", 2);
  EXPECT_EQ(again.skipped, 6);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(Timeless(first.database), Timeless(again.database));
  // A different study in the same folder is an error naming the database, not a mix.
  const Study other = Write(true);
  try {
    (void)Run(other, root_ / "whole", 1);
    ADD_FAILURE() << "a different study was run into the folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("study.sqlite"), std::string::npos) << e.what();
  }
}

TEST_F(StudyRunnerTest, AFailedRunIsARowWithItsMessage) {
  const Study study = Write(true);
  const auto summary = Run(study, root_ / "out", 2);
  EXPECT_EQ(summary.ran, 12);
  EXPECT_EQ(summary.failed, 6);
  const StudyDatabase db = StudyDatabase::OpenExisting(summary.database);
  std::size_t status = 0;
  while (db.columns()[status].name != "status") ++status;
  for (const auto& row : db.rows()) {
    const bool fails = row.task % 2 == 1;  // the last axis varies fastest
    EXPECT_EQ(std::get<std::string>(row.values[status]), fails ? "failed" : "ok") << row.task;
    if (fails) {
      EXPECT_NE(std::get<std::string>(row.values[status + 1]).find("diverg"), std::string::npos);
      EXPECT_TRUE(std::holds_alternative<std::monostate>(row.values[status + 4]));  // no peaks
    }
  }
}

TEST_F(StudyRunnerTest, AnInvalidTaskStopsTheStudyBeforeAnyRun) {
  json study = {{"format", "abut-study-1"},
                {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                {"axes", {{{"name", "dt"}, {"pointer", "/analysis/dt"}, {"values", {0.001, -1, 0.002}}}}}};
  std::ofstream(root_ / "bad.json") << study.dump();
  const Study s = ReadStudyFile((root_ / "bad.json").string());
  try {
    (void)Run(s, root_ / "out", 2);
    ADD_FAILURE() << "an invalid task was run";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/analysis/dt");
    EXPECT_NE(std::string(e.what()).find("task 1 (dt = -1)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 of the study's 3 tasks"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

}  // namespace study_runner_test
}  // namespace abut
