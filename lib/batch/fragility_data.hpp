#pragma once
// The data a fragility fit (lib/studies/fragility_fit.hpp) needs, read from a study's
// results table (docs/study-format.md): which runs exceeded a limit on one peak
// column, grouped by an intensity axis.
//
//  - Stripes (multiple-stripe analysis): every run at one intensity value is a trial;
//    it exceeded when measure >= limit.
//  - IDA: one curve per value of a record axis, the measure against the intensity,
//    starting at (0, 0) (no shaking, no response); the record's limit intensity is the
//    first crossing of the limit, linearly interpolated between the two intensities
//    around it; a record that never crosses is censored at its largest intensity.
//
// Every axis but the intensity and the record must have one value among the runs
// used: `where` filters (axis = value; a text value also matches by its file name,
// records being paths; the record axis may be filtered too) select it, and an axis left varying is an InputError naming it and its values
// (a fit must not mix gaps or laws silently). Failed runs (status "failed": a
// numerical failure, e.g. the loss of the P-property the paper calls instability)
// are either left out (counted) or taken as exceeding the limit: in IDA the limit
// intensity of a record that fails at IM_k before it crosses is IM_k (the lowest
// intensity at which it is known to be beyond the limit).
#include <string>
#include <utility>
#include <vector>

#include "lib/io/study_database.hpp"
#include "lib/studies/fragility_fit.hpp"

namespace abut::inline batch {

enum class FailedRuns { kExclude, kExceed };

struct FragilityQuery {
  std::string measure;    // a numeric column after "status" (a peak)
  double limit = 0.0;     // exceeded when measure >= limit
  std::string intensity;  // a numeric axis, values > 0
  std::string record;     // IDA: the axis whose values are the curves; "" for stripes
  std::vector<std::pair<std::string, std::string>> where;  // axis = value (as text)
  FailedRuns failed = FailedRuns::kExclude;
};

struct StripeData {
  std::vector<FragilityStripe> stripes;  // by increasing intensity
  int runs_used = 0;
  int failed_excluded = 0;  // failed runs left out
  int failed_exceeding = 0;  // failed runs counted as exceeding
};

struct IdaCurve {
  std::string record;  // the record axis value as text
  std::vector<std::pair<double, double>> points;  // (intensity, measure) by intensity; a failed run's measure is NaN
  LimitIntensity limit;
};

struct IdaData {
  std::vector<IdaCurve> curves;  // in the order of the records' first rows
  int failed_excluded = 0;
  int failed_exceeding = 0;
};

// InputError (source the database file, field the option name: "--measure",
// "--intensity", "--record", "--where") for a column that is missing or of the
// wrong kind, an intensity <= 0, an axis left varying, or no runs left.
[[nodiscard]] StripeData fragilityStripes(const StudyDatabase& db, const FragilityQuery& query);
[[nodiscard]] IdaData idaCurves(const StudyDatabase& db, const FragilityQuery& query);

// The limit intensity of one IDA curve by the rule above (points sorted by intensity).
[[nodiscard]] LimitIntensity idaLimitIntensity(const std::vector<std::pair<double, double>>& points, double limit,
                                               FailedRuns failed);

}  // namespace abut::batch
