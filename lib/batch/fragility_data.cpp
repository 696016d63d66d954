#include "lib/batch/fragility_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "lib/core/errors.hpp"

namespace abut::inline batch {

namespace {

std::string cellText(const StudyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const auto* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return "NULL";
}

double cellNumber(const StudyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return std::nan("");
}

// The columns of the query, checked against the table.
struct Columns {
  std::size_t status = 0, measure = 0, intensity = 0;
  std::size_t record = static_cast<std::size_t>(-1);
  std::vector<std::pair<std::size_t, std::string>> where;
  std::vector<std::size_t> free_axes;  // axes neither the intensity, the record nor filtered
};

std::size_t ColumnOf(const StudyDatabase& db, const std::string& name, const std::string& option) {
  const auto& columns = db.columns();
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == name) return c;
  std::string names;
  for (const auto& c : columns) names += (names.empty() ? "" : ", ") + c.name;
  throw InputError(db.path().string(), option, name, "a column of the study's runs table: " + names);
}

Columns ResolveColumns(const StudyDatabase& db, const FragilityQuery& q) {
  const std::string source = db.path().string();
  Columns c;
  c.status = ColumnOf(db, "status", "status");
  c.measure = ColumnOf(db, q.measure, "--measure");
  if (c.measure <= c.status || db.columns()[c.measure].kind == StudyColumn::Kind::kText)
    throw InputError(source, "--measure", q.measure, "a peak column (after \"status\"), e.g. A.storey1.drift_x");
  c.intensity = ColumnOf(db, q.intensity, "--intensity");
  if (c.intensity >= c.status || db.columns()[c.intensity].kind != StudyColumn::Kind::kReal)
    throw InputError(source, "--intensity", q.intensity, "a numeric axis of the study (a column before \"status\")");
  if (!q.record.empty()) {
    c.record = ColumnOf(db, q.record, "--record");
    if (c.record >= c.status || c.record == c.intensity)
      throw InputError(source, "--record", q.record, "an axis of the study other than the intensity");
  }
  for (const auto& [axis, value] : q.where) {
    const std::size_t w = ColumnOf(db, axis, "--where");
    if (w >= c.status || w == c.intensity)
      throw InputError(source, "--where", axis + "=" + value, "an axis other than the intensity");
    c.where.emplace_back(w, value);
  }
  for (std::size_t a = 0; a < c.status; ++a) {
    const bool filtered = std::any_of(c.where.begin(), c.where.end(), [&](const auto& w) { return w.first == a; });
    if (a != c.intensity && a != c.record && !filtered) c.free_axes.push_back(a);
  }
  return c;
}

bool Matches(const StudyValue& cell, const std::string& wanted) {
  if (const auto* s = std::get_if<std::string>(&cell))
    return *s == wanted || std::filesystem::path(*s).filename().string() == wanted;
  const double v = cellNumber(cell);
  try {
    std::size_t used = 0;
    const double w = std::stod(wanted, &used);
    return used == wanted.size() && std::abs(v - w) <= 1e-12 * std::max(std::abs(v), std::abs(w));
  } catch (const std::exception&) {
    return false;
  }
}

// The rows the query uses, after the filters, with the free axes checked constant.
std::vector<const StudyRow*> SelectRows(const StudyDatabase& db, const std::vector<StudyRow>& rows, const Columns& c,
                                        const FragilityQuery& q) {
  std::vector<const StudyRow*> selected;
  for (const auto& row : rows) {
    const bool keep = std::all_of(c.where.begin(), c.where.end(),
                                  [&](const auto& w) { return Matches(row.values[w.first], w.second); });
    if (keep) selected.push_back(&row);
  }
  if (selected.empty()) {
    std::string filters;
    for (const auto& [axis, value] : q.where) filters += (filters.empty() ? "" : ", ") + axis + "=" + value;
    throw InputError(db.path().string(), q.where.empty() ? "runs" : "--where", filters.empty() ? "(none)" : filters,
                     "a study with runs that match");
  }
  for (const std::size_t a : c.free_axes) {
    std::set<std::string> values;
    for (const StudyRow* row : selected) values.insert(cellText(row->values[a]));
    if (values.size() > 1) {
      std::string list;
      for (const auto& v : values) list += (list.empty() ? "" : ", ") + v;
      throw InputError(db.path().string(), db.columns()[a].name, list,
                       fmt::format("one value among the runs fitted: choose one with --where {}=VALUE{}",
                                   db.columns()[a].name, q.record.empty() ? " (or name it --record)" : ""));
    }
  }
  return selected;
}

double IntensityOf(const StudyDatabase& db, const StudyRow& row, const Columns& c) {
  const double x = cellNumber(row.values[c.intensity]);
  if (!(x > 0.0) || !std::isfinite(x))
    throw InputError(db.path().string(), fmt::format("task {}/{}", row.task, db.columns()[c.intensity].name),
                     cellText(row.values[c.intensity]), "an intensity > 0");
  return x;
}

bool Failed(const StudyRow& row, const Columns& c) { return cellText(row.values[c.status]) != "ok"; }

}  // namespace

