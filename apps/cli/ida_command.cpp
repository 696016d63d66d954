// `abut ida`: incremental dynamic analysis by hunt and fill (lib/batch/ida_tracing.hpp):
// every curve of a study run at growing intensities up to its limit state, the
// bracket bisected; all runs gathered in DIR/study.sqlite for `abut fragility`.
//
// Sample run:
//   abut ida studies/liolios-ida.json --out out/ida
//   abut fragility out/ida --method ida --record record --intensity sa --measure "J-J y=36.75.penetration" --limit 0.003
//
// Exit codes: 0 success, 1 a numerical failure outside the runs, 2 bad input.
#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <thread>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "lib/batch/ida_tracing.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/atomic_output.hpp"

namespace abut::cli {

namespace {

void PrintIdaHelp(std::ostream& out) {
  out << "usage: abut ida IDA.json --out DIR [--jobs N] [--json]\n\n"
         "IDA.json is a study file (docs/study-format.md, a product of axes) with an \"ida\" member:\n"
         "  {\"intensity\": {\"name\": \"sa\", \"pointer\": \"/ground_motions/0/scale_to/sa\", \"first\": 1, \"step\": 1,\n"
         "                 \"growth\": 1.5, \"max\": 20},\n"
         "   \"limit\": {\"measure\": \"A.storey1.drift_x\", \"value\": 0.02}, \"fill\": 4}\n"
         "Every combination of the axes' values (a record, a gap, ...) is a curve, run at x = first, then\n"
         "x + step growth^k, until the measure reaches the limit or the run fails (collapse) or x would pass\n"
         "max (censored); then its bracket is bisected `fill` times. Each round of runs is a study in\n"
         "DIR/round-<k>; all runs end in DIR/study.sqlite and runs.csv (for `abut fragility --method ida`),\n"
         "the curves and brackets in DIR/ida.json.\n\n"
         "  --out DIR   output folder (without a study.sqlite)\n"
         "  --jobs N    worker threads (default: the number of cores)\n"
         "  --json      print ida.json\n\n"
         "Exit codes: 0 success, 1 a numerical failure outside the runs, 2 bad input.\n";
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

}  // namespace

int RunIdaCommand(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> file, dir;
  std::optional<int> jobs;
  bool as_json = false;
  for (Arguments a(args); a.Next();) {
    const std::string& o = a.current();
    if (o == "--help" || o == "-h") {
      PrintIdaHelp(out);
      return 0;
    } else if (o == "--out") {
      dir = a.Value();
    } else if (o == "--jobs") {
      jobs = parseInteger(o, a.Value(), 1);
    } else if (o == "--json") {
      as_json = true;
    } else if (!o.empty() && o[0] == '-') {
      throw InputError(kCommandLine, o, "", "an option of `abut ida` (--out, --jobs, --json, --help)");
    } else if (!file) {
      file = o;
    } else {
      throw InputError(kCommandLine, "IDA", o, "one IDA file");
    }
  }
  if (!file) throw InputError(kCommandLine, "IDA", "(missing)", "an IDA file (a study file with \"ida\")");
  if (!dir) throw InputError(kCommandLine, "--out", "(missing)", "an output folder: --out DIR");
  const IdaFile ida = ReadIdaFile(*file);
  StudyRunOptions options;
  options.jobs = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const IdaTraceResult r = RunIdaTracing(ida, *dir, options, err);

  nlohmann::json curves = nlohmann::json::array();
  for (const auto& c : r.curves) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& [x, m] : c.points) points.push_back({x, number(m)});
    curves.push_back({{"curve", c.label},
                      {"points", points},
                      {"below", c.below ? number(*c.below) : nlohmann::json(nullptr)},
                      {"above", c.above ? number(*c.above) : nlohmann::json(nullptr)},
                      {"reached", c.above.has_value()}});
  }
  const nlohmann::json result = {{"intensity", ida.spec.name}, {"measure", ida.spec.measure},
                                 {"limit", ida.spec.limit},    {"rounds", r.rounds},
                                 {"runs", r.runs},             {"curves", curves}};
  WriteFileAtomically(std::filesystem::path(*dir) / "ida.json", result.dump(2) + "\n");
  if (as_json) {
    out << result.dump(2) << "\n";
    return 0;
  }
  out << fmt::format("ida of {} >= {:g} against {}: {} curves, {} runs in {} rounds\n", ida.spec.measure,
                     ida.spec.limit, ida.spec.name, r.curves.size(), r.runs, r.rounds);
  for (const auto& c : r.curves)
    out << fmt::format("  {:<60} {}\n", c.label,
                       c.above ? fmt::format("limit between {:.6g} and {:.6g} ({} runs)", *c.below, *c.above,
                                             c.points.size())
                               : fmt::format("not reached up to {:.6g} (censored, {} runs)", c.points.back().first,
                                             c.points.size()));
  out << "wrote " << r.database.string() << " and " << (std::filesystem::path(*dir) / "ida.json").string() << "\n";
  return 0;
}

}  // namespace abut::cli
