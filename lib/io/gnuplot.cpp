#include "lib/io/gnuplot.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>

namespace abut::inline io {

namespace {

// A string in gnuplot double quotes (terminal in noenhanced mode, so only the
// escapes of the string syntax matter).
std::string quoted(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  return r + "\"";
}

// A word for /bin/sh in single quotes.
std::string shellQuoted(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

int RunShell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// A private temporary folder, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "abut-plot-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw PlotError("cannot create a temporary folder for gnuplot from " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string range(const std::optional<double>& lo, const std::optional<double>& hi) {
  return fmt::format("[{}:{}]", lo ? fmt::format("{:.17g}", *lo) : "*", hi ? fmt::format("{:.17g}", *hi) : "*");
}

}  // namespace

std::string gnuplotScript(const Figure& figure, const std::string& terminal, const std::string& font,
                          const std::vector<std::string>& data, const std::string& output) {
  std::ostringstream s;
  s << fmt::format("set terminal {} size {},{} font {} noenhanced\n", terminal, figure.width, figure.height,
                   quoted(font));
  s << "set output " << quoted(output) << "\n";
  s << "set encoding utf8\nset datafile missing NaN\n";
  // Screen fractions: room for the note lines at the bottom and the title lines at the top.
  auto lines = [](const std::string& t) { return t.empty() ? 0 : 1 + static_cast<int>(std::count(t.begin(), t.end(), '\n')); };
  const double line = 22.0 / figure.height;  // one line of 10-14 pt text
  const double bottom = 0.045 + 50.0 / figure.height + line * lines(figure.note);
  const double top = 1.0 - 0.02 - 1.4 * line * lines(figure.title) - 30.0 / figure.height;
  s << fmt::format("set multiplot layout {},{} title {} font \",14\" margins 0.07,0.98,{},{} spacing 0.075,0.10\n",
                   figure.rows, figure.cols, quoted(figure.title), bottom, top);
  std::size_t k = 0;
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const PlotPanel& panel = figure.panels[p];
    s << "unset arrow\nunset label\nset grid\n";
    if (p == 0 && !figure.note.empty())
      s << "set label " << quoted(figure.note)
        << fmt::format(" at screen 0.01, screen {:.4f} left font \",10\"\n", 0.012 + line * (lines(figure.note) - 1));
    s << "set title " << quoted(panel.title) << "\n";
    s << "set xlabel " << quoted(panel.xlabel) << "\nset ylabel " << quoted(panel.ylabel) << "\n";
    s << (panel.key == "off" ? std::string("unset key\n") : "set key " + panel.key + " box opaque samplen 2\n");
    s << "set xrange " << range(panel.xmin, panel.xmax) << "\nset yrange " << range(panel.ymin, panel.ymax) << "\n";
    s << (panel.zero_line ? "set xzeroaxis lt -1 lw 0.8\n" : "unset xzeroaxis\n");
    s << (panel.log_x ? "set logscale x\nset format x '10^%L'\n" : "unset logscale x\nset format x '% h'\n");
    s << (panel.log_y ? "set logscale y\nset format y '10^%L'\n" : "unset logscale y\nset format y '% h'\n");
    for (const auto& m : panel.markers) {
      s << fmt::format("set arrow from {:.17g}, graph 0 to {:.17g}, graph 1 nohead back lc rgb {} dt {} lw 1.5\n", m.x,
                       m.x, quoted(m.color), m.dash);
      if (!m.label.empty())
        s << fmt::format("set label {} at {:.17g}, graph {} left rotate by 90 front offset -0.6,0 tc rgb {} font \",10\"\n",
                         quoted(m.label), m.x, m.label_y, quoted(m.color));
    }
    s << "plot ";
    for (std::size_t i = 0; i < panel.series.size(); ++i, ++k) {
      const PlotSeries& ser = panel.series[i];
      if (i) s << ", \\\n     ";
      s << quoted(data[k]) << " using 1:2 with " << ser.style;
      if (ser.style == "points" || ser.style == "linespoints")
        s << fmt::format(" pt {} ps {}", ser.point_type, ser.point_size);
      s << fmt::format(" lw {} dt {}", ser.width, ser.dash);
      if (!ser.color.empty()) s << " lc rgb " << quoted(ser.color);
      s << (ser.title.empty() ? std::string(" notitle") : " title " + quoted(ser.title));
    }
    s << "\n";
  }
  s << "unset multiplot\nset output\n";
  return s.str();
}

GnuplotPlotter::GnuplotPlotter(std::ostream* warnings) : GnuplotPlotter(warnings, Options{}) {}
GnuplotPlotter::GnuplotPlotter(std::ostream* warnings, Options options)
    : warnings_(warnings), options_(std::move(options)) {}

