// MergeStudyDatabases (lib/io/study_merge.hpp): shards of one study join into
// the database a single process would have written; shards of other studies, a
// shard given twice and an existing output are refused, naming file and field;
// missing tasks are reported; nothing half-written is left.
#include "lib/io/study_merge.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/io/study_database.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::io {
namespace study_merge_test {

namespace fs = std::filesystem;
using Kind = StudyColumn::Kind;

class StudyMergeTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-study-merge-test"};
  const fs::path dir_ = folder_.path();

  static constexpr long long kTasks = 30;
  static StudyIdentity identity(int shard, int shards) {
    StudyIdentity id;
    id.study_file = "gap.json";
    id.study_text = "{}";
    id.study_hash = "aa11";
    id.scene_hash = "bb22";
    id.abut_version = "0.1.0";
    id.task_count = kTasks;
    id.shard = shard;
    id.shards = shards;
    return id;
  }
  static std::vector<StudyColumn> columns() {
    return {{"gap", Kind::kReal}, {"A.Hx", Kind::kReal}, {"impacts", Kind::kInteger}, {"message", Kind::kText}};
  }
  static StudyRow row(long long t) {
    return {t,
            {0.001 * static_cast<double>(t), -0.0 + 1.0 / (3.0 + static_cast<double>(t)), t % 4,
             t % 5 == 0 ? StudyValue(std::monostate{}) : StudyValue(fmt::format("run {}, \"ok\"", t))}};
  }
  // Shard `shard` of `shards` with its tasks, except those in `skip`.
  fs::path WriteShard(int shard, int shards, const std::vector<long long>& skip = {}, StudyIdentity id = identity(0, 1),
                      std::vector<StudyColumn> cols = columns()) {
    id.shard = shard;
    id.shards = shards;
    const fs::path path = dir_ / fmt::format("shard-{}-of-{}-{}.sqlite", shard, shards, files_++);
    StudyDatabase db = StudyDatabase::Open(path, id, cols);
    std::vector<StudyRow> rows;
    for (long long t = shard; t < id.task_count; t += shards)
      if (std::find(skip.begin(), skip.end(), t) == skip.end()) rows.push_back(row(t));
    db.InsertMany(rows);
    return path;
  }
  std::size_t fileCount(const fs::path& dir) const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  int files_ = 0;
};

TEST_F(StudyMergeTest, ThreeShardsMergeIntoWhatOneProcessWrites) {
  const fs::path single = WriteShard(0, 1);
  const std::vector<fs::path> shards{WriteShard(2, 3), WriteShard(0, 3), WriteShard(1, 3)};
  const fs::path out = dir_ / "merged" / "study.sqlite";
  const MergeSummary summary = MergeStudyDatabases(shards, out);
  EXPECT_EQ(summary.rows, kTasks);
  EXPECT_EQ(summary.task_count, kTasks);
  EXPECT_TRUE(summary.missing.empty());
  EXPECT_EQ(summary.inputs, shards);
  EXPECT_EQ(summary.database, out);
  EXPECT_EQ(summary.csv, dir_ / "merged" / "runs.csv");
  EXPECT_EQ(studyCsvPath(dir_ / "study-shard-1-of-4.sqlite"), dir_ / "runs-shard-1-of-4.csv");
  EXPECT_EQ(studyCsvPath(dir_ / "other.db"), dir_ / "other.csv");

  StudyDatabase merged = StudyDatabase::OpenExisting(out);
  StudyDatabase reference = StudyDatabase::OpenExisting(single);
  EXPECT_EQ(merged.rows(), reference.rows());
  EXPECT_EQ(merged.columns(), reference.columns());
  EXPECT_EQ(merged.identity(), identity(0, 1));
  EXPECT_EQ(merged.connection().integrityCheck(), "ok");
  EXPECT_EQ(Read(summary.csv), reference.csv());
  merged.Close();
  // Only the database and its CSV: no temporary file, no WAL left.
  EXPECT_EQ(fileCount(out.parent_path()), 2u);
  // The merged database is the study's (shard 0 of 1): a study resumes on it.
  EXPECT_EQ(StudyDatabase::Open(out, identity(0, 1), columns()).finishedTasks().size(), static_cast<size_t>(kTasks));
}

