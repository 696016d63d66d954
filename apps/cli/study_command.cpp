// `abut study`: parameter studies (docs/study-format.md).
//
//   abut study STUDY.json --out DIR [--jobs N] [--task I --of N] [--no-progress]
//   mpirun -np N abut study STUDY.json --out DIR
//   abut study merge DIR [DIR...] [--out DIR]
//   abut study show STUDY.json [--task I]
//   abut study plot DIR --y COLUMN[,COLUMN...] --x AXIS [--out FILE.png]
//
// Exit codes: 0 success (failed runs are rows, not a failure of the study), 2 bad
// input (nothing run), 1 anything else; 130 / 143 when interrupted (the rows of the
// finished runs are kept: rerun the command to resume).
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <ostream>
#include <regex>
#include <thread>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/study_plot.hpp"
#include "lib/batch/mpi_workers.hpp"
#include "lib/batch/study_runner.hpp"
#include "lib/batch/study_task.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/study_database.hpp"
#include "lib/io/study_file.hpp"
#include "lib/io/study_merge.hpp"

namespace abut::cli {

namespace {

namespace fs = std::filesystem;

void PrintStudyHelp(std::ostream& out) {
  out << "usage: abut study STUDY.json --out DIR [--jobs N] [--task I --of N] [--no-progress]\n"
         "       mpirun -np N abut study STUDY.json --out DIR\n"
         "       abut study merge DIR [DIR...] [--out DIR]\n"
         "       abut study show STUDY.json [--task I]\n"
         "       abut study plot DIR --y COLUMN[,COLUMN...] --x AXIS [--out FILE.png]\n\n"
         "Runs every task of a study file (a base scene and the axes that vary it, docs/study-format.md)\n"
         "and writes one row per run to DIR/study.sqlite (table runs: task, the axes, status, message,\n"
         "wall_s, the peaks <structure>.Hx ... and <pair>.N ...) and DIR/runs.csv. Every task's scene is\n"
         "checked before any runs. Rerunning on the same DIR resumes: finished runs are skipped; a\n"
         "different study or base scene there is an error. A failed run is a row with its message.\n\n"
         "  --out DIR        the output folder (created)\n"
         "  --jobs N         worker threads (default: the number of cores)\n"
         "  --task I --of N  run only the tasks t with t % N == I (0 <= I < N), e.g. one of a Slurm job\n"
         "                   array (--task $SLURM_ARRAY_TASK_ID); writes DIR/study-shard-I-of-N.sqlite\n"
         "  --no-progress    no progress line (on a terminal it is redrawn in place; otherwise a line\n"
         "                   per minute)\n\n"
         "Under mpirun every rank is one worker; rank 0 hands out the tasks one at a time and writes\n"
         "the database (abut built with Open MPI: `abut study --help` says whether it was).\n"
         "  merge  joins the shard databases found in the folders into DIR/study.sqlite and runs.csv\n"
         "         of the first folder (or of --out), checking they belong to the same study\n"
         "  show   lists the tasks, or prints one task's scene document as the study runs it (file names\n"
         "         absolute, no history, storey peaks on), which `abut run` accepts as it is\n"
         "  plot   a PNG of peak columns against a numeric axis, a line per value of the other axes\n\n"
      << "This abut was built " << (mpiAvailable() ? "with" : "without") << " MPI.\n"
      << "Exit codes: 0 success, 1 failure, 2 bad input, 130/143 interrupted (rerun to resume).\n";
}

int RunShow(const Args& args, std::ostream& out) {
  std::optional<std::string> file;
  std::optional<int> task;
  for (Arguments a(args); a.Next();) {
    if (a.current() == "--task") task = parseInteger("--task", a.Value(), 0);
    else if (!a.current().empty() && a.current()[0] == '-') throw InputError(kCommandLine, a.current(), "", "an option of `abut study show`");
    else if (!file) file = a.current();
    else throw InputError(kCommandLine, "STUDY.json", a.current(), "one study file");
  }
  if (!file) throw InputError(kCommandLine, "STUDY.json", "(missing)", "a study file");
  const Study study = ReadStudyFile(*file);
  if (task) {
    if (*task >= study.taskCount())
      throw InputError(kCommandLine, "--task", std::to_string(*task), fmt::format("a task of the study, 0 ... {}", study.taskCount() - 1));
    out << batch::taskSceneDocument(study, *task).dump(2) << "\n";
    return 0;
  }
  out << fmt::format("{}: {} tasks ({}), base scene {}\n", study.file.string(), study.taskCount(), study.mode,
                     study.scene_file.string());
  for (std::int64_t t = 0; t < study.taskCount(); ++t) out << study.taskLabel(t) << "\n";
  return 0;
}

int RunMerge(const Args& args, std::ostream& out) {
  std::vector<fs::path> folders;
  std::optional<fs::path> dest;
  for (Arguments a(args); a.Next();) {
    if (a.current() == "--out") dest = a.Value();
    else if (!a.current().empty() && a.current()[0] == '-') throw InputError(kCommandLine, a.current(), "", "an option of `abut study merge`");
    else folders.emplace_back(a.current());
  }
  if (folders.empty()) throw InputError(kCommandLine, "DIR", "(missing)", "at least one folder of shard databases");
  static const std::regex shard_name(R"(study-shard-\d+-of-\d+\.sqlite)");
  std::vector<fs::path> shards;
  for (const auto& folder : folders) {
    if (!fs::is_directory(folder)) throw InputError(kCommandLine, "DIR", folder.string(), "a folder of shard databases");
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder))
      if (std::regex_match(entry.path().filename().string(), shard_name)) found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    shards.insert(shards.end(), found.begin(), found.end());
  }
  if (shards.empty())
    throw InputError(kCommandLine, "DIR", folders.front().string(), "folders holding study-shard-I-of-N.sqlite files");
  const fs::path dir = dest.value_or(folders.front());
  batch::PrepareStudyFolder(dir);
  const MergeSummary m = MergeStudyDatabases(shards, studyDatabasePath(dir, 0, 1));
  out << fmt::format("merged {} shard databases, {} rows, into {}\n", shards.size(), m.rows,
                     studyDatabasePath(dir, 0, 1).string());
  if (!m.missing.empty()) out << fmt::format("note: {} tasks have no row yet (their shards have not finished)\n", m.missing.size());
  return 0;
}

