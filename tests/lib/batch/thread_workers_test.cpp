// Study tasks on threads (lib/batch/thread_workers.hpp): every task's result
// reaches the writer once, on the calling thread; a writer that fails stops the
// workers and its error comes out; an interrupt stops the study after the
// finished results were written.
#include "lib/batch/thread_workers.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <thread>

#include "lib/core/interrupt.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace thread_workers_test {

namespace fs = std::filesystem;

Study OscillatorStudy() {
  const abut::testing::TempFolder dir("abut-thread-workers-test");
  const fs::path path = dir / "study.json";
  std::ofstream(path) << nlohmann::json{
      {"format", "abut-study-1"},
      {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"},
      {"set", {{"/analysis/duration", 0.3}}},
      {"axes", {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006, 0.007}}}}}}
                             .dump();
  Study s = ReadStudyFile(path.string());
  return s;
}

TEST(ThreadWorkers, EveryResultReachesTheWriterOnceOnTheCallingThread) {
  const Study s = OscillatorStudy();
  for (int jobs : {1, 2, 5}) {
    std::multiset<std::int64_t> seen;
    const auto caller = std::this_thread::get_id();
    const auto stats = RunOnThreads(s, {7, 1, 3, 0, 2, 6, 5, 4}, jobs, [&](StudyTaskResult&& r) {
      EXPECT_EQ(std::this_thread::get_id(), caller);
      EXPECT_TRUE(r.ok) << r.message;
      seen.insert(r.task);
    });
    EXPECT_EQ(seen, (std::multiset<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7})) << jobs;
    EXPECT_EQ(stats.preparations + stats.reuses, 8u);
    EXPECT_LE(stats.preparations, static_cast<std::size_t>(std::min(jobs, 8)));  // one model per worker
  }
  std::size_t calls = 0;
  (void)RunOnThreads(s, {}, 2, [&](StudyTaskResult&&) { ++calls; });
  EXPECT_EQ(calls, 0u);
}

TEST(ThreadWorkers, AFailingWriterStopsTheWorkersAndItsErrorComesOut) {
  const Study s = OscillatorStudy();
  int written = 0;
  EXPECT_THROW(RunOnThreads(s, {0, 1, 2, 3, 4, 5, 6, 7}, 2,
                            [&](StudyTaskResult&&) {
                              if (++written == 2) throw std::runtime_error("disk full");
                            }),
               std::runtime_error);
  EXPECT_EQ(written, 2);
}

TEST(ThreadWorkers, AnInterruptStopsTheStudyAfterTheFinishedResults) {
  const Study s = OscillatorStudy();
  // 400 runs (the 8 tasks again and again) of about 0.2 ms: the worker cannot finish
  // them all before the writer, woken by each result, has seen the third.
  std::vector<std::int64_t> tasks;
  for (int k = 0; k < 400; ++k) tasks.push_back(k % 8);
  int written = 0;
  try {
    (void)RunOnThreads(s, tasks, 1, [&](StudyTaskResult&&) {
      if (++written == 3) RequestInterrupt(2);
    });
    ADD_FAILURE() << "no interrupt";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), 2);
  }
  ClearInterrupt();
  EXPECT_GE(written, 3);
  EXPECT_LT(written, 400);
}

}  // namespace thread_workers_test
}  // namespace abut
