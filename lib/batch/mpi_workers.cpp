#include "lib/batch/mpi_workers.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "lib/core/errors.hpp"
#include <chrono>
#include <condition_variable>
#include <deque>
#include <utility>
#include <vector>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "lib/batch/mpi_transport.hpp"
#include "lib/batch/study_progress.hpp"
#include "lib/batch/study_rows.hpp"
#include "lib/batch/study_task.hpp"
#include "lib/core/interrupt.hpp"

namespace abut::inline batch {

MpiLaunch detectMpiLaunch() {
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE"}) {
    const char* value = std::getenv(size);
    if (value == nullptr) continue;
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    if (end == value || *end != '\0' || n < 1) continue;
    MpiLaunch launch;
    launch.processes = static_cast<int>(n);
    launch.variable = size;
    for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "MV2_COMM_WORLD_RANK"})
      if (const char* r = std::getenv(rank)) launch.rank = std::atoi(r);
    return launch;
  }
  return {};
}

bool mpiAvailable() { return loadMpiTransport() != nullptr; }

namespace {

constexpr long long kStop = -1;  // the task that tells a worker to stop

std::string encode(const StudyTaskResult& r) {
  nlohmann::json peaks = nlohmann::json::array();
  for (const auto& p : r.peaks) peaks.push_back({p.name, p.value, p.integer});
  const auto bytes = nlohmann::json::to_msgpack(
      nlohmann::json{{"task", r.task}, {"ok", r.ok}, {"message", r.message}, {"wall_s", r.wall_s}, {"analysis_s", r.analysis_s}, {"peaks", peaks}});
  return std::string(bytes.begin(), bytes.end());
}

StudyTaskResult decode(const std::string& bytes) {
  const nlohmann::json j = nlohmann::json::from_msgpack(bytes);
  StudyTaskResult r;
  r.task = j.at("task").get<std::int64_t>();
  r.ok = j.at("ok").get<bool>();
  r.message = j.at("message").get<std::string>();
  r.wall_s = j.at("wall_s").get<double>();
  r.analysis_s = j.at("analysis_s").get<double>();
  for (const auto& p : j.at("peaks")) r.peaks.push_back({p[0].get<std::string>(), p[1].get<double>(), p[2].get<bool>()});
  return r;
}


// A worker rank: says it is ready, then runs the tasks rank 0 sends (up to
// kInFlight queued, so it never waits for the next one) and answers each with its
// result, until told to stop. Results go out with MPI_Isend: a blocking send of a
// result waited (in Open MPI's progress loop, on this rank's core) until rank 0's
// dispatcher, which polls every half millisecond, took it; the worker now goes on
// with its next run and completes the send before the one after.
StudyRunSummary Worker(const Study& study, const AbutMpiTransport& mpi) {
  StudyRunSummary summary;
  StudyTaskRunner runner(study);
  std::string payload;  // empty: "ready", or a run that was interrupted
  std::string sending;  // the payload in flight (MPI reads it until its send completes)
  const auto post = [&] {
    mpi.wait_result_send();
    sending.swap(payload);
    mpi.isend_result(sending.data(), static_cast<int>(sending.size()));
  };
  post();
  while (true) {
    const long long task = mpi.recv_task();
    if (task == kStop) break;
    payload.clear();
    try {
      const StudyTaskResult r = runner.Run(task);
      ++summary.ran;
      summary.failed += r.ok ? 0 : 1;
      payload = encode(r);
    } catch (const Interrupted&) {
      // not recorded; rank 0 stops handing out tasks when it sees the signal too
    }
    post();
  }
  mpi.wait_result_send();
  summary.preparations = runner.preparations();
  summary.reuses = runner.reuses();
  return summary;
}

// Rank 0's own worker thread: runs the tasks queued by the dispatcher, in order.
class LocalWorker {
 public:
  LocalWorker(const Study& study, CheckedScenes* checked)
      : runner_(study, StudyTaskRunner::kCachedStructures, checked), thread_([this] { Loop(); }) {}
  ~LocalWorker() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  void Give(long long task) {
    {
      const std::lock_guard lock(mutex_);
      tasks_.push_back(task);
    }
    wake_.notify_one();
  }
  // The results finished since the last call (an interrupted run gives none) and
  // how many tasks ended (with or without a result).
  std::vector<StudyTaskResult> Take(int& ended) {
    const std::lock_guard lock(mutex_);
    ended = ended_;
    ended_ = 0;
    return std::exchange(results_, {});
  }
  std::size_t preparations() const { return runner_.preparations(); }
  std::size_t reuses() const { return runner_.reuses(); }

 private:
  void Loop() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
      if (stop_) return;
      const long long task = tasks_.front();
      tasks_.pop_front();
      lock.unlock();
      std::optional<StudyTaskResult> r;
      try {
        r = runner_.Run(task);
      } catch (const Interrupted&) {
      } catch (...) {
        r = StudyTaskResult{task, false, "unexpected failure of the worker", 0.0, 0.0, {}};
      }
      lock.lock();
      if (r) results_.push_back(std::move(*r));
      ++ended_;
    }
  }
  StudyTaskRunner runner_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<long long> tasks_;
  std::vector<StudyTaskResult> results_;
  int ended_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

// Answers every worker's next message with kStop (after a failure before any run).
void StopWorkers(const AbutMpiTransport& mpi, int ranks) {
  for (int k = 1; k < ranks; ++k) {
    int source = 0, bytes = 0;
    mpi.probe_result(&source, &bytes);
    std::string ignored(static_cast<std::size_t>(bytes), '\0');
    mpi.recv_result(source, ignored.data(), bytes);
    mpi.send_task(source, kStop);
  }
}

