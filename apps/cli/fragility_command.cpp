// `abut fragility`: a lognormal fragility function fitted by maximum likelihood to a
// study's runs (lib/batch/fragility_data.hpp, lib/studies/fragility_fit.hpp): the
// probability that a peak exceeds a limit, against an intensity axis.
//
// Sample runs:
//   abut fragility out/ida --measure "J-J y=14.25.penetration" --limit 0.003 --intensity sa --record record
//   abut fragility out/msa --measure A.storey2.drift_x --limit 0.01 --intensity pga --where gap=0.02 --json
//
// Exit codes: 0 success, 1 gnuplot failed, 2 bad input (also: data without a maximum-likelihood fit).
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "lib/batch/fragility_data.hpp"
#include "lib/batch/study_runner.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"

namespace abut::cli {

namespace {

void PrintFragilityHelp(std::ostream& out) {
  out << "usage: abut fragility DIR --measure COLUMN --limit X --intensity AXIS [--record AXIS]\n"
         "                      [--method stripes|ida] [--where AXIS=VALUE]... [--failed exclude|exceed]\n"
         "                      [--confidence C] [--json] [--out FOLDER]\n\n"
         "A lognormal fragility P(COLUMN >= X | IM) = Phi(ln(IM / median) / beta), fitted by maximum\n"
         "likelihood to the runs of the study in DIR (its study.sqlite):\n"
         "  stripes (default)  multiple stripes: at every value of the intensity axis, the fraction of runs\n"
         "                     exceeding (binomial likelihood, Baker 2015); the records are the runs of a stripe;\n"
         "  ida                per value of the record axis, the intensity where the curve COLUMN(IM), from\n"
         "                     (0, 0), first reaches X (interpolated); a record that never does is censored\n"
         "                     at its largest intensity.\n"
         "Every axis but the intensity and the record must have one value among the runs (select it with\n"
         "--where; a record may be named by its file name). Prints the median and beta with their\n"
         "confidence intervals.\n\n"
         "  --measure COLUMN    a peak column, e.g. A.storey2.drift_x or \"J-J y=14.25.penetration\"\n"
         "  --limit X           the limit, > 0, in the column's unit\n"
         "  --intensity AXIS    the numeric axis of intensities (values > 0), e.g. a scale, PGA or Sa(T1)\n"
         "  --record AXIS       the record axis (required by ida; for stripes it may vary)\n"
         "  --method M          stripes (default) or ida\n"
         "  --where AXIS=VALUE  keep the runs with that axis value (repeatable)\n"
         "  --failed MODE       failed runs (e.g. loss of the P-property): exclude (default; counted)\n"
         "                      or exceed (counted as exceeding the limit: collapse)\n"
         "  --confidence C      of the intervals, in (0, 1) (default 0.95)\n"
         "  --json              print the result as JSON\n"
         "  --out FOLDER        write fragility.json and fragility.png (gnuplot) there, atomically\n\n"
         "Exit codes: 0 success, 1 gnuplot failed, 2 bad input or data without a fit.\n";
}

struct FragilityArguments {
  std::optional<std::string> dir, out;
  FragilityQuery query;
  std::optional<double> limit;
  double confidence = 0.95;
  bool ida = false, as_json = false, help = false;
};

FragilityArguments ParseArguments(const Args& args) {
  FragilityArguments p;
  for (Arguments a(args); a.Next();) {
    const std::string& o = a.current();
    if (o == "--help" || o == "-h") {
      p.help = true;
    } else if (o == "--measure") {
      p.query.measure = a.Value();
    } else if (o == "--limit") {
      p.limit = parsePositive(o, a.Value());
    } else if (o == "--intensity") {
      p.query.intensity = a.Value();
    } else if (o == "--record") {
      p.query.record = a.Value();
    } else if (o == "--method") {
      p.ida = parseChoice(o, a.Value(), {"stripes", "ida"}) == "ida";
    } else if (o == "--where") {
      const std::string w = a.Value();
      const auto eq = w.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == w.size())
        throw InputError(kCommandLine, o, w, "AXIS=VALUE");
      p.query.where.emplace_back(w.substr(0, eq), w.substr(eq + 1));
    } else if (o == "--failed") {
      p.query.failed = parseChoice(o, a.Value(), {"exclude", "exceed"}) == "exceed" ? FailedRuns::kExceed
                                                                                   : FailedRuns::kExclude;
    } else if (o == "--confidence") {
      p.confidence = parseNumber(o, a.Value(), {.min = 0.0, .max = 1.0, .min_open = true, .max_open = true});
    } else if (o == "--json") {
      p.as_json = true;
    } else if (o == "--out") {
      p.out = a.Value();
    } else if (!o.empty() && o[0] == '-') {
      throw InputError(kCommandLine, o, "",
                       "an option of `abut fragility` (--measure, --limit, --intensity, --record, --method, --where, --failed, "
                       "--confidence, --json, --out, --help)");
    } else if (!p.dir) {
      p.dir = o;
    } else {
      throw InputError(kCommandLine, "DIR", o, "one study output folder");
    }
  }
  if (p.help) return p;
  if (!p.dir) throw InputError(kCommandLine, "DIR", "(missing)", "a study output folder");
  if (p.query.measure.empty()) throw InputError(kCommandLine, "--measure", "(missing)", "a peak column");
  if (!p.limit) throw InputError(kCommandLine, "--limit", "(missing)", "a limit > 0");
  if (p.query.intensity.empty()) throw InputError(kCommandLine, "--intensity", "(missing)", "the intensity axis");
  if (p.ida && p.query.record.empty())
    throw InputError(kCommandLine, "--record", "(missing)", "the record axis: --method ida needs one curve per record");
  p.query.limit = *p.limit;
  return p;
}

// The fragility and its data as the JSON `--json` prints and fragility.json holds.
nlohmann::json resultJson(const FragilityArguments& p, const LognormalFragility& f, const nlohmann::json& data) {
  nlohmann::json j = {{"method", p.ida ? "ida" : "stripes"},
                      {"measure", p.query.measure},
                      {"limit", p.query.limit},
                      {"intensity", p.query.intensity},
                      {"median", f.median},
                      {"beta", f.beta},
                      {"median_interval", {f.median_low, f.median_high}},
                      {"beta_interval", {f.beta_low, f.beta_high}},
                      {"confidence", f.confidence},
                      {"interval_method", f.interval_method},
                      {"log_likelihood", f.log_likelihood},
                      {"failed_runs", p.query.failed == FailedRuns::kExceed ? "exceed" : "exclude"}};
  j.update(data);
  nlohmann::json where = nlohmann::json::object();
  for (const auto& [axis, value] : p.query.where) where[axis] = value;
  j["where"] = where;
  return j;
}

// The fitted curve from 0 to a little beyond the largest intensity.
PlotSeries fittedCurve(const LognormalFragility& f, double largest) {
  PlotSeries s;
  s.title = fmt::format("lognormal: median {:.4g}, beta {:.3f}", f.median, f.beta);
  s.color = "#1f77b4";
  const double top = std::max(largest, f.median * std::exp(2.0 * f.beta)) * 1.1;
  for (int k = 1; k <= 200; ++k) {
    const double x = top * k / 200.0;
    s.x.push_back(x), s.y.push_back(f.probability(x));
  }
  return s;
}

Figure fragilityFigure(const FragilityArguments& p, const LognormalFragility& f, const StripeData* stripes,
                       const IdaData* ida) {
  Figure figure;
  figure.title = fmt::format("P({} >= {:g} | {})", p.query.measure, p.query.limit, p.query.intensity);
  PlotPanel fit;
  fit.title = "fragility";
  fit.xlabel = p.query.intensity;
  fit.ylabel = "probability of exceeding";
  fit.key = "bottom right";
  fit.ymin = 0.0, fit.ymax = 1.0;
  fit.markers.push_back({f.median, "median"});
  PlotSeries observed;
  observed.style = "points";
  observed.point_size = 1.2;
  observed.color = "#d62728";
  double largest = 0.0;
  if (stripes) {
    observed.title = "observed fraction per stripe";
    for (const auto& s : stripes->stripes) {
      observed.x.push_back(s.intensity), observed.y.push_back(static_cast<double>(s.exceeded) / s.runs);
      largest = std::max(largest, s.intensity);
    }
  } else {
    observed.title = "records reaching the limit (empirical CDF)";
    std::vector<double> reached;
    for (const auto& c : ida->curves) {
      if (c.limit.reached) reached.push_back(c.limit.intensity);
      largest = std::max(largest, c.points.back().first);
    }
    std::sort(reached.begin(), reached.end());
    for (std::size_t k = 0; k < reached.size(); ++k)
      observed.x.push_back(reached[k]), observed.y.push_back((k + 0.5) / static_cast<double>(ida->curves.size()));
  }
  fit.series = {fittedCurve(f, largest), observed};
  if (ida) {
    PlotPanel curves;
    curves.title = "IDA curves";
    curves.xlabel = p.query.measure;
    curves.ylabel = p.query.intensity;
    curves.key = ida->curves.size() <= 12 ? "top left" : "off";
    for (const auto& c : ida->curves) {
      PlotSeries s;
      s.title = c.record.find('/') != std::string::npos ? std::filesystem::path(c.record).filename().string()
                                                         : p.query.record + " = " + c.record;
      s.style = "linespoints";
      s.x.push_back(0.0), s.y.push_back(0.0);
      for (const auto& [x, m] : c.points) s.x.push_back(m), s.y.push_back(x);
      curves.series.push_back(std::move(s));
    }
    curves.markers.push_back({p.query.limit, "limit"});
    figure.panels.push_back(std::move(curves));
  }
  figure.panels.push_back(std::move(fit));
  figure.cols = static_cast<int>(figure.panels.size());
  figure.width = 700 * figure.cols;
  figure.height = 600;
  return figure;
}

}  // namespace

