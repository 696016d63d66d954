#pragma once
// Runs a study into its output folder:
//
//   DIR/study.sqlite   the results (lib/io/study_database.hpp): table `runs`, a row per
//                      task (lib/batch/study_plan.hpp's columns), and table `study`
//   DIR/runs.csv       the same rows, by task, rewritten at the end
//
// A shard (`--task I --of N`: every N-th task from I, for job arrays) writes
// study-shard-I-of-N.sqlite and runs-shard-I-of-N.csv instead, joined later by
// MergeStudyDatabases (`abut study merge`).
//
// Every task is checked before any runs (PlanStudy). Rerunning on the same folder
// resumes: the tasks with a row are skipped; a different study or base scene is
// an InputError, never a mix. Each row is written in its own transaction as its
// run finishes, so a study killed at any moment (even by SIGKILL) loses at most
// the runs in flight. A failed run is a row with its message; it never stops the
// study.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <vector>

#include "lib/batch/study_plan.hpp"
#include "lib/io/study_database.hpp"
#include "lib/io/study_file.hpp"

namespace abut::inline batch {

struct StudyRunOptions {
  int jobs = 1;               // worker threads
  int shard = 0, shards = 1;  // this process runs the tasks t with t % shards == shard
  bool progress = false;      // a progress line on `log`
  bool terminal = false;      // redraw it in place
};

struct StudyRunSummary {
  std::int64_t tasks = 0;    // of this shard
  std::int64_t skipped = 0;  // finished before (resumed)
  std::int64_t ran = 0, failed = 0;
  double wall_s = 0.0;
  std::size_t preparations = 0, reuses = 0;
  std::filesystem::path database, csv;
};

[[nodiscard]] std::filesystem::path studyDatabasePath(const std::filesystem::path& dir, int shard, int shards);
[[nodiscard]] std::filesystem::path studyCsvPath(const std::filesystem::path& dir, int shard, int shards);
[[nodiscard]] StudyIdentity studyIdentityOf(const Study& study, int shard, int shards);
// The tasks of a shard that `finished` (ascending) does not hold.
[[nodiscard]] std::vector<std::int64_t> pendingTasks(std::int64_t task_count, int shard, int shards,
                                                     const std::vector<long long>& finished);
// The output folder, created if missing; InputError when `dir` is a file.
void PrepareStudyFolder(const std::filesystem::path& dir);

StudyRunSummary RunStudy(const Study& study, const std::filesystem::path& dir, const StudyRunOptions& options,
                         std::ostream& log);

}  // namespace abut::batch