StudyRunSummary Dispatcher(const Study& study, const std::filesystem::path& dir, const StudyRunOptions& options,
                           std::ostream& log, const AbutMpiTransport& mpi, int ranks) {
  const auto start = std::chrono::steady_clock::now();
  StudyRunSummary summary;
  CheckedScenes checked(study.taskCount());  // for the local worker's runs
  std::optional<StudyPlan> plan;
  std::optional<StudyDatabase> db;
  std::vector<std::int64_t> pending;
  try {
    plan = PlanStudy(study, 1, &checked);
    PrepareStudyFolder(dir);
    summary.database = studyDatabasePath(dir, options.shard, options.shards);
    summary.csv = studyCsvPath(dir, options.shard, options.shards);
    db.emplace(StudyDatabase::Open(summary.database, studyIdentityOf(study, options.shard, options.shards),
                                   plan->columns));
    pending = pendingTasks(study.taskCount(), options.shard, options.shards, db->finishedTasks());
    summary.tasks = static_cast<std::int64_t>(pendingTasks(study.taskCount(), options.shard, options.shards, {}).size());
    summary.skipped = summary.tasks - static_cast<std::int64_t>(pending.size());
  } catch (...) {
    StopWorkers(mpi, ranks);
    throw;
  }
  if (options.progress && summary.skipped > 0)
    log << fmt::format("study: resuming, {} of {} runs done before\n", summary.skipped, summary.tasks);
  StudyProgress progress(log, static_cast<std::int64_t>(pending.size()), options.terminal);
  const auto write = [&](const StudyTaskResult& r) {
    db->Insert(studyRowOf(r, study, *plan));
    ++summary.ran;
    summary.failed += r.ok ? 0 : 1;
    if (options.progress) progress.Done(r.ok);
  };
  std::size_t next = 0;
  const auto more = [&] { return next < pending.size() && interruptSignal() == 0; };
  // Every worker (the ranks and the local thread) holds up to kInFlight tasks, so
  // that none waits for the dispatcher between two runs.
  constexpr int kInFlight = 2;
  LocalWorker local(study, &checked);
  int local_queued = 0;
  for (; local_queued < kInFlight && more(); ++local_queued) local.Give(pending[next++]);
  std::vector<int> queued(static_cast<std::size_t>(ranks), 0);  // per rank; -1 once stopped
  int remote_active = ranks - 1;
  std::string buffer;
  while (remote_active > 0 || local_queued > 0) {
    bool progressed = false;
    int source = 0, bytes = 0;
    if (mpi.iprobe_result(&source, &bytes) != 0) {
      buffer.assign(static_cast<std::size_t>(bytes), '\0');
      mpi.recv_result(source, buffer.data(), bytes);
      int& q = queued[static_cast<std::size_t>(source)];
      if (!buffer.empty()) write(decode(buffer));
      if (q > 0) --q;  // a result (or an interrupted run); the first message is "ready"
      for (; q < kInFlight && more(); ++q) mpi.send_task(source, pending[next++]);
      if (q == 0) {
        mpi.send_task(source, kStop);
        q = -1;
        --remote_active;
      }
      progressed = true;
    }
    int ended = 0;
    for (const auto& r : local.Take(ended)) write(r);
    if (ended > 0) {
      local_queued -= ended;
      for (; local_queued < kInFlight && more(); ++local_queued) local.Give(pending[next++]);
      progressed = true;
    }
    // Sleep rather than spin: on a machine with as many ranks as cores the
    // dispatcher shares rank 0's core with the local worker. Every worker holds
    // kInFlight tasks, so half a millisecond of latency starves none of them.
    if (!progressed) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  if (options.progress) progress.Finish();
  summary.preparations = local.preparations();
  summary.reuses = local.reuses();
  ThrowIfInterrupted();
  db->WriteCsv(summary.csv);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace

MpiStudySummary RunStudyOnMpi(const std::string& study_file, const std::filesystem::path& dir,
                              const StudyRunOptions& options, std::ostream& log, const MpiLaunch& launch) {
  std::string why;
  const AbutMpiTransport* loaded = loadMpiTransport(&why);
  if (loaded == nullptr)
    throw InputError("<environment>", launch.variable, std::to_string(launch.processes),
                     fmt::format("a single process: this abut cannot use MPI ({}), so under mpirun every rank would "
                                 "run the whole study (install libopenmpi-dev and rebuild, or run shards with --task I "
                                 "--of N)",
                                 why));
  const AbutMpiTransport& mpi = *loaded;
  MpiStudySummary result;
  mpi.init(&result.ranks, &result.rank);
  struct Finalize {
    const AbutMpiTransport& mpi;
    ~Finalize() { mpi.finalize(); }
  } finalize{mpi};
  if (result.ranks != launch.processes)
    throw InputError("<environment>", launch.variable, std::to_string(launch.processes),
                     fmt::format("as many processes as MPI_COMM_WORLD has ({}): this abut's MPI is not the one of the "
                                 "mpirun that started it, and every rank would run the whole study",
                                 result.ranks));
  // Every rank reads the study: a bad file is the same error on all of them, before any message.
  const Study study = ReadStudyFile(study_file);
  try {
    result.study = result.rank == 0 ? Dispatcher(study, dir, options, log, mpi, result.ranks) : Worker(study, mpi);
  } catch (const InputError&) {
    throw;  // rank 0 told the workers to stop before any run
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    // Rank 0 failed in the middle (e.g. the disk is full): the workers wait for it.
    log << "abut: error on rank " << result.rank << ": " << e.what() << "\n";
    mpi.abort(1);
  }
  return result;
}

}  // namespace abut::batch
