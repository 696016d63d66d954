// `abut spectrum`: the elastic response spectrum of a ground-acceleration record
// (lib/ground/response_spectrum.hpp: Nigam & Jennings' exact recursion for the
// record's piecewise-linear interpolation, the peak of the continuous response).
//
// Sample runs:
//   abut spectrum ../shared/ground-motions/elCentro.AT2
//   abut spectrum ../shared/ground-motions/elCentro.AT2 --damping 0.05 --periods 0.05:5:60 --json
//   abut spectrum record.txt --format plain --dt 0.01 --in-g --out out/spectrum
//
// With --out DIR: DIR/spectrum.json (what --json prints), DIR/spectrum.csv and
// DIR/spectrum.png (gnuplot, if present), written together (lib/io/atomic_output.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/response_spectrum.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/ground_motion_io.hpp"

namespace abut::cli {

namespace {

constexpr const char* kDefaultPeriods = "0.05:5:50";

void PrintSpectrumHelp(std::ostream& out) {
  out << "usage: abut spectrum RECORD [--damping ZETA] [--periods FROM:TO:N | T,T,...] [--format at2|plain]\n"
         "                     [--dt S] [--in-g] [--g G] [--record-only] [--json] [--out DIR]\n\n"
         "The elastic response spectrum of a ground-acceleration record: for every period T the peak\n"
         "relative displacement Sd [m] of a linear oscillator of damping ratio ZETA under the record (its\n"
         "samples joined by straight lines, as a scene applies it), exact (Nigam & Jennings' recursion,\n"
         "the peak of the continuous response), the pseudo-velocity Sv = w Sd [m/s] and the\n"
         "pseudo-acceleration Sa = w^2 Sd [m/s^2], w = 2 pi / T; and the record's PGA [m/s^2].\n\n"
         "  --damping ZETA   damping ratio in [0, 1) (default 0.05)\n"
         "  --periods P      FROM:TO:N: N periods from FROM to TO [s], geometrically spaced (0 < FROM < TO,\n"
         "                   N >= 1; N = 1: FROM alone); or a list T,T,... of periods > 0 (default "
      << kDefaultPeriods
      << ")\n"
         "  --format F       at2 (PEER, values in g; default for a name ending in .at2) or plain (one\n"
         "                   value a line with --dt, or two columns \"t a\"; default otherwise)\n"
         "  --dt S           sampling step [s] of a one-column plain file\n"
         "  --in-g           plain values are in g (default m/s^2)\n"
         "  --g G            m/s^2 per g (default 9.81)\n"
         "  --record-only    peaks during the record only (default: also the free vibration after it)\n"
         "  --json           print {\"damping\", \"periods\", \"Sa\", \"Sv\", \"Sd\", \"pga\", ...} as JSON\n"
         "  --out DIR        write DIR/spectrum.json, spectrum.csv, spectrum.png\n\n"
         "Exit codes: 0 success, 2 bad input (the message names the option or file and the value).\n";
}

// FROM:TO:N (geometric) or a list T,T,... .
std::vector<double> parsePeriods(const std::string& option, const std::string& text) {
  if (text.find(':') == std::string::npos) return parseNumberList(option, text, kPositive, "s");
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto end = text.find(':', start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const std::string expected = "FROM:TO:N with 0 < FROM < TO [s] and a count N >= 1, e.g. 0.05:5:50";
  if (parts.size() != 3) throw InputError(kCommandLine, option, text, expected);
  double from = 0.0, to = 0.0;
  try {
    std::size_t used = 0;
    from = std::stod(parts[0], &used);
    if (used != parts[0].size()) throw std::invalid_argument(parts[0]);
    to = std::stod(parts[1], &used);
    if (used != parts[1].size()) throw std::invalid_argument(parts[1]);
  } catch (const std::exception&) {
    throw InputError(kCommandLine, option, text, expected);
  }
  if (!std::isfinite(from) || !std::isfinite(to) || !(from > 0.0))
    throw InputError(kCommandLine, option, text, "periods > 0 [s]: " + expected);
  if (!(from < to)) throw InputError(kCommandLine, option, text, "FROM < TO: " + expected);
  int n = 0;
  try {
    n = parseInteger(option, parts[2], 1);
  } catch (const InputError&) {
    throw InputError(kCommandLine, option, text, "a count N >= 1: " + expected);
  }
  if (n > 100000) throw InputError(kCommandLine, option, text, "at most 100000 periods");
  std::vector<double> periods;
  for (int k = 0; k < n; ++k) periods.push_back(n == 1 ? from : from * std::pow(to / from, k / (n - 1.0)));
  if (n > 1) periods.back() = to;
  return periods;
}

bool endsWithAt2(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == ".at2";
}

nlohmann::json spectrumJson(const ResponseSpectrum& s, const std::string& record, bool free_vibration) {
  return {{"record", record},
          {"damping", s.damping},
          {"periods", s.periods},
          {"Sa", s.Sa},
          {"Sv", s.Sv},
          {"Sd", s.Sd},
          {"pga", s.pga},
          {"free_vibration", free_vibration},
          {"units", {{"periods", "s"}, {"Sa", "m/s^2"}, {"Sv", "m/s"}, {"Sd", "m"}, {"pga", "m/s^2"}}}};
}

std::string spectrumCsv(const ResponseSpectrum& s) {
  std::string csv = "T [s],Sa [m/s^2],Sv [m/s],Sd [m]\n";
  for (std::size_t k = 0; k < s.periods.size(); ++k)
    csv += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", s.periods[k], s.Sa[k], s.Sv[k], s.Sd[k]);
  return csv;
}

Figure spectrumFigure(const ResponseSpectrum& s, const std::string& record) {
  Figure f;
  f.title = fmt::format("Elastic response spectrum of {} at {:g} % damping (PGA {:.3f} m/s^2)", record,
                        100.0 * s.damping, s.pga);
  f.rows = 1;
  f.cols = 3;
  f.width = 1500;
  f.height = 520;
  struct Quantity {
    const char *title, *label;
    const std::vector<double>* values;
  };
  const Quantity quantities[] = {{"pseudo-acceleration Sa = w^2 Sd", "Sa [m/s^2]", &s.Sa},
                                 {"pseudo-velocity Sv = w Sd", "Sv [m/s]", &s.Sv},
                                 {"peak relative displacement Sd", "Sd [m]", &s.Sd}};
  for (const auto& [title, label, values] : quantities) {
    PlotPanel p;
    p.title = title;
    p.xlabel = "T [s]";
    p.ylabel = label;
    p.key = "off";
    p.ymin = 0.0;
    p.series.push_back({.title = "", .x = s.periods, .y = *values, .color = "#1f77b4"});
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace

int RunSpectrumCommand(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> record_path, format;
  std::optional<std::filesystem::path> out_dir;
  double damping = 0.05;
  std::string periods_text = kDefaultPeriods;
  PlainFileOptions plain;
  bool as_json = false, free_vibration = true;
  std::optional<double> g;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintSpectrumHelp(out);
      return 0;
    } else if (a == "--damping") {
      damping = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 1.0, .max_open = true});
    } else if (a == "--periods") {
      periods_text = cursor.Value();
    } else if (a == "--format") {
      format = parseChoice(a, cursor.Value(), {"at2", "plain"});
    } else if (a == "--dt") {
      plain.dt = parseNumber(a, cursor.Value(), {.min = kMinSampleStep, .max = kMaxSampleStep}, "s");
    } else if (a == "--in-g") {
      plain.in_g = true;
    } else if (a == "--g") {
      g = parsePositive(a, cursor.Value(), "m/s^2");
    } else if (a == "--record-only") {
      free_vibration = false;
    } else if (a == "--json") {
      as_json = true;
    } else if (a == "--out") {
      out_dir = cursor.Value();
    } else if (!a.empty() && a[0] == '-') {
      throw InputError(kCommandLine, "argument", a,
                       "--damping, --periods, --format, --dt, --in-g, --g, --record-only, --json, --out or --help");
    } else if (!record_path) {
      record_path = a;
    } else {
      throw InputError(kCommandLine, "argument", a, "one record file");
    }
  }
  if (!record_path) throw InputError(kCommandLine, "RECORD", "(missing)", "a record file (abut spectrum RECORD)");
  const std::vector<double> periods = parsePeriods("--periods", periods_text);
  const std::string kind = format ? *format : (endsWithAt2(*record_path) ? "at2" : "plain");
  if (kind == "at2" && (plain.dt || plain.in_g))
    throw InputError(kCommandLine, plain.dt ? "--dt" : "--in-g", plain.dt ? fmt::format("{:g}", *plain.dt) : "",
                     "only with --format plain (an AT2 file says its DT and is in g)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(*record_path, ec))
    throw InputError(kCommandLine, "RECORD", *record_path, "an existing record file");
  std::optional<AtomicOutput> output;  // the target is checked before any computing
  if (out_dir) output.emplace(*out_dir);

  std::shared_ptr<TabulatedAcceleration> record;
  if (kind == "at2") {
    AccelerationFileOptions o;
    if (g) o.g = *g;
    record = ReadAt2(*record_path, o);
  } else {
    if (g) plain.g = *g;
    record = ReadPlainMotion(*record_path, plain);
  }
  const ResponseSpectrum s =
      responseSpectrum(*record, damping, periods, ResponseSpectrumOptions{.free_vibration = free_vibration});
  const nlohmann::json j = spectrumJson(s, *record_path, free_vibration);
  if (as_json) {
    out << j.dump(2) << "\n";
  } else {
    out << fmt::format("elastic response spectrum of {} ({} samples, {:g} s), damping {:g} %{}\n", *record_path,
                       record->size(), record->duration(), 100.0 * damping,
                       free_vibration ? "" : " (peaks during the record only)");
    out << fmt::format("PGA {:.6g} m/s^2 = {:.6g} g\n\n", s.pga, s.pga / (g ? *g : 9.81));
    out << fmt::format("{:>10}  {:>13}  {:>13}  {:>13}\n", "T [s]", "Sa [m/s^2]", "Sv [m/s]", "Sd [m]");
    for (std::size_t k = 0; k < periods.size(); ++k)
      out << fmt::format("{:>10.4g}  {:>13.6e}  {:>13.6e}  {:>13.6e}\n", s.periods[k], s.Sa[k], s.Sv[k], s.Sd[k]);
  }
  if (!output) return 0;
  output->Add("spectrum.json", j.dump(2) + "\n");
  output->Add("spectrum.csv", spectrumCsv(s));
  GnuplotPlotter plotter(&err);
  const std::string name = std::filesystem::path(*record_path).filename().string();
  auto png = plotter.Render(spectrumFigure(s, name));
  const bool plotted = png.has_value();
  if (png) output->Add("spectrum.png", std::move(*png));
  output->Commit();
  (as_json ? err : out) << "wrote " << output->folder().string() << "/: spectrum.json, spectrum.csv"
                        << (plotted ? ", spectrum.png" : "") << "\n";
  return 0;
}

}  // namespace abut::cli
