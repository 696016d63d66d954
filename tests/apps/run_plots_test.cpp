// The plots of `abut run` (apps/cli/run_plots.hpp): a row of panels per structure,
// the pairs that closed with the largest peak first, none for an uncoupled run.
#include "apps/cli/run_plots.hpp"

#include <gtest/gtest.h>

#include "lib/io/scene_file.hpp"

namespace abut::cli {
namespace run_plots_test {

const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

TEST(RunPlots, PanelsFollowTheStructuresAndTheClosedPairs) {
  const SceneResult r = RunScene(ReadSceneFile(kScenes + "row-of-three.json", {{"/analysis/duration", 2.0}}));
  const Figure roofs = roofHistoryFigure(r);
  EXPECT_EQ(roofs.panels.size(), 2 * r.structures.size());
  EXPECT_EQ(roofs.rows, static_cast<int>(r.structures.size()));
  for (const auto& p : roofs.panels) ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(roofs.panels[0].series[0].x.size(), r.history->times().size());
  // mm of the roof history: the panel's largest value is the envelope's peak.
  double largest = 0.0;
  for (const double v : roofs.panels[0].series[0].y) largest = std::max(largest, std::abs(v));
  EXPECT_LE(largest, 1e3 * r.structures[0].Ux.peak * (1 + 1e-12));
  EXPECT_GT(largest, 0.5e3 * r.structures[0].Ux.peak);

  const auto forces = pairForceFigure(r);
  ASSERT_TRUE(forces.has_value());
  int closed = 0;
  for (const auto& p : r.pairs) closed += p.N.peak > 0.0;
  EXPECT_EQ(forces->panels.size(), std::min<std::size_t>(closed, kMaxPairPanels));
  ASSERT_GE(forces->panels.size(), 2u);
  // Largest peak first.
  const auto peakOf = [](const PlotPanel& p) { return *std::max_element(p.series[0].y.begin(), p.series[0].y.end()); };
  EXPECT_GE(peakOf(forces->panels[0]), peakOf(forces->panels[1]) * (1 - 1e-9) - 1e-9);

  const SceneResult alone =
      RunScene(ReadSceneFile(kScenes + "row-of-three.json", {{"/analysis/duration", 0.5}, {"/coupled", false}}));
  EXPECT_FALSE(pairForceFigure(alone).has_value());
}

}  // namespace run_plots_test
}  // namespace abut::cli