bool GnuplotPlotter::available() {
  if (probed_) return available_;
  probed_ = true;
  const std::string exe = shellQuoted(options_.executable);
  const int found = RunShell(exe + " --version > /dev/null 2>&1");
  if (found != 0) {
    if (warnings_ && !warned_)
      *warnings_ << "abut: gnuplot not found ('" << options_.executable
                 << "' could not be run): no plots are written (install Debian's gnuplot-nox for the PNGs)\n";
    warned_ = true;
    return available_ = false;
  }
  for (const char* t : {"pngcairo", "png"})
    if (RunShell(exe + " -e " + shellQuoted(std::string("set terminal ") + t) + " > /dev/null 2>&1") == 0) {
      terminal_ = t;
      return available_ = true;
    }
  if (warnings_ && !warned_)
    *warnings_ << "abut: gnuplot '" << options_.executable
               << "' has neither the pngcairo nor the png terminal: no plots are written\n";
  warned_ = true;
  return available_ = false;
}

std::optional<std::string> GnuplotPlotter::Render(const Figure& figure) {
  const std::string src = "<plot " + (figure.title.empty() ? std::string("figure") : figure.title.substr(0, 40)) + ">";
  if (figure.rows < 1 || figure.cols < 1 || figure.panels.empty() ||
      static_cast<int>(figure.panels.size()) > figure.rows * figure.cols)
    throw InputError(src, "panels", fmt::format("{} in a {}x{} grid", figure.panels.size(), figure.rows, figure.cols),
                     "1 to rows*cols panels");
  if (figure.width < 100 || figure.height < 100)
    throw InputError(src, "size", fmt::format("{}x{}", figure.width, figure.height), "at least 100x100 pixels");
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    if (figure.panels[p].series.empty())
      throw InputError(src, fmt::format("panels[{}].series", p), "(none)", "at least one series");
    for (std::size_t i = 0; i < figure.panels[p].series.size(); ++i) {
      const auto& s = figure.panels[p].series[i];
      if (s.x.size() != s.y.size())
        throw InputError(src, fmt::format("panels[{}].series[{}]", p, i), fmt::format("{} x, {} y", s.x.size(), s.y.size()),
                         "as many x as y values");
    }
  }
  if (!available()) return std::nullopt;

  TempDir tmp;
  std::vector<std::string> data;
  for (const auto& panel : figure.panels)
    for (const auto& ser : panel.series) {
      const std::string name = fmt::format("s{}.dat", data.size());
      std::ofstream f(tmp.path() / name);
      bool any = false;
      for (std::size_t i = 0; i < ser.x.size(); ++i) {
        if (std::isfinite(ser.x[i]) && std::isfinite(ser.y[i])) {
          f << fmt::format("{:.17g} {:.17g}\n", ser.x[i], ser.y[i]);
          any = true;
        } else {
          f << "\n";  // a blank line breaks the curve
        }
      }
      // gnuplot refuses a plot whose every file is empty; one NaN keeps the
      // legend entry without drawing anything.
      if (!any) f << "0 NaN\n";
      if (!f) throw PlotError("cannot write gnuplot data in " + tmp.path().string());
      data.push_back(name);
    }
  {
    std::ofstream script(tmp.path() / "plot.gp");
    script << gnuplotScript(figure, terminal_, options_.font, data, "plot.png");
    if (!script) throw PlotError("cannot write the gnuplot script in " + tmp.path().string());
  }
  const int rc = RunShell("cd " + shellQuoted(tmp.path().string()) + " && " + shellQuoted(options_.executable) +
                          " plot.gp > gnuplot.log 2>&1");
  const std::filesystem::path out = tmp.path() / "plot.png";
  if (rc != 0 || !std::filesystem::exists(out) || std::filesystem::file_size(out) == 0)
    throw PlotError(fmt::format("gnuplot failed (exit code {}) plotting '{}': {}", rc, figure.title,
                                ReadAll(tmp.path() / "gnuplot.log")));
  std::ifstream in(out, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw PlotError("cannot read the PNG gnuplot wrote in " + tmp.path().string());
  return bytes;
}

PlotStatus GnuplotPlotter::Plot(const Figure& figure, const std::filesystem::path& png) {
  const auto bytes = Render(figure);
  if (!bytes) return PlotStatus::kGnuplotMissing;
  std::ofstream f(png, std::ios::binary);
  f.write(bytes->data(), static_cast<std::streamsize>(bytes->size()));
  f.close();
  if (!f) throw PlotError("cannot write " + png.string());
  return PlotStatus::kWritten;
}

}  // namespace abut::io