int RunFragilityCommand(const Args& args, std::ostream& out, std::ostream& err) {
  const FragilityArguments p = ParseArguments(args);
  if (p.help) {
    PrintFragilityHelp(out);
    return 0;
  }
  std::optional<AtomicOutput> output;
  if (p.out) output.emplace(*p.out);  // checks the target before any work
  const auto db_path = batch::studyDatabasePath(*p.dir, 0, 1);
  if (!std::filesystem::is_regular_file(db_path))
    throw InputError(kCommandLine, "DIR", *p.dir, "a folder with a study.sqlite (run or merge the study first)");
  const StudyDatabase db = StudyDatabase::OpenExisting(db_path);

  std::optional<StripeData> stripes;
  std::optional<IdaData> ida;
  LognormalFragility f;
  nlohmann::json data;
  const auto fitted = [&](auto fit) {  // the fit's own errors name the study
    try {
      return fit();
    } catch (const InputError& e) {
      throw InputError(db_path.string(), fmt::format("{} >= {:g} ({})", p.query.measure, p.query.limit, e.field()),
                       e.value(), e.expected());
    }
  };
  if (!p.ida) {
    stripes = fragilityStripes(db, p.query);
    f = fitted([&] { return fitStripes(stripes->stripes, p.confidence); });
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : stripes->stripes)
      list.push_back({{"intensity", s.intensity}, {"runs", s.runs}, {"exceeded", s.exceeded}});
    data = {{"stripes", list}, {"n_runs", stripes->runs_used}, {"failed_excluded", stripes->failed_excluded},
            {"failed_exceeding", stripes->failed_exceeding}};
  } else {
    ida = idaCurves(db, p.query);
    std::vector<LimitIntensity> limits;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : ida->curves) {
      limits.push_back(c.limit);
      list.push_back({{"record", c.record}, {"limit_intensity", c.limit.intensity}, {"reached", c.limit.reached}});
    }
    f = fitted([&] { return fitLimitIntensities(limits, p.confidence); });
    data = {{"records", list}, {"n_records", ida->curves.size()}, {"failed_excluded", ida->failed_excluded},
            {"failed_exceeding", ida->failed_exceeding}};
  }
  const nlohmann::json result = resultJson(p, f, data);
  const int excluded = result["failed_excluded"].get<int>();
  if (excluded > 0)
    err << fmt::format("abut fragility: {} failed run(s) left out (--failed exceed counts them as exceeding)\n",
                       excluded);
  if (p.as_json) {
    out << result.dump(2) << "\n";
  } else {
    out << fmt::format("fragility of {} >= {:g} against {} ({}, {})\n", p.query.measure, p.query.limit,
                       p.query.intensity, result["method"].get<std::string>(),
                       stripes ? fmt::format("{} runs at {} intensities", stripes->runs_used, stripes->stripes.size())
                               : fmt::format("{} records", ida->curves.size()));
    out << fmt::format("  median  {:.6g}   {:g} % interval [{:.6g}, {:.6g}]\n", f.median, 100 * f.confidence,
                       f.median_low, f.median_high);
    out << fmt::format("  beta    {:.4f}     {:g} % interval [{:.4f}, {:.4f}] ({})\n", f.beta, 100 * f.confidence,
                       f.beta_low, f.beta_high, f.interval_method);
    if (stripes) {
      out << "  intensity      runs  exceeded  fraction  fitted\n";
      for (const auto& s : stripes->stripes)
        out << fmt::format("  {:<12.6g} {:>6} {:>9} {:>9.3f} {:>7.3f}\n", s.intensity, s.runs, s.exceeded,
                           static_cast<double>(s.exceeded) / s.runs, f.probability(s.intensity));
    } else {
      out << "  record                                   limit intensity\n";
      for (const auto& c : ida->curves)
        out << fmt::format("  {:<40} {:.6g}{}\n", std::filesystem::path(c.record).filename().string(),
                           c.limit.intensity, c.limit.reached ? "" : "  (not reached: censored)");
    }
  }
  if (output) {
    output->Add("fragility.json", result.dump(2) + "\n");
    GnuplotPlotter plotter(&err);
    if (auto png = plotter.Render(fragilityFigure(p, f, stripes ? &*stripes : nullptr, ida ? &*ida : nullptr)))
      output->Add("fragility.png", std::move(*png));
    output->Commit();
    if (!p.as_json) out << "wrote " << output->folder().string() << "\n";
  }
  return 0;
}

}  // namespace abut::cli