void PrintOutcome(std::ostream& out, const std::string& file, const batch::StudyRunSummary& s, const std::string& workers) {
  out << fmt::format("study {}: {} runs ({} failed){} in {:.3f} s on {}; {}\n", file, s.ran, s.failed,
                     s.skipped > 0 ? fmt::format(", {} done before", s.skipped) : std::string(), s.wall_s, workers,
                     s.database.string());
}

int RunStudyRuns(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> file, dir;
  std::optional<int> jobs, task, of;
  bool progress = true;
  for (Arguments a(args); a.Next();) {
    const std::string& o = a.current();
    if (o == "--help" || o == "-h") {
      PrintStudyHelp(out);
      return 0;
    } else if (o == "--out") {
      dir = a.Value();
    } else if (o == "--jobs") {
      jobs = parseInteger(o, a.Value(), 1);
    } else if (o == "--task") {
      task = parseInteger(o, a.Value(), 0);
    } else if (o == "--of") {
      of = parseInteger(o, a.Value(), 1);
    } else if (o == "--no-progress") {
      progress = false;
    } else if (!o.empty() && o[0] == '-') {
      throw InputError(kCommandLine, o, "", "an option of `abut study` (see abut study --help)");
    } else if (!file) {
      file = o;
    } else {
      throw InputError(kCommandLine, "STUDY.json", o, "one study file");
    }
  }
  if (!file) throw InputError(kCommandLine, "STUDY.json", "(missing)", "a study file (abut study --help)");
  if (!dir) throw InputError(kCommandLine, "--out", "(missing)", "an output folder");
  if (task.has_value() != of.has_value()) throw InputError(kCommandLine, task ? "--of" : "--task", "(missing)", "--task I and --of N together");
  if (task && *task >= *of) throw InputError(kCommandLine, "--task", std::to_string(*task), fmt::format("a shard 0 ... {} of --of {}", *of - 1, *of));

  const MpiLaunch launch = detectMpiLaunch();
  batch::StudyRunOptions options;
  options.jobs = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  options.shard = task.value_or(0);
  options.shards = of.value_or(1);
  options.progress = progress;
  options.terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) != 0;
  if (launch.processes > 1) {
    if (jobs) throw InputError(kCommandLine, "--jobs", std::to_string(*jobs), "no --jobs under mpirun (each rank is one worker: use -np)");
    const MpiStudySummary m = RunStudyOnMpi(*file, *dir, options, err, launch);
    if (m.rank == 0) PrintOutcome(out, *file, m.study, fmt::format("{} MPI ranks", m.ranks));
    return 0;
  }
  const Study study = ReadStudyFile(*file);
  PrintOutcome(out, *file, batch::RunStudy(study, *dir, options, err), fmt::format("{} threads", options.jobs));
  return 0;
}

}  // namespace

int RunStudyCommand(const Args& args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && args.front() == "merge") return RunMerge(Args(args.begin() + 1, args.end()), out);
  if (!args.empty() && args.front() == "show") return RunShow(Args(args.begin() + 1, args.end()), out);
  if (!args.empty() && args.front() == "plot") return RunStudyPlot(Args(args.begin() + 1, args.end()), out, err);
  return RunStudyRuns(args, out, err);
}

}  // namespace abut::cli