TEST_F(StudyMergeTest, MissingTasksAreReported) {
  const std::vector<fs::path> shards{WriteShard(0, 3, {3, 27}), WriteShard(2, 3, {2})};  // shard 1 absent
  const fs::path out = dir_ / "merged.sqlite";
  const MergeSummary summary = MergeStudyDatabases(shards, out);
  std::vector<long long> missing{2, 3, 27};
  for (long long t = 1; t < kTasks; t += 3) missing.push_back(t);
  std::sort(missing.begin(), missing.end());
  EXPECT_EQ(summary.missing, missing);
  EXPECT_EQ(summary.rows, kTasks - static_cast<long long>(missing.size()));
  StudyDatabase merged = StudyDatabase::OpenExisting(out);
  EXPECT_EQ(merged.rowCount(), summary.rows);
  std::vector<long long> expected;
  for (long long t = 0; t < kTasks; ++t)
    if (!std::binary_search(missing.begin(), missing.end(), t)) expected.push_back(t);
  EXPECT_EQ(merged.finishedTasks(), expected);
}

TEST_F(StudyMergeTest, ShardsOfAnotherStudyAreRefused) {
  const fs::path good = WriteShard(0, 2);
  const auto expectRefused = [&](const fs::path& bad, const std::string& field) {
    const fs::path out = dir_ / fmt::format("out-{}.sqlite", field);
    try {
      (void)MergeStudyDatabases({good, bad}, out);
      ADD_FAILURE() << field << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), bad.string()) << e.what();
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_NE(std::string(e.what()).find(good.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(studyCsvPath(out)));
  };
  StudyIdentity other = identity(0, 1);
  other.study_hash = "aa12";
  expectRefused(WriteShard(1, 2, {}, other), "study_hash");
  other = identity(0, 1);
  other.scene_hash = "bb23";
  expectRefused(WriteShard(1, 2, {}, other), "scene_hash");
  other = identity(0, 1);
  other.task_count = kTasks + 1;
  expectRefused(WriteShard(1, 2, {}, other), "task_count");
  expectRefused(WriteShard(1, 3), "shards");
  std::vector<StudyColumn> cols = columns();
  cols[1].name = "A.Hy";
  expectRefused(WriteShard(1, 2, {}, identity(0, 1), cols), "columns");
  // A differing version is only a warning.
  other = identity(0, 1);
  other.abut_version = "0.2.0";
  EXPECT_EQ(MergeStudyDatabases({good, WriteShard(1, 2, {}, other)}, dir_ / "versions.sqlite").rows, kTasks);
}

TEST_F(StudyMergeTest, AShardGivenTwiceIsRefused) {
  const fs::path a = WriteShard(1, 3);
  const fs::path b = WriteShard(1, 3);  // another file, the same shard
  const fs::path c = WriteShard(0, 3);
  for (const fs::path& twice : {a, b}) {
    try {
      (void)MergeStudyDatabases({a, c, twice}, dir_ / "out.sqlite");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), twice.string()) << e.what();
      EXPECT_EQ(e.field(), "shard") << e.what();
      EXPECT_NE(std::string(e.what()).find(a.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.sqlite"));
}

TEST_F(StudyMergeTest, AnExistingOutputOrAMissingInputIsRefused) {
  const fs::path shard = WriteShard(0, 1);
  const fs::path out = dir_ / "merged.sqlite";
  (void)MergeStudyDatabases({shard}, out);
  const std::string before = Read(out);
  try {
    (void)MergeStudyDatabases({shard}, out);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), out.string()) << e.what();
  }
  EXPECT_EQ(Read(out), before);
  try {
    (void)MergeStudyDatabases({shard, dir_ / "absent.sqlite"}, dir_ / "other.sqlite");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), (dir_ / "absent.sqlite").string()) << e.what();
  }
  EXPECT_THROW((void)MergeStudyDatabases({}, dir_ / "none.sqlite"), InputError);
  EXPECT_THROW((void)MergeStudyDatabases({shard}, dir_ / "table.csv"), InputError);
}