StripeData fragilityStripes(const StudyDatabase& db, const FragilityQuery& query) {
  const auto rows = db.rows();
  const Columns c = ResolveColumns(db, query);
  std::map<double, FragilityStripe> by_intensity;
  StripeData data;
  for (const StudyRow* row : SelectRows(db, rows, c, query)) {
    const double x = IntensityOf(db, *row, c);
    bool exceeded = false;
    if (Failed(*row, c)) {
      if (query.failed == FailedRuns::kExclude) {
        ++data.failed_excluded;
        continue;
      }
      ++data.failed_exceeding;
      exceeded = true;
    } else {
      exceeded = cellNumber(row->values[c.measure]) >= query.limit;
    }
    auto& stripe = by_intensity[x];
    stripe.intensity = x;
    ++stripe.runs;
    stripe.exceeded += exceeded ? 1 : 0;
    ++data.runs_used;
  }
  if (by_intensity.empty())
    throw InputError(db.path().string(), "runs", fmt::format("{} failed", data.failed_excluded),
                     "runs that ended (every selected run failed; --failed exceed counts them as exceeding)");
  for (const auto& [x, stripe] : by_intensity) data.stripes.push_back(stripe);
  return data;
}

LimitIntensity idaLimitIntensity(const std::vector<std::pair<double, double>>& points, double limit,
                                 FailedRuns failed) {
  double x0 = 0.0, m0 = 0.0;  // the curve starts at the origin
  for (const auto& [x, m] : points) {
    if (std::isnan(m)) {
      if (failed == FailedRuns::kExceed) return {x, true};
      continue;  // excluded: the curve goes on through the next run that ended
    }
    if (m >= limit) return {x0 + (limit - m0) / (m - m0) * (x - x0), true};  // m0 < limit <= m
    x0 = x, m0 = m;
  }
  return {points.back().first, false};
}

IdaData idaCurves(const StudyDatabase& db, const FragilityQuery& query) {
  if (query.record.empty()) throw InputError("<api>", "--record", "(missing)", "the record axis of an IDA");
  const auto rows = db.rows();
  const Columns c = ResolveColumns(db, query);
  IdaData data;
  std::map<std::string, std::size_t> curve_of;
  for (const StudyRow* row : SelectRows(db, rows, c, query)) {
    const std::string record = cellText(row->values[c.record]);
    auto [it, added] = curve_of.emplace(record, data.curves.size());
    if (added) data.curves.push_back({record, {}, {}});
    double m = cellNumber(row->values[c.measure]);
    if (Failed(*row, c)) {
      m = std::nan("");
      ++(query.failed == FailedRuns::kExclude ? data.failed_excluded : data.failed_exceeding);
    }
    data.curves[it->second].points.emplace_back(IntensityOf(db, *row, c), m);
  }
  for (auto& curve : data.curves) {
    std::sort(curve.points.begin(), curve.points.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    for (std::size_t k = 1; k < curve.points.size(); ++k)
      if (curve.points[k].first == curve.points[k - 1].first)
        throw InputError(db.path().string(), "--record", query.record,
                         fmt::format("one run per record and intensity (record {} has two at {} = {})", curve.record,
                                     query.intensity, curve.points[k].first));
    curve.limit = idaLimitIntensity(curve.points, query.limit, query.failed);
  }
  // A record whose every run failed, with failed runs left out, has no curve.
  std::erase_if(data.curves, [](const IdaCurve& curve) {
    return std::all_of(curve.points.begin(), curve.points.end(), [](const auto& p) { return std::isnan(p.second); }) &&
           !curve.limit.reached;
  });
  if (data.curves.empty())
    throw InputError(db.path().string(), "runs", fmt::format("{} failed", data.failed_excluded),
                     "runs that ended (every selected run failed; --failed exceed counts them as exceeding)");
  return data;
}

}  // namespace abut::batch
