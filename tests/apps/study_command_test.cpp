// `abut study` end to end (apps/cli/study_command.cpp): each row equals `abut run`
// of the task's scene bit for bit; shards merged by `abut study merge` equal the
// whole study; a study killed by SIGKILL at random moments resumes without lost
// or duplicated rows; MPI (when built) gives the same database for -np 1 and 3;
// bad study files exit 2 naming the file and the pointer.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <thread>

#include "lib/batch/mpi_workers.hpp"
#include "lib/batch/study_runner.hpp"
#include "lib/io/study_database.hpp"
#include "tests/support/cli_test.hpp"
#include "tests/support/study_results.hpp"

namespace abut::cli {
namespace study_command_test {

namespace fs = std::filesystem;
using nlohmann::json;

class StudyCommandTest : public testing::CliTest {
 protected:
  StudyCommandTest() : CliTest("abut-study-command-test") {}

  // Two oscillators, `duration` seconds, gaps x contact stiffnesses (x 2 amplitudes when `large`).
  fs::path WriteStudy(double duration, bool large = false) {
    json axes = {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.002, 0.05}}},
                 {{"name", "kc"}, {"pointer", "/interfaces/0/pairs/0/normal_law/kc"}, {"values", {2e5, 1e6}}}};
    if (large)
      axes.push_back({{"name", "u0"}, {"pointer", "/ground_motions/0/u0"}, {"values", {0.01, 0.011, 0.012, 0.013, 0.014, 0.015, 0.016, 0.017, 0.018, 0.019, 0.02, 0.021}}});
    const json study = {{"format", "abut-study-1"},
                        {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                        {"set", {{"/analysis/duration", duration}}},
                        {"axes", axes}};
    const fs::path path = root_ / "study.json";
    std::ofstream(path) << study.dump(2);
    return path;
  }
  static std::vector<StudyRow> Timeless(const fs::path& db) { return abut::testing::timelessRows(db); }
  // Runs the abut executable; the exit code (-signal when killed).
  static int Exe(const std::string& args) {
    const int status = std::system(fmt::format("{} {} > /dev/null 2>&1", ABUT_EXE, args).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(StudyCommandTest, EachRowIsTheSummaryOfAbutRunBitForBit) {
  // The paper's buildings (a slab each: storey peaks too) over gaps and amplitudes.
  const fs::path study = root_ / "paper.json";
  std::ofstream(study) << json{{"format", "abut-study-1"},
                               {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "liolios-two-buildings.json"},
                               {"set", {{"/analysis/duration", 1.5}}},
                               {"axes",
                                {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.004, 0.05}}},
                                 {{"name", "u0"}, {"pointer", "/ground_motions/0/u0"}, {"values", {0.01, 0.02}}}}}}
                              .dump();
  const auto r = Run({"study", study.string(), "--out", (root_ / "out").string(), "--jobs", "2", "--no-progress"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("6 runs (0 failed)"), std::string::npos) << r.out;
  const StudyDatabase db = StudyDatabase::OpenExisting(root_ / "out" / "study.sqlite");
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < db.columns().size(); ++c)
      if (db.columns()[c].name == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  for (const auto& row : db.rows()) {
    const auto show = Run({"study", "show", study.string(), "--task", std::to_string(row.task)});
    ASSERT_EQ(show.code, 0) << show.err;
    const fs::path scene = root_ / fmt::format("task-{}.json", row.task);
    std::ofstream(scene) << show.out;
    const fs::path out = root_ / fmt::format("run-{}", row.task);
    const auto run = Run({"run", scene.string(), "--out", out.string(), "--no-progress"});
    ASSERT_EQ(run.code, 0) << run.err;
    const json summary = json::parse(std::ifstream(out / "summary.json"));
    for (const auto& [name, s] : summary["structures"].items()) {
      for (const char* q : {"Hx", "Hy", "Mz", "Ux", "Uy", "Rz"})
        EXPECT_EQ(std::get<double>(row.values[column(name + "." + q)]), s[q]["peak"].get<double>()) << name << q;
      ASSERT_EQ(s["storeys"].size(), 1u) << name;
      for (const auto& st : s["storeys"])
        for (const char* q : {"drift_x", "drift_y", "acc_x", "acc_y"})
          EXPECT_EQ(std::get<double>(row.values[column(fmt::format("{}.storey{}.{}", name, st["level"].get<int>(), q))]),
                    st[q]["peak"].get<double>())
              << name << q;
    }
    for (const auto& [name, p] : summary["pairs"].items()) {
      EXPECT_EQ(std::get<double>(row.values[column(name + ".N")]), p["N"]["peak"].get<double>());
      EXPECT_EQ(std::get<double>(row.values[column(name + ".T")]), p["T"]["peak"].get<double>());
      EXPECT_EQ(std::get<double>(row.values[column(name + ".penetration")]),
                std::max(0.0, p["penetration"]["max"].get<double>()));
      EXPECT_EQ(std::get<long long>(row.values[column(name + ".impacts")]), p["impacts"].get<long long>());
      EXPECT_EQ(std::get<double>(row.values[column(name + ".contact_time")]), p["contact_time"].get<double>());
    }
  }
}

TEST_F(StudyCommandTest, ShardsMergeIntoTheWholeStudy) {
  const fs::path study = WriteStudy(0.5);
  ASSERT_EQ(Run({"study", study.string(), "--out", (root_ / "whole").string(), "--no-progress"}).code, 0);
  for (int k = 0; k < 4; ++k)
    ASSERT_EQ(Run({"study", study.string(), "--out", (root_ / fmt::format("s{}", k % 2)).string(), "--task",
                   std::to_string(k), "--of", "4", "--no-progress"})
                  .code,
              0);
  const auto m = Run({"study", "merge", (root_ / "s0").string(), (root_ / "s1").string(), "--out",
                      (root_ / "merged").string()});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("merged 4 shard databases, 6 rows"), std::string::npos) << m.out;
  EXPECT_EQ(Timeless(root_ / "merged" / "study.sqlite"), Timeless(root_ / "whole" / "study.sqlite"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "merged" / "runs.csv"));
  // A shard of another study does not join.
  const fs::path other = WriteStudy(0.4);
  ASSERT_EQ(Run({"study", other.string(), "--out", (root_ / "s1").string(), "--task", "0", "--of", "5",
                 "--no-progress"}).code,
            0);
  EXPECT_EQ(Run({"study", "merge", (root_ / "s0").string(), (root_ / "s1").string(), "--out",
                 (root_ / "mixed").string()})
                .code,
            2);
}

