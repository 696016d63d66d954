#pragma once
// Incremental dynamic analysis by hunt and fill (Vamvatsikos & Cornell 2004,
// "Applied incremental dynamic analysis", Earthquake Spectra 20): every curve (a
// combination of the study's axis values: a record, a gap, ...) is run at growing
// intensities until its limit state is reached, then the bracket is bisected. An IDA
// file is a study file (docs/study-format.md, axes as a product) with an "ida" member:
//
//   "ida": {"intensity": {"name": "sa", "pointer": "/ground_motions/0/scale_to/sa",
//                         "first": 1, "step": 1, "growth": 1.5, "max": 20},
//           "limit": {"measure": "J-J y=36.75.penetration", "value": 0.003},
//           "fill": 4}
//
// Hunt: x_1 = first, x_{k+1} = x_k + step growth^(k-1), until the measure reaches the
// limit, or the run fails (a numerical failure counts as the limit state: collapse,
// e.g. the loss of the P-property the paper calls instability), or x would pass max
// (the curve is then censored at its last intensity). Fill: `fill` bisections of
// [last intensity below, first at or above] (from 0 when the first run is already
// at the limit). The curves advance together, one round of runs at a time, each round
// a study of its own in DIR/round-<k> (run on all workers); at the end every run is
// gathered into DIR/study.sqlite and runs.csv as one study ("runs" mode, the intensity
// an axis), which `abut fragility DIR --method ida --record AXIS --intensity NAME`
// reads like any other.
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/batch/study_runner.hpp"

namespace abut::inline batch {

struct IdaSpec {
  std::string name;        // the intensity's column
  nlohmann::json pointer;  // where it goes in the scene (a pattern or a list)
  double first = 0.0, step = 0.0, growth = 1.0, max = 0.0;
  std::string measure;
  double limit = 0.0;
  int fill = 3;
};

struct IdaFile {
  std::string path;
  nlohmann::json document;  // the study document without "ida"
  Study base;               // the study the curves come from (its tasks are the curves)
  IdaSpec spec;
};

// InputError naming the file and field for a bad "ida" member (first <= 0, step <= 0,
// growth < 1, max < first, fill < 0 or > 20, an intensity named as an axis) or a study
// that is not a product of axes.
[[nodiscard]] IdaFile ReadIdaFile(const std::string& path);

struct IdaCurveTrace {
  std::string label;  // the base study's task label ("task 2 (record = elCentro.AT2, gap = 0.02)")
  std::vector<std::pair<double, double>> points;  // (intensity, measure) in the order run; NaN: failed
  std::optional<double> below, above;  // the final bracket of the limit intensity (above: none if censored)
};

struct IdaTraceResult {
  std::vector<IdaCurveTrace> curves;
  int rounds = 0, runs = 0;
  std::filesystem::path database;
};

// DIR must not hold a study.sqlite already (InputError).
IdaTraceResult RunIdaTracing(const IdaFile& ida, const std::filesystem::path& dir, const StudyRunOptions& options,
                             std::ostream& log);

}  // namespace abut::batch
