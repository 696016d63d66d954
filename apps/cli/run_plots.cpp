#include "apps/cli/run_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace abut::cli {

namespace {

PlotSeries historySeries(const HistoryRecorder& h, const std::string& column, double scale, const char* color) {
  PlotSeries s;
  s.title = "";
  s.x = h.times();
  for (const double v : h.column(column)) s.y.push_back(scale * v);
  s.color = color;
  s.width = 1.2;
  return s;
}

}  // namespace

Figure roofHistoryFigure(const SceneResult& result) {
  const HistoryRecorder& h = *result.history;
  Figure f;
  f.title = fmt::format("{}: roof displacements relative to the ground ({}{})", result.scene, result.integrator,
                        result.coupled ? ", coupled" : ", uncoupled");
  const std::size_t rows = std::min(result.structures.size(), kMaxStructureRows);
  f.rows = static_cast<int>(rows), f.cols = 2;
  f.width = 1400, f.height = 120 + 340 * static_cast<int>(rows);
  if (result.structures.size() > rows)
    f.note = fmt::format("the first {} of {} structures", rows, result.structures.size());
  for (std::size_t s = 0; s < rows; ++s) {
    const StructureResult& st = result.structures[s];
    for (const char* q : {"Ux", "Uy"}) {
      PlotPanel p;
      const Envelope& e = std::string(q) == "Ux" ? st.Ux : st.Uy;
      p.title = fmt::format("{}: {} (peak {:.2f} mm at {:.2f} s)", st.name, q, 1e3 * e.peak, e.time);
      p.xlabel = "time t [s]";
      p.ylabel = std::string(q) + " [mm]";
      p.zero_line = true;
      p.key = "off";
      p.series.push_back(historySeries(h, q + st.name, 1e3, "#1f4e9c"));
      f.panels.push_back(std::move(p));
    }
  }
  return f;
}

std::optional<Figure> pairForceFigure(const SceneResult& result) {
  std::vector<std::size_t> closed;
  for (std::size_t j = 0; j < result.pairs.size(); ++j)
    if (result.pairs[j].N.peak > 0.0) closed.push_back(j);
  if (closed.empty()) return std::nullopt;
  std::stable_sort(closed.begin(), closed.end(),
                   [&](std::size_t a, std::size_t b) { return result.pairs[a].N.peak > result.pairs[b].N.peak; });
  if (closed.size() > kMaxPairPanels) closed.resize(kMaxPairPanels);
  const HistoryRecorder& h = *result.history;
  Figure f;
  f.title = fmt::format("{}: normal forces of the pairs that closed", result.scene);
  f.cols = closed.size() > 1 ? 2 : 1;
  f.rows = static_cast<int>((closed.size() + 1) / static_cast<std::size_t>(f.cols));
  f.width = 1400, f.height = 120 + 340 * f.rows;
  if (closed.size() < result.pairs.size())
    f.note = fmt::format("{} of {} pairs, largest peak first", closed.size(), result.pairs.size());
  for (const std::size_t j : closed) {
    const PairResult& pr = result.pairs[j];
    PlotPanel p;
    p.title = fmt::format("{}: peak N {:.1f} kN at {:.3f} s, {} impacts", pr.name, pr.N.peak, pr.N.time, pr.impacts);
    p.xlabel = "time t [s]";
    p.ylabel = "N [kN]";
    p.zero_line = true;
    p.key = "off";
    p.series.push_back(historySeries(h, pairColumnName("N", pr.name), 1.0, "#b2182b"));
    f.panels.push_back(std::move(p));
  }
  if (f.panels.size() < static_cast<std::size_t>(f.rows * f.cols)) f.cols = 1, f.rows = static_cast<int>(f.panels.size());
  return f;
}

}  // namespace abut::cli