TEST_F(StudyMergeTest, TemporariesOfADeadMergeAreRemoved) {
  const fs::path shard = WriteShard(0, 1);
  // What a merge killed by SIGKILL leaves: a temporary database of a process that is gone.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  int status = 0;
  ::waitpid(dead, &status, 0);
  const fs::path out = dir_ / "m" / "study.sqlite";
  fs::create_directories(out.parent_path());
  const fs::path stale = out.parent_path() / fmt::format(".study.sqlite.tmp-{}-0", static_cast<long>(dead));
  std::ofstream(stale) << "half a database";
  std::ofstream(stale.string() + "-wal") << "half a log";
  const fs::path stale_csv = out.parent_path() / fmt::format(".runs.csv.tmp-{}-3", static_cast<long>(dead));
  std::ofstream(stale_csv) << "task,gap\n0,";
  (void)MergeStudyDatabases({shard}, out);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(stale.string() + "-wal"));
  EXPECT_FALSE(fs::exists(stale_csv));
  EXPECT_EQ(fileCount(out.parent_path()), 2u);
}

// A merge killed by SIGKILL at moments spread over its run leaves either no
// database at `out` or the complete one (with its complete CSV); a CSV alone is
// complete too; the next merge succeeds and removes what the killed one left.
TEST_F(StudyMergeTest, AMergeKilledAtAnyMomentLeavesNoHalfDatabase) {
  StudyIdentity big = identity(0, 1);
  big.task_count = 30000;
  const std::vector<fs::path> shards{WriteShard(0, 3, {}, big), WriteShard(1, 3, {}, big), WriteShard(2, 3, {}, big)};
  const fs::path reference = dir_ / "reference.sqlite";
  const auto start = std::chrono::steady_clock::now();
  (void)MergeStudyDatabases(shards, reference);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<StudyRow> rows = StudyDatabase::OpenExisting(reference).rows();
  ASSERT_EQ(rows.size(), 30000u);
  const std::string csv = Read(studyCsvPath(reference));

  const fs::path out = dir_ / "m" / "study.sqlite";
  const int rounds = 10;
  int complete = 0;
  for (int round = 0; round < rounds; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        (void)MergeStudyDatabases(shards, out);
      } catch (...) {
        ::_exit(2);
      }
      ::_exit(0);
    }
    // From the start to beyond the end of a merge (the child's may take longer).
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds * 2.0 * (round + 0.5) / rounds));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)) << "status " << status;
    if (fs::exists(out)) {
      ++complete;
      StudyDatabase merged = StudyDatabase::OpenExisting(out);
      EXPECT_EQ(merged.connection().integrityCheck(), "ok") << "round " << round;
      EXPECT_EQ(merged.rows(), rows) << "round " << round;
      EXPECT_EQ(Read(studyCsvPath(out)), csv) << "round " << round;  // written before the database appeared
      merged.Close();
      fs::remove(out);
    }
    if (fs::exists(studyCsvPath(out))) {
      EXPECT_EQ(Read(studyCsvPath(out)), csv) << "round " << round;
      fs::remove(studyCsvPath(out));
    }
  }
  std::printf("[ measure  ] merge of 3 x 10000 rows: %.0f ms; killed merges that had finished: %d of %d\n",
              1e3 * seconds, complete, rounds);
  (void)MergeStudyDatabases(shards, out);
  EXPECT_EQ(StudyDatabase::OpenExisting(out).rows(), rows);
  std::string files;
  for (const auto& e : fs::directory_iterator(out.parent_path())) files += e.path().filename().string() + " ";
  EXPECT_EQ(fileCount(out.parent_path()), 2u) << files;  // the database and its CSV, nothing a killed merge left
}

}  // namespace study_merge_test
}  // namespace abut::io