// SIGKILL at random moments of a 72-run study on 2 workers, each time rerun: in the
// end every task has exactly one row, equal to an uninterrupted study's.
TEST_F(StudyCommandTest, ResumesAfterSigkillAtRandomMomentsWithoutLostOrDuplicatedRows) {
  const fs::path study = WriteStudy(60.0, true);  // about 40 ms a run, 1.5 s in all
  const std::string args = fmt::format("study {} --out {} --jobs 2 --no-progress", study.string(), (root_ / "killed").string());
  std::mt19937 random(12345);
  int kills = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", fmt::format("exec {} {} > /dev/null 2>&1", ABUT_EXE, args).c_str(), nullptr);
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(30, 300)(random)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    kills += WIFSIGNALED(status) ? 1 : 0;
  }
  EXPECT_GT(kills, 2);  // most attempts were killed in the middle
  ASSERT_EQ(Exe(args), 0);
  ASSERT_EQ(Exe(fmt::format("study {} --out {} --jobs 1 --no-progress", study.string(), (root_ / "clean").string())), 0);
  const auto killed = Timeless(root_ / "killed" / "study.sqlite");
  ASSERT_EQ(killed.size(), 72u);
  for (std::size_t i = 0; i < killed.size(); ++i) EXPECT_EQ(killed[i].task, static_cast<long long>(i));
  EXPECT_EQ(killed, Timeless(root_ / "clean" / "study.sqlite"));
}

