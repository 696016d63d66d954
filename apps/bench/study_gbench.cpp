// A study's per-run overhead, stage by stage (Google Benchmark): what one run of
// studies/paper-scene-200.json costs besides its time-stepping loop, on a worker
// whose structures are prepared already (lib/batch/study_task.hpp):
//
//   TaskDocument/full           the task's scene document, base with the axis values set
//   TaskDocument/without_model  the same less "sections" and "structures" (what a parse on a prepared model reads)
//   ParseOnModel                that document parsed on the prepared model's names
//   Rebind                      PreparedScene(same_structures, scene)
//   RunSetUp                    the run of a one-step scene: interface, solver, recorders, one step
//   Peaks                       the run's peaks (lib/studies/run_peaks.hpp)
//   Row                         the results row built and inserted (SQLite, WAL, autocommit)
//   Plan/200                    the check of all 200 tasks before any run (per study)
//   Loop                        the full run, for scale (analysis time of one task)
//
// Run:  build/bin/study_gbench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//       (the "_min" rows are the figures of docs/benchmarks.md "Studies")
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "lib/batch/study_plan.hpp"
#include "lib/batch/study_rows.hpp"
#include "lib/batch/study_runner.hpp"
#include "lib/batch/study_task.hpp"
#include "lib/io/record_cache.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/study_database.hpp"
#include "lib/io/study_file.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/run_peaks.hpp"

namespace {

namespace fs = std::filesystem;
using namespace abut;

// The study, its first task parsed with its model and prepared, as a worker holds them.
struct Fixture {
  Study study = ReadStudyFile(std::string(ABUT_SOURCE_DIR) + "/studies/paper-scene-200.json");
  fs::path folder = study.scene_file.parent_path();
  RecordCache records;
  ParsedScene first = ParseSceneKeepingModel(batch::taskSceneDocument(study, 0), "task 0", folder, &records);
  std::unique_ptr<PreparedScene> prepared = std::make_unique<PreparedScene>(first.scene);
  std::int64_t task = 137;  // any task of the prepared variant (all 200 share the structures)

  Scene sceneOnModel() const {
    return ParseSceneOnModel(batch::taskSceneDocument(study, task, true), "task", folder, *first.model, nullptr);
  }
  static Fixture& get() {
    static Fixture f;
    return f;
  }
};

void TaskDocumentFull(benchmark::State& state) {
  Fixture& f = Fixture::get();
  for (auto _ : state) benchmark::DoNotOptimize(batch::taskSceneDocument(f.study, f.task));
}
BENCHMARK(TaskDocumentFull)->Name("TaskDocument/full");

void TaskDocumentWithoutModel(benchmark::State& state) {
  Fixture& f = Fixture::get();
  for (auto _ : state) benchmark::DoNotOptimize(batch::taskSceneDocument(f.study, f.task, true));
}
BENCHMARK(TaskDocumentWithoutModel)->Name("TaskDocument/without_model");

void ParseOnModel(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const nlohmann::json document = batch::taskSceneDocument(f.study, f.task, true);
  for (auto _ : state)
    benchmark::DoNotOptimize(ParseSceneOnModel(document, "task", f.folder, *f.first.model, &f.records));
}
BENCHMARK(ParseOnModel);

void Rebind(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const Scene scene = f.sceneOnModel();
  for (auto _ : state) {
    const PreparedScene reused(*f.prepared, scene);
    benchmark::DoNotOptimize(&reused);
  }
}
BENCHMARK(Rebind);

void RunSetUp(benchmark::State& state) {
  Fixture& f = Fixture::get();
  Scene scene = f.sceneOnModel();
  scene.analysis.transient.duration = scene.analysis.transient.dt;
  const PreparedScene reused(*f.prepared, scene);
  for (auto _ : state) benchmark::DoNotOptimize(reused.Run());
}
BENCHMARK(RunSetUp);

void Loop(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const Scene scene = f.sceneOnModel();
  const PreparedScene reused(*f.prepared, scene);
  for (auto _ : state) benchmark::DoNotOptimize(reused.Run());
}
BENCHMARK(Loop)->Unit(benchmark::kMillisecond);

void Peaks(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const Scene scene = f.sceneOnModel();
  const SceneResult r = PreparedScene(*f.prepared, scene).Run();
  for (auto _ : state) benchmark::DoNotOptimize(runPeaksOf(r));
}
BENCHMARK(Peaks);

void Row(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const batch::StudyPlan plan = batch::PlanStudy(f.study, 1);
  const Scene scene = f.sceneOnModel();
  batch::StudyTaskResult result;
  result.task = f.task;
  result.ok = true;
  result.peaks = runPeaksOf(PreparedScene(*f.prepared, scene).Run());
  const fs::path dir = fs::temp_directory_path() / ("abut-study-gbench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    StudyIdentity identity = batch::studyIdentityOf(f.study, 0, 1);
    identity.task_count = std::int64_t{1} << 40;  // a row per iteration, each its own task
    StudyDatabase db = StudyDatabase::Open(dir / "study.sqlite", identity, plan.columns);
    StudyRow row = batch::studyRowOf(result, f.study, plan);
    for (auto _ : state) {
      db.Insert(row);
      ++row.task;
    }
  }
  fs::remove_all(dir);
}
BENCHMARK(Row);

// Once per structural variant and worker: the full parse and the preparation.
void Prepare(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const nlohmann::json document = batch::taskSceneDocument(f.study, 0);
  for (auto _ : state) {
    ParsedScene parsed = ParseSceneKeepingModel(document, "task 0", f.folder, &f.records);
    const PreparedScene prepared(parsed.scene);
    benchmark::DoNotOptimize(&prepared);
  }
}
BENCHMARK(Prepare)->Unit(benchmark::kMillisecond);

// The whole study, one worker, into a fresh folder (the figure of scripts/bench-study.sh).
void WholeStudy(benchmark::State& state) {
  Fixture& f = Fixture::get();
  const fs::path dir = fs::temp_directory_path() / ("abut-study-gbench-whole-" + std::to_string(::getpid()));
  batch::StudyRunOptions options;
  options.jobs = 1;
  options.progress = false;
  std::ostringstream log;
  double loops = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir);
    state.ResumeTiming();
    const batch::StudyRunSummary summary = batch::RunStudy(f.study, dir, options, log);
    state.PauseTiming();
    for (const StudyRow& row : StudyDatabase::OpenExisting(summary.database).rows())
      loops += std::get<double>(row.values[f.study.axes.size() + 3]);  // analysis_s
    state.ResumeTiming();
  }
  fs::remove_all(dir);
  state.counters["loops_s"] = benchmark::Counter(loops, benchmark::Counter::kAvgIterations);
}
BENCHMARK(WholeStudy)->Unit(benchmark::kMillisecond)->Iterations(3);

void Plan(benchmark::State& state) {
  Fixture& f = Fixture::get();
  for (auto _ : state) benchmark::DoNotOptimize(batch::PlanStudy(f.study, 1));
}
BENCHMARK(Plan)->Name("Plan/200")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
