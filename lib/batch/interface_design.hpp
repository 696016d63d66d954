#pragma once
// Interface design over a study (`abut design`, the paper's outlook: control of the
// gap and of the contact material): the value of one design variable (a gap, a
// bumper's stiffness or crushing force: any scene number a JSON pointer reaches)
// that keeps a response below a limit for every run of the study, or that
// minimises it. A design file is a study file (docs/study-format.md) with a
// "design" member:
//
//   "design": {"variable": {"name": "gap", "pointer": "/interfaces/*/pairs/*/gap", "range": [0, 0.05]},
//              "measure": "A.Hx", "goal": "below", "limit": 900, "tolerance": 1e-4, "scan": 9}
//
// The response of a value x is the worst (largest) `measure` over the study's runs
// (its axes: records, intensities, ...) with the variable set to x; a failed run
// counts as exceeding any limit. Every evaluation is a study of its own, run into
// DIR/evaluation-<k> (study.sqlite, runs.csv: resumable, `abut study plot` reads it).
//  - goal "below": the smallest x in the range from which on the response stays
//    <= limit: the range is scanned at `scan` equally spaced values, and the interval
//    between the largest scanned value that fails and the next one is bisected to
//    `tolerance` (the response need not be monotone elsewhere; between scan points it
//    is assumed to cross once: a finer scan checks that).
//  - goal "minimise": the x of the smallest response: the best scanned value, then
//    Brent's bounded minimiser (Boost.Math) between its neighbours, to `tolerance`.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/batch/study_runner.hpp"

namespace abut::inline batch {

struct DesignSpec {
  std::string name;        // the variable's column
  nlohmann::json pointer;  // a pointer pattern or a list of them, as an axis's
  double low = 0.0, high = 0.0;
  std::string measure;  // a peak column
  enum class Goal { kBelow, kMinimise } goal = Goal::kBelow;
  double limit = 0.0;      // kBelow
  double tolerance = 0.0;  // on the variable
  int scan = 9;            // scanned values, bounds included (>= 2)
};

struct DesignEvaluation {
  double value = 0.0;
  double response = 0.0;       // the worst measure over the runs that ended (+inf if one failed)
  std::string worst_task;      // the task label of the worst run
  std::int64_t runs = 0, failed = 0;
  std::filesystem::path folder;
  bool scan = false;  // part of the scan (else of the bisection / minimiser)
};

struct DesignResult {
  DesignSpec spec;
  std::vector<DesignEvaluation> evaluations;  // in the order run
  std::optional<double> value;                // the design; none when no value in the range meets the limit
  double response = 0.0;                      // at the design value
  std::string note;                           // why there is none, or how it was found
};

// Reads a design file: the study without "design" (parsed as a study file) and the
// spec. InputError naming the file and the field for a bad spec (a range with
// low >= high, tolerance <= 0 or not below the range, scan < 2, a missing limit for
// "below", a variable named as one of the study's axes).
struct DesignFile {
  Study study;
  DesignSpec spec;
};
[[nodiscard]] DesignFile ReadDesignFile(const std::string& path);

// Runs the evaluations into DIR/evaluation-<k>; `log` gets a line per evaluation.
DesignResult RunDesign(const DesignFile& design, const std::filesystem::path& dir, const StudyRunOptions& options,
                       std::ostream& log);

}  // namespace abut::batch
