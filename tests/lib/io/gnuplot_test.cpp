// GnuplotPlotter: a figure becomes a PNG; a missing gnuplot is reported once and
// plotting goes on; a failing gnuplot run throws with gnuplot's message.
#include "lib/io/gnuplot.hpp"
#include "tests/support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace abut {
namespace gnuplot_test {

namespace fs = std::filesystem;

Figure sineFigure() {
  Figure f;
  f.title = "test \"figure\"";
  f.rows = 1, f.cols = 2;
  f.width = 600, f.height = 300;
  f.note = "a note";
  for (int p = 0; p < 2; ++p) {
    PlotPanel panel;
    panel.title = "panel " + std::to_string(p);
    panel.xlabel = "t [s]";
    panel.ylabel = "u_x [mm]";
    PlotSeries s;
    s.title = "sin";
    for (int k = 0; k <= 100; ++k) {
      s.x.push_back(0.01 * k);
      s.y.push_back(k == 50 ? NAN : std::sin(6.0 * 0.01 * k));  // a gap in the curve
    }
    panel.series.push_back(s);
    panel.markers.push_back({0.3, "marker", "#aa0000", 2});
    panel.zero_line = true;
    f.panels.push_back(panel);
  }
  return f;
}

TEST(Gnuplot, WritesAPng) {
  std::ostringstream warn;
  GnuplotPlotter plotter(&warn);
  if (!plotter.available()) GTEST_SKIP() << "gnuplot is not installed: " << warn.str();
  abut::testing::TempFolder dir("abut-gnuplot-test");
  const fs::path png = dir.path() / "sine.png";
  ASSERT_EQ(plotter.Plot(sineFigure(), png), PlotStatus::kWritten);
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_TRUE(warn.str().empty());
  EXPECT_TRUE(plotter.terminal() == "pngcairo" || plotter.terminal() == "png");
}

TEST(Gnuplot, MissingGnuplotIsReportedOnceAndNothingIsWritten) {
  std::ostringstream warn;
  GnuplotPlotter plotter(&warn, {"/nonexistent/abut-no-gnuplot", "Sans,10"});
  abut::testing::TempFolder dir("abut-gnuplot-test");
  EXPECT_EQ(plotter.Plot(sineFigure(), dir.path() / "a.png"), PlotStatus::kGnuplotMissing);
  EXPECT_EQ(plotter.Plot(sineFigure(), dir.path() / "b.png"), PlotStatus::kGnuplotMissing);
  const std::string w = warn.str();
  EXPECT_NE(w.find("gnuplot not found"), std::string::npos) << w;
  EXPECT_EQ(std::count(w.begin(), w.end(), '\n'), 1) << w;
  EXPECT_FALSE(fs::exists(dir.path() / "a.png"));
}

TEST(Gnuplot, FailingScriptThrowsWithGnuplotsMessage) {
  GnuplotPlotter plotter(nullptr);
  if (!plotter.available()) GTEST_SKIP() << "gnuplot is not installed";
  Figure f = sineFigure();
  f.panels[0].series[0].style = "no-such-style";
  abut::testing::TempFolder dir("abut-gnuplot-test");
  try {
    (void)plotter.Plot(f, dir.path() / "bad.png");
    FAIL() << "expected PlotError";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no-such-style"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "bad.png"));
}

TEST(Gnuplot, InconsistentFigureIsBadInput) {
  GnuplotPlotter plotter(nullptr, {"/nonexistent/abut-no-gnuplot", "Sans,10"});
  Figure f = sineFigure();
  f.panels[1].series[0].y.pop_back();
  EXPECT_THROW((void)plotter.Plot(f, "x.png"), InputError);
  f = sineFigure();
  f.rows = f.cols = 1;  // two panels in a 1x1 grid
  EXPECT_THROW((void)plotter.Plot(f, "x.png"), InputError);
}

TEST(Gnuplot, ScriptQuotesTitlesAndDrawsMarkers) {
  const Figure f = sineFigure();
  const std::string s = gnuplotScript(f, "pngcairo", "Sans,11", {"s0.dat", "s1.dat"}, "out.png");
  EXPECT_NE(s.find("title \"test \\\"figure\\\"\""), std::string::npos) << s;
  EXPECT_NE(s.find("set arrow from 0.29999999999999999, graph 0"), std::string::npos) << s;
  EXPECT_NE(s.find("\"s1.dat\" using 1:2 with lines"), std::string::npos) << s;
  EXPECT_NE(s.find("noenhanced"), std::string::npos) << s;
}

TEST(Gnuplot, LogarithmicAxesArePerPanel) {
  Figure f = sineFigure();
  f.panels[0].log_y = true;  // the second panel stays linear: each panel resets both axes
  const std::string s = gnuplotScript(f, "pngcairo", "Sans,11", {"s0.dat", "s1.dat"}, "out.png");
  const auto first = s.find("\nset logscale y"), second = s.find("\nunset logscale y");
  ASSERT_NE(first, std::string::npos) << s;
  ASSERT_NE(second, std::string::npos) << s;
  EXPECT_LT(first, second);
  EXPECT_EQ(s.find("\nset logscale x"), std::string::npos) << s;
}

}  // namespace gnuplot_test
}  // namespace abut
