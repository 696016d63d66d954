#include "lib/batch/interface_design.hpp"

#include <fmt/format.h>

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/io/scene_file_reader.hpp"
#include "lib/io/study_database.hpp"

namespace abut::inline batch {

namespace {

using nlohmann::json;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", path, "a readable design file (a study file with \"design\")");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

DesignSpec DesignSpecOf(const json& design, const std::string& path, const Study& study) {
  ObjectReader r(design, path, "/design");
  DesignSpec spec;
  ObjectReader v(r.required("variable", "{\"name\", \"pointer\", \"range\": [low, high]}"), path, r.pointer("variable"));
  spec.name = v.string("name");
  for (const auto& axis : study.axes)
    if (axis.name == spec.name) v.Fail("name", "a name that is not one of the study's axes");
  spec.pointer = v.required("pointer", "a JSON pointer (or a list of them) to the scene number designed");
  if (!spec.pointer.is_string() && !spec.pointer.is_array()) v.Fail("pointer", "a JSON pointer or a list of them");
  const json& range = v.required("range", "[low, high]");
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number() ||
      !(range[0].get<double>() < range[1].get<double>()))
    v.Fail("range", "[low, high] with low < high");
  spec.low = range[0].get<double>(), spec.high = range[1].get<double>();
  v.Finish();
  spec.measure = r.string("measure");
  spec.goal = r.choice("goal", {"below", "minimise"}) == "below" ? DesignSpec::Goal::kBelow : DesignSpec::Goal::kMinimise;
  if (spec.goal == DesignSpec::Goal::kBelow) spec.limit = r.number("limit");
  spec.tolerance = r.number("tolerance", (spec.high - spec.low) / 1000.0);
  if (!(spec.tolerance > 0.0 && spec.tolerance < spec.high - spec.low))
    r.Fail("tolerance", "a tolerance > 0 and smaller than the range");
  spec.scan = r.integer("scan", 9);
  if (spec.scan < 2 || spec.scan > 1000) r.Fail("scan", "an integer in [2, 1000]");
  r.Finish();
  return spec;
}

// The study of one value: the design study with the variable as a one-value axis.
Study StudyAt(const DesignFile& design, double x) {
  json document = design.study.document;
  document["axes"].push_back({{"name", design.spec.name}, {"pointer", design.spec.pointer}, {"values", {x}}});
  if (document.contains("runs"))
    for (auto& run : document["runs"]) run[design.spec.name] = x;
  return ParseStudy(document.dump(2), design.study.file.string());
}

class Evaluator {
 public:
  Evaluator(const DesignFile& design, std::filesystem::path dir, const StudyRunOptions& options, std::ostream& log)
      : design_(design), dir_(std::move(dir)), options_(options), log_(log) {}

  const DesignEvaluation& At(double x, bool scan) {
    if (const auto it = done_.find(x); it != done_.end()) return evaluations_[it->second];
    DesignEvaluation e;
    e.value = x, e.scan = scan;
    e.folder = dir_ / fmt::format("evaluation-{}", evaluations_.size());
    const Study study = StudyAt(design_, x);
    const StudyRunSummary summary = RunStudy(study, e.folder, options_, log_);
    const StudyDatabase db = StudyDatabase::OpenExisting(summary.database);
    std::size_t status = 0, measure = db.columns().size();
    for (std::size_t c = 0; c < db.columns().size(); ++c) {
      if (db.columns()[c].name == "status") status = c;
      if (db.columns()[c].name == design_.spec.measure) measure = c;
    }
    if (measure == db.columns().size() || measure <= status) {
      std::string names;
      for (std::size_t c = status + 1; c < db.columns().size(); ++c) names += (names.empty() ? "" : ", ") + db.columns()[c].name;
      throw InputError(design_.study.file.string(), "/design/measure", design_.spec.measure,
                       "a peak column of the study's runs: " + names);
    }
    e.response = -std::numeric_limits<double>::infinity();
    for (const auto& row : db.rows()) {
      ++e.runs;
      double m = std::numeric_limits<double>::infinity();
      if (std::get<std::string>(row.values[status]) != "ok") {
        ++e.failed;
      } else if (const auto* d = std::get_if<double>(&row.values[measure])) {
        m = *d;
      } else if (const auto* i = std::get_if<long long>(&row.values[measure])) {
        m = static_cast<double>(*i);
      } else {
        m = 0.0;  // NULL: a pair quantity of a pair that never closed
      }
      if (m > e.response) e.response = m, e.worst_task = study.taskLabel(row.task);
    }
    log_ << fmt::format("design: {} = {:.6g}: worst {} = {:.6g} ({}; {} runs, {} failed)\n", design_.spec.name, x,
                        design_.spec.measure, e.response, e.worst_task, e.runs, e.failed);
    done_.emplace(x, evaluations_.size());
    evaluations_.push_back(std::move(e));
    return evaluations_.back();
  }
  std::vector<DesignEvaluation> evaluations() const { return evaluations_; }

