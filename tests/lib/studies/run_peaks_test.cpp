// Run peaks (lib/studies/run_peaks.hpp) and the prepared-structure reuse of
// PreparedScene(same_structures, scene) that studies rely on: the columns a scene
// predicts are the peaks its run gives, and a run on reused structures equals a
// fresh one bit for bit.
#include "lib/studies/run_peaks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>

#include "lib/io/scene_file.hpp"

namespace abut {
namespace run_peaks_test {

const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

SceneOverrides noHistory(SceneOverrides more = {}) {
  more.push_back({"/output/history", false});
  return more;
}

TEST(RunPeaks, ColumnsOfTheSceneAreThePeaksOfItsRun) {
  for (const char* file : {"two-oscillators.json", "liolios-two-buildings.json", "row-of-three.json"}) {
    const Scene scene = ReadSceneFile(kScenes + file, noHistory({{"/analysis/duration", 0.5}, {"/output/storeys", true}}));
    const SceneResult r = RunScene(scene);
    const auto peaks = runPeaksOf(r);
    const auto columns = runPeakColumnsOf(scene);
    ASSERT_EQ(peaks.size(), columns.size()) << file;
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      EXPECT_EQ(peaks[i].name, columns[i].name) << file;
      EXPECT_EQ(peaks[i].integer, columns[i].integer) << peaks[i].name;
    }
  }
}

TEST(RunPeaks, ValuesAreTheEnvelopePeaks) {
  const Scene scene = ReadSceneFile(kScenes + "two-oscillators.json", noHistory());
  const SceneResult r = RunScene(scene);
  const auto peaks = runPeaksOf(r);
  ASSERT_EQ(peaks.size(), 2u * 6u + 7u);
  EXPECT_EQ(peaks[0].name, "A.Hx");
  EXPECT_EQ(peaks[0].value, r.structures[0].Hx.peak);
  EXPECT_EQ(peaks[9].name, "B.Ux");
  EXPECT_EQ(peaks[9].value, r.structures[1].Ux.peak);
  EXPECT_EQ(peaks[12].name, "AB.N");
  EXPECT_EQ(peaks[12].value, r.pairs[0].N.peak);
  EXPECT_GT(peaks[12].value, 0.0);  // the oscillators do pound
  EXPECT_EQ(peaks[15].name, "AB.impacts");
  EXPECT_EQ(peaks[15].value, r.pairs[0].impacts);
  EXPECT_TRUE(peaks[15].integer);
  // Uncoupled: no pair peaks, but the columns stay (empty cells).
  const Scene uncoupled = ReadSceneFile(kScenes + "two-oscillators.json", noHistory({{"/coupled", false}}));
  EXPECT_EQ(runPeaksOf(RunScene(uncoupled)).size(), 12u);
  EXPECT_EQ(runPeakColumnsOf(uncoupled).size(), 19u);
}

// Laws, gaps, ground motion, analysis: all may differ from the scene the structures were prepared from.
TEST(RunPeaks, ReusedStructuresRunBitForBitAsFreshOnes) {
  const Scene first = ReadSceneFile(kScenes + "liolios-two-buildings.json", noHistory({{"/analysis/duration", 1.0}}));
  const PreparedScene prepared(first);
  const Scene other = ReadSceneFile(
      kScenes + "liolios-two-buildings.json",
      noHistory({{"/analysis/duration", 1.5},
                 {"/analysis/integrator", "newmark"},
                 {"/interfaces/0/pairs/0/gap", 0.002},
                 {"/interfaces/0/pairs/1/normal_law", {{"type", "linear"}, {"kc", 5e5}}},
                 {"/ground_motions/0/u0", 0.02}}));
  const auto reused = runPeaksOf(PreparedScene(prepared, other).Run());
  const auto fresh = runPeaksOf(PreparedScene(other).Run());
  ASSERT_EQ(reused.size(), fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    EXPECT_EQ(reused[i].name, fresh[i].name);
    if (!(std::isnan(reused[i].value) && std::isnan(fresh[i].value)))  // NaN: a fracture time of neither
      EXPECT_EQ(reused[i].value, fresh[i].value) << fresh[i].name;  // exact
  }
  // and the changes did change the response
  EXPECT_NE(fresh[0].value, runPeaksOf(prepared.Run())[0].value);
}

TEST(RunPeaks, ReuseRefusesADifferentInterfaceGeometry) {
  const Scene first = ReadSceneFile(kScenes + "two-oscillators.json", noHistory());
  const PreparedScene prepared(first);
  const Scene moved = ReadSceneFile(kScenes + "two-oscillators.json", noHistory({{"/interfaces/0/pairs/0/normal", {-1, 0, 0}}}));
  EXPECT_THROW(PreparedScene(prepared, moved), LogicError);
}

}  // namespace run_peaks_test
}  // namespace abut