TEST_F(StudyCommandTest, MpiRanksGiveTheSameDatabaseAsThreads) {
  if (!mpiAvailable()) GTEST_SKIP() << "built without MPI";
  const fs::path study = WriteStudy(0.5);
  ASSERT_EQ(Exe(fmt::format("study {} --out {} --jobs 1 --no-progress", study.string(), (root_ / "threads").string())), 0);
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe";
  for (int np : {1, 3}) {
    const fs::path out = root_ / fmt::format("np{}", np);
    const int status = std::system(fmt::format("{} -np {} {} study {} --out {} --no-progress > {} 2>&1", mpirun, np,
                                               ABUT_EXE, study.string(), out.string(), (root_ / "mpi.log").string())
                                       .c_str());
    std::ifstream log(root_ / "mpi.log");
    ASSERT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(log), {});
    EXPECT_EQ(Timeless(out / "study.sqlite"), Timeless(root_ / "threads" / "study.sqlite")) << "np " << np;
  }
}

// The classic mismatch: a launcher that started 3 processes (here: its PMI_SIZE) for
// an abut whose MPI sees a world of one. Every rank would run the whole study.
TEST_F(StudyCommandTest, AWorldSizeThatDisagreesWithTheLauncherIsRefused) {
  if (!mpiAvailable()) GTEST_SKIP() << "built without MPI (BadStudiesExitTwoNamingFileAndPointer covers that case)";
  const fs::path log = root_ / "mismatch.log";
  const int status = std::system(fmt::format("PMI_SIZE=3 {} study {} --out {} --no-progress > {} 2>&1", ABUT_EXE,
                                             WriteStudy(0.2).string(), (root_ / "out").string(), log.string())
                                     .c_str());
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(WEXITSTATUS(status), 2) << text;
  EXPECT_NE(text.find("PMI_SIZE"), std::string::npos) << text;
  EXPECT_NE(text.find("MPI_COMM_WORLD has (1)"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

TEST_F(StudyCommandTest, BadStudiesExitTwoNamingFileAndPointer) {
  const fs::path study = root_ / "bad.json";
  std::ofstream(study) << json{{"format", "abut-study-1"},
                               {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
                               {"axes", {{{"name", "gap"}, {"pointer", "/interfaces/*/pairz/*/gap"}, {"values", {0}}}}}}
                              .dump();
  auto r = Run({"study", study.string(), "--out", (root_ / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(study.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/axes/0/pointer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no member 'pairz'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "out"));
  std::ofstream(study) << "{\"format\": \"abut-study-1\", \"scene\": ";
  r = Run({"study", study.string(), "--out", (root_ / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(study.string()), std::string::npos) << r.err;
  EXPECT_EQ(Run({"study", study.string()}).code, 2);  // no --out
  EXPECT_EQ(Run({"study", WriteStudy(0.5).string(), "--out", (root_ / "o").string(), "--task", "3", "--of", "3"}).code, 2);
  // A launch of several processes that this abut's MPI does not see (as when built against another MPI).
  if (!mpiAvailable()) {
    ::setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
    r = Run({"study", WriteStudy(0.5).string(), "--out", (root_ / "o").string()});
    ::unsetenv("OMPI_COMM_WORLD_SIZE");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("built without MPI"), std::string::npos) << r.err;
  }
}

TEST_F(StudyCommandTest, ShowListsTasksAndPlotDrawsPeaksAgainstAnAxis) {
  const fs::path study = WriteStudy(0.5);
  const auto show = Run({"study", "show", study.string()});
  ASSERT_EQ(show.code, 0) << show.err;
  EXPECT_NE(show.out.find("6 tasks (product)"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("task 5 (gap = 0.05, kc = 1000000.0)"), std::string::npos) << show.out;
  ASSERT_EQ(Run({"study", study.string(), "--out", (root_ / "out").string(), "--no-progress"}).code, 0);
  EXPECT_EQ(Run({"study", "plot", (root_ / "out").string(), "--y", "A.Hx", "--x", "nothing"}).code, 2);
  EXPECT_EQ(Run({"study", "plot", (root_ / "out").string(), "--y", "A.Hx", "--x", "status"}).code, 2);
  const auto plot = Run({"study", "plot", (root_ / "out").string(), "--y", "A.Hx,AB.N", "--x", "gap"});
  if (plot.code == 1 && plot.err.find("gnuplot") != std::string::npos) GTEST_SKIP() << "gnuplot missing";
  ASSERT_EQ(plot.code, 0) << plot.err;
  EXPECT_GT(fs::file_size(root_ / "out" / "A.Hx+AB.N-vs-gap.png"), 1000u);
}

}  // namespace study_command_test
}  // namespace abut::cli