 private:
  const DesignFile& design_;
  std::filesystem::path dir_;
  StudyRunOptions options_;
  std::ostream& log_;
  std::vector<DesignEvaluation> evaluations_;
  std::map<double, std::size_t> done_;
};

}  // namespace

DesignFile ReadDesignFile(const std::string& path) {
  const std::string text = ReadText(path);
  json document = parseJsonText(text, path);
  if (!document.is_object() || !document.contains("design"))
    throw InputError(path, "/design", "(missing)", "a study file with a \"design\" member (docs/study-format.md)");
  const json design = document["design"];
  document.erase("design");
  DesignFile file{ParseStudy(document.dump(2), path), {}};
  file.spec = DesignSpecOf(design, path, file.study);
  return file;
}

DesignResult RunDesign(const DesignFile& design, const std::filesystem::path& dir, const StudyRunOptions& options,
                       std::ostream& log) {
  PrepareStudyFolder(dir);
  const DesignSpec& spec = design.spec;
  Evaluator evaluate(design, dir, options, log);
  std::vector<double> scan;
  for (int k = 0; k < spec.scan; ++k) scan.push_back(spec.low + (spec.high - spec.low) * k / (spec.scan - 1));
  std::vector<double> response;
  for (const double x : scan) response.push_back(evaluate.At(x, true).response);
  DesignResult result;
  result.spec = spec;
  if (spec.goal == DesignSpec::Goal::kBelow) {
    int last_bad = -1;
    for (int k = 0; k < spec.scan; ++k)
      if (!(response[static_cast<std::size_t>(k)] <= spec.limit)) last_bad = k;
    if (last_bad == spec.scan - 1) {
      result.note = fmt::format("no value in [{:g}, {:g}] keeps {} <= {:g}: at {} = {:g} the worst is {:.6g} ({})",
                                spec.low, spec.high, spec.measure, spec.limit, spec.name, spec.high, response.back(),
                                evaluate.evaluations().back().worst_task);
    } else if (last_bad < 0) {
      result.value = spec.low, result.response = response.front();
      result.note = fmt::format("the whole range keeps {} <= {:g}: the design is its lower end", spec.measure, spec.limit);
    } else {
      double bad = scan[static_cast<std::size_t>(last_bad)], good = scan[static_cast<std::size_t>(last_bad) + 1];
      double good_response = response[static_cast<std::size_t>(last_bad) + 1];
      while (good - bad > spec.tolerance) {
        const double mid = 0.5 * (bad + good);
        const double r = evaluate.At(mid, false).response;
        if (r <= spec.limit) good = mid, good_response = r;
        else bad = mid;
      }
      result.value = good, result.response = good_response;
      result.note = fmt::format("bisected between {:g} (fails) and {:g} to {:g}", bad, good, spec.tolerance);
    }
  } else {
    std::size_t best = 0;
    for (std::size_t k = 1; k < response.size(); ++k)
      if (response[k] < response[best]) best = k;
    const double lo = scan[best == 0 ? 0 : best - 1], hi = scan[std::min(best + 1, scan.size() - 1)];
    // Brent on s in [0, 1], x = lo + s (hi - lo): Boost's stopping test,
    // |x - mid| <= 2 tol (|x| + 1/4), assumes |x| ~ 1; tol = 2^(1 - bits) <= tolerance / (1.25 (hi - lo)).
    const double scaled = spec.tolerance / (1.25 * (hi - lo));
    const int bits = std::max(4, std::min(26, 1 + static_cast<int>(std::ceil(-std::log2(scaled)))));
    std::uintmax_t iterations = 100;
    const auto [s, r] = boost::math::tools::brent_find_minima(
        [&](double v) { return evaluate.At(lo + v * (hi - lo), false).response; }, 0.0, 1.0, bits, iterations);
    const double x = lo + s * (hi - lo);
    result.value = response[best] <= r ? scan[best] : x;
    result.response = std::min(response[best], r);
    result.note = fmt::format("Brent's minimiser in [{:g}, {:g}] around the best scanned value, {} iterations", lo, hi,
                              iterations);
  }
  result.evaluations = evaluate.evaluations();
  return result;
}

}  // namespace abut::batch
