#include "lib/batch/study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ostream>

#include "lib/batch/study_progress.hpp"
#include "lib/batch/study_rows.hpp"
#include "lib/batch/thread_workers.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/version.hpp"
#include "lib/io/study_merge.hpp"

namespace abut::inline batch {

namespace fs = std::filesystem;

fs::path studyDatabasePath(const fs::path& dir, int shard, int shards) {
  return dir / (shards == 1 ? std::string("study.sqlite") : fmt::format("study-shard-{}-of-{}.sqlite", shard, shards));
}

fs::path studyCsvPath(const fs::path& dir, int shard, int shards) {
  return io::studyCsvPath(studyDatabasePath(dir, shard, shards));
}

StudyIdentity studyIdentityOf(const Study& study, int shard, int shards) {
  StudyIdentity id;
  id.study_file = study.file.string();
  id.study_text = study.text;
  id.study_hash = study.studyHash();
  id.scene_hash = study.sceneHash();
  id.abut_version = abutVersion();
  id.task_count = study.taskCount();
  id.shard = shard;
  id.shards = shards;
  return id;
}

std::vector<std::int64_t> pendingTasks(std::int64_t task_count, int shard, int shards,
                                       const std::vector<long long>& finished) {
  std::vector<std::int64_t> pending;
  for (std::int64_t t = shard; t < task_count; t += shards)
    if (!std::binary_search(finished.begin(), finished.end(), static_cast<long long>(t))) pending.push_back(t);
  return pending;
}

void PrepareStudyFolder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("<command line>", "--out", dir.string(), "a folder (this is a file)");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("<command line>", "--out", dir.string(), "a folder that can be created: " + ec.message());
}

StudyRunSummary RunStudy(const Study& study, const fs::path& dir, const StudyRunOptions& options, std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  StudyRunSummary summary;
  CheckedScenes checked(study.taskCount());  // parsed once: by the check, for the runs
  const StudyPlan plan = PlanStudy(study, options.jobs, &checked);
  PrepareStudyFolder(dir);
  summary.database = studyDatabasePath(dir, options.shard, options.shards);
  summary.csv = studyCsvPath(dir, options.shard, options.shards);
  StudyDatabase db =
      StudyDatabase::Open(summary.database, studyIdentityOf(study, options.shard, options.shards), plan.columns);
  const std::vector<long long> finished = db.finishedTasks();
  const std::vector<std::int64_t> pending = pendingTasks(study.taskCount(), options.shard, options.shards, finished);
  summary.tasks = static_cast<std::int64_t>(pendingTasks(study.taskCount(), options.shard, options.shards, {}).size());
  summary.skipped = summary.tasks - static_cast<std::int64_t>(pending.size());
  if (options.progress && summary.skipped > 0)
    log << fmt::format("study: resuming, {} of {} runs done before\n", summary.skipped, summary.tasks);
  StudyProgress progress(log, static_cast<std::int64_t>(pending.size()), options.terminal);
  const auto write = [&](StudyTaskResult&& r) {
    db.Insert(studyRowOf(r, study, plan));
    ++summary.ran;
    summary.failed += r.ok ? 0 : 1;
    if (options.progress) progress.Done(r.ok);
  };
  const WorkerStatistics workers = RunOnThreads(study, pending, options.jobs, write, &checked);
  if (options.progress) progress.Finish();
  summary.preparations = workers.preparations;
  summary.reuses = workers.reuses;
  db.WriteCsv(summary.csv);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace abut::batch
