#include "lib/batch/thread_workers.hpp"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "lib/core/interrupt.hpp"

namespace abut::inline batch {

WorkerStatistics RunOnThreads(const Study& study, const std::vector<std::int64_t>& tasks, int jobs,
                              const std::function<void(StudyTaskResult&&)>& done, CheckedScenes* checked) {
  const std::size_t n = tasks.size();
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<StudyTaskResult> finished;
  int running = workers;
  std::exception_ptr failure;  // the first exception a worker could not turn into a result
  WorkerStatistics statistics;

  const auto work = [&] {
    StudyTaskRunner runner(study, StudyTaskRunner::kCachedStructures, checked);
    try {
      for (std::size_t k; interruptSignal() == 0 && (k = next.fetch_add(1)) < n;) {
        StudyTaskResult r = runner.Run(tasks[k]);
        const std::lock_guard lock(mutex);
        finished.push_back(std::move(r));
        ready.notify_one();
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      next = n;  // the others stop after their current run
    }
    const std::lock_guard lock(mutex);
    statistics.preparations += runner.preparations();
    statistics.reuses += runner.reuses();
    --running;
    ready.notify_one();
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) threads.emplace_back(work);
  std::exception_ptr sink_failure;
  {
    std::unique_lock lock(mutex);
    while (true) {
      ready.wait(lock, [&] { return !finished.empty() || running == 0; });
      if (finished.empty()) break;
      StudyTaskResult r = std::move(finished.front());
      finished.pop_front();
      lock.unlock();
      try {
        if (!sink_failure) done(std::move(r));
      } catch (...) {  // e.g. the disk is full: stop the workers, keep what was written
        sink_failure = std::current_exception();
        next = n;
      }
      lock.lock();
    }
  }
  for (auto& t : threads) t.join();
  if (sink_failure) std::rethrow_exception(sink_failure);
  if (failure) std::rethrow_exception(failure);
  ThrowIfInterrupted();
  return statistics;
}

}  // namespace abut::batch
