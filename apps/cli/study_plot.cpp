#include "apps/cli/study_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "apps/cli/arguments.hpp"
#include "lib/batch/study_runner.hpp"

namespace abut::cli {

namespace {

std::size_t columnIndex(const StudyDatabase& db, const std::string& name, const std::string& option) {
  const auto& columns = db.columns();
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == name) return c;
  std::string names;
  for (const auto& c : columns) names += (names.empty() ? "" : ", ") + c.name;
  throw InputError(kCommandLine, option, name, "a column of the study's runs table: " + names);
}

std::string cellText(const StudyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{:g}", *d);
  if (const auto* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return "";
}

// A file name as its last part, in legends (records are given by path).
std::string legendText(const StudyValue& v) {
  std::string text = cellText(v);
  if (std::holds_alternative<std::string>(v) && text.find('/') != std::string::npos && text.front() != '{')
    text = std::filesystem::path(text).filename().string();
  return text;
}

// The unit of a peak column of lib/studies/run_peaks.hpp, by its quantity suffix.
std::string peakUnit(const std::string& column) {
  const std::string q = column.substr(column.rfind('.') + 1);
  if (q == "Hx" || q == "Hy" || q == "N" || q == "T") return " [kN]";
  if (q == "Mz") return " [kNm]";
  if (q == "Ux" || q == "Uy" || q == "penetration") return " [m]";
  if (q == "Rz") return " [rad]";
  if (q == "contact_time" || q == "wall_s" || q == "analysis_s") return " [s]";
  return "";
}

double cellNumber(const StudyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return std::nan("");
}

}  // namespace

Figure studyFigure(const StudyDatabase& db, const std::vector<std::string>& y, const std::string& x) {
  const std::size_t status = columnIndex(db, "status", "status");
  const std::size_t xi = columnIndex(db, x, "--x");
  if (xi >= status || db.columns()[xi].kind != StudyColumn::Kind::kReal)
    throw InputError(kCommandLine, "--x", x, "a numeric axis of the study (a column before \"status\")");
  std::vector<std::size_t> others;  // the other axes: one line per combination of their values
  for (std::size_t c = 0; c < status; ++c)
    if (c != xi) others.push_back(c);
  Figure figure;
  figure.cols = std::min<int>(2, static_cast<int>(y.size()));
  figure.rows = (static_cast<int>(y.size()) + figure.cols - 1) / figure.cols;
  figure.height = 450 * figure.rows + 100;
  const auto rows = db.rows();
  for (const std::string& name : y) {
    const std::size_t yi = columnIndex(db, name, "--y");
    std::map<std::string, std::vector<std::pair<double, double>>> lines;
    for (const auto& row : rows) {
      if (cellText(row.values[status]) != "ok") continue;
      std::string label;
      for (const std::size_t c : others)
        label += fmt::format("{}{} = {}", label.empty() ? "" : ", ", db.columns()[c].name, legendText(row.values[c]));
      lines[label].emplace_back(cellNumber(row.values[xi]), cellNumber(row.values[yi]));
    }
    PlotPanel panel;
    panel.title = name;
    panel.xlabel = x;
    panel.ylabel = name + peakUnit(name);
    // One legend, in the first panel: the lines are the same in every panel.
    panel.key = lines.size() > 1 && figure.panels.empty() ? "top left" : "off";
    for (auto& [label, points] : lines) {
      std::sort(points.begin(), points.end());
      PlotSeries s;
      s.title = label;
      s.style = "linespoints";
      for (const auto& [px, py] : points) s.x.push_back(px), s.y.push_back(py);
      panel.series.push_back(std::move(s));
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

int RunStudyPlot(const Args& args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> dir, x, png;
  std::vector<std::string> y;
  for (Arguments a(args); a.Next();) {
    const std::string& o = a.current();
    if (o == "--x") {
      x = a.Value();
    } else if (o == "--y") {
      const std::string list = a.Value();
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        if (end > start) y.push_back(list.substr(start, end - start));
        start = end + 1;
      }
    } else if (o == "--out") {
      png = a.Value();
    } else if (!o.empty() && o[0] == '-') {
      throw InputError(kCommandLine, o, "", "an option of `abut study plot` (--x, --y, --out)");
    } else if (!dir) {
      dir = o;
    } else {
      throw InputError(kCommandLine, "DIR", o, "one study output folder");
    }
  }
  if (!dir) throw InputError(kCommandLine, "DIR", "(missing)", "a study output folder");
  if (!x) throw InputError(kCommandLine, "--x", "(missing)", "the axis to plot against");
  if (y.empty()) throw InputError(kCommandLine, "--y", "(missing)", "one or more peak columns, e.g. --y A.Hx,B.Hx");
  const auto db_path = batch::studyDatabasePath(*dir, 0, 1);
  if (!std::filesystem::is_regular_file(db_path))
    throw InputError(kCommandLine, "DIR", *dir, "a folder with a study.sqlite (run or merge the study first)");
  const StudyDatabase db = StudyDatabase::OpenExisting(db_path);
  const Figure figure = studyFigure(db, y, *x);
  std::string stem;
  for (const auto& name : y) stem += (stem.empty() ? "" : "+") + name;
  for (char& c : stem)
    if (c == '/' || c == ' ' || c == '=') c = '_';
  const std::filesystem::path target = png ? std::filesystem::path(*png) : std::filesystem::path(*dir) / (stem + "-vs-" + *x + ".png");
  GnuplotPlotter plotter(&err);
  if (plotter.Plot(figure, target) == PlotStatus::kGnuplotMissing) return 1;
  out << "wrote " << target.string() << "\n";
  return 0;
}

}  // namespace abut::cli
