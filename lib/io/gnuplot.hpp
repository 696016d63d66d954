#pragma once
// Plots through gnuplot (Debian's gnuplot-nox): a Figure of one or more panels
// (a multiplot grid) of x-y line series is written as plain data files and a
// gnuplot script into a private temporary folder, gnuplot renders it to PNG with
// the pngcairo terminal (or the libgd png terminal when pngcairo is missing), the
// exit code is checked and the PNG moved to its destination.
//
// When the gnuplot program cannot be found, Plot() returns
// PlotStatus::kGnuplotMissing and the plotter writes ONE line about it to its
// warning stream (whatever the number of plots): the caller goes on without plots.
// Any other failure (gnuplot exits non-zero, no PNG written) throws PlotError with
// gnuplot's own message.
//
// Data are written with 17 significant digits; NaN values break a line (gnuplot
// skips them), so a series may have gaps.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"

namespace abut::inline io {

class PlotError : public Error {
 public:
  using Error::Error;
};

struct PlotSeries {
  std::string title;  // legend entry ("" = none)
  std::vector<double> x, y;  // same size
  std::string style = "lines";  // gnuplot "with" style: lines, points, linespoints, steps
  std::string color;            // e.g. "#1f77b4"; "" = gnuplot's default cycle
  int dash = 1;                 // gnuplot dashtype (1 solid, 2 dashed, 3 dotted, ...)
  double width = 1.5;           // line width
  int point_type = 7;           // for points / linespoints
  double point_size = 0.4;
};

// A vertical marker line at x with a label (e.g. a required separation).
struct PlotMarker {
  double x = 0.0;
  std::string label;
  std::string color = "#555555";
  int dash = 2;
  double label_y = 0.03;  // where the (vertical) label starts, as a fraction of the panel height
};

struct PlotPanel {
  std::string title, xlabel, ylabel;  // state the units in the labels
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  bool zero_line = false;             // a thin horizontal line at y = 0
  std::string key = "top right";      // gnuplot legend position, "off" for none
  std::optional<double> xmin, xmax, ymin, ymax;
  bool log_x = false, log_y = false;  // logarithmic axes (tics as powers of ten)
};

struct Figure {
  std::string title;  // over the whole figure
  int rows = 1, cols = 1;  // panels fill the grid row by row
  std::vector<PlotPanel> panels;
  int width = 1400, height = 900;  // [pixels]
  std::string note;  // small text at the bottom (e.g. the case definitions); '\n' separates lines
};

enum class [[nodiscard]] PlotStatus { kWritten, kGnuplotMissing };

class GnuplotPlotter {
 public:
  struct Options {
    std::string executable = "gnuplot";  // a name found on PATH, or a path
    std::string font = "Sans,11";
  };
  // `warnings` receives the one-line notice when gnuplot is missing (may be null).
  explicit GnuplotPlotter(std::ostream* warnings);
  GnuplotPlotter(std::ostream* warnings, Options options);

  // Renders `figure` to the PNG file `png` (its folder must exist). Throws
  // InputError for an inconsistent figure (series x/y sizes, too few panels for
  // the grid), PlotError when gnuplot fails.
  PlotStatus Plot(const Figure& figure, const std::filesystem::path& png);
  // The same, returning the PNG file's bytes (std::nullopt when gnuplot is
  // missing), e.g. for lib/io/atomic_output.hpp.
  std::optional<std::string> Render(const Figure& figure);

  // Whether gnuplot was found (probes once).
  bool available();
  // "pngcairo" or "png" once probed and available.
  const std::string& terminal() const { return terminal_; }

 private:
  std::ostream* warnings_;
  Options options_;
  bool probed_ = false, available_ = false, warned_ = false;
  std::string terminal_;
};

// The gnuplot script for a figure whose series data are in files `data[k]` (one
// per series, in panel order) — exposed for tests.
std::string gnuplotScript(const Figure& figure, const std::string& terminal, const std::string& font,
                          const std::vector<std::string>& data, const std::string& output);

}  // namespace abut::io
