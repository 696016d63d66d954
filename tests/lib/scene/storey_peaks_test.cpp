// Storey peaks (OutputSpec::storey_peaks, lib/scene/scene_runner.hpp): the drift
// of a one-storey building is its roof displacement over its height; the absolute
// floor acceleration of an undamped building whose mass is all on the slab times
// that mass is its base shear (Newton: m a_abs = -K u); storeys of a taller
// building are ordered by height, and the option off changes no other peak.
#include <gtest/gtest.h>

#include "lib/io/scene_file.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut {
namespace {

const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

TEST(StoreyPeaks, OneStoreyDriftIsTheRoofDisplacementOverTheHeight) {
  const Scene scene = ReadSceneFile(kScenes + "liolios-two-buildings.json",
                                    {{"/output/history", false}, {"/output/storeys", true}, {"/analysis/duration", 2.0}});
  const SceneResult r = RunScene(scene);
  for (const auto& s : r.structures) {
    ASSERT_EQ(s.storeys.size(), 1u) << s.name;
    const StoreyResult& st = s.storeys[0];
    EXPECT_EQ(st.level, 1);
    EXPECT_EQ(st.z, 4.0);
    EXPECT_GT(st.height, 0.0);
    EXPECT_NEAR(st.drift_x.peak * st.height, s.Ux.peak, 1e-15 * s.Ux.peak + 1e-18) << s.name;
    EXPECT_NEAR(st.drift_y.peak * st.height, s.Uy.peak, 1e-15 * s.Uy.peak + 1e-18) << s.name;
  }
}

TEST(StoreyPeaks, FloorAccelerationTimesTheSlabMassIsTheBaseShear) {
  // Uncoupled, undamped, without P-Delta: the slab is the only mass (the frames are
  // massless), so m a_abs,x = -(K u)_x summed = -Hx at every step.
  const Scene scene = ReadSceneFile(kScenes + "liolios-two-buildings.json",
                                    {{"/output/history", false},
                                     {"/output/storeys", true},
                                     {"/coupled", false},
                                     {"/pdelta", false},
                                     {"/damping", {{"type", "none"}}},
                                     {"/analysis/duration", 2.0}});
  const SceneResult r = RunScene(scene);
  for (const auto& s : r.structures) {
    const StoreyResult& st = s.storeys.at(0);
    EXPECT_NEAR(s.mass * st.acc_x.peak, s.Hx.peak, 1e-6 * s.Hx.peak) << s.name;
    EXPECT_GT(st.acc_x.peak, 0.5);  // the shaking is felt: ~0.1 g and more
  }
}

TEST(StoreyPeaks, StoreysOfATallerBuildingGoUpAndTheOptionChangesNoOtherPeak) {
  const SceneOverrides base = {{"/output/history", false}, {"/analysis/duration", 1.0}};
  SceneOverrides with = base;
  with.push_back({"/output/storeys", true});
  const SceneResult off = RunScene(ReadSceneFile(kScenes + "row-of-three.json", base));
  const SceneResult on = RunScene(ReadSceneFile(kScenes + "row-of-three.json", with));
  std::size_t tallest = 0;
  for (std::size_t s = 0; s < on.structures.size(); ++s) {
    EXPECT_TRUE(off.structures[s].storeys.empty());
    EXPECT_EQ(on.structures[s].Hx.peak, off.structures[s].Hx.peak);
    EXPECT_EQ(on.structures[s].Ux.peak, off.structures[s].Ux.peak);
    const auto& st = on.structures[s].storeys;
    for (std::size_t k = 1; k < st.size(); ++k) {
      EXPECT_GT(st[k].z, st[k - 1].z);
      EXPECT_NEAR(st[k].height, st[k].z - st[k - 1].z, 1e-12);
    }
    tallest = std::max(tallest, st.size());
  }
  EXPECT_GE(tallest, 3u);
  for (std::size_t p = 0; p < on.pairs.size(); ++p) EXPECT_EQ(on.pairs[p].N.peak, off.pairs[p].N.peak);
}


// Storey shears of the row of three (1, 3 and 5 storeys, P-Delta on): storey 1 carries
// the base shear (the same elements' forces, at the supports); uncoupled, undamped,
// the frames massless, the top storey's shear is the top slab's mass times its
// absolute acceleration at every step (Newton for the top floor), so their peaks agree.
TEST(StoreyPeaks, StoreyShearsAreTheBaseShearAtTheBottomAndTheTopFloorsInertiaAtTheTop) {
  const SceneResult r = RunScene(ReadSceneFile(kScenes + "row-of-three.json",
                                               {{"/output/history", false},
                                                {"/output/storeys", true},
                                                {"/coupled", false},
                                                {"/damping", {{"type", "none"}}},
                                                {"/analysis/duration", 2.0}}));
  for (const auto& s : r.structures) {
    ASSERT_FALSE(s.storeys.empty()) << s.name;
    EXPECT_NEAR(s.storeys.front().shear_x.peak, s.Hx.peak, 1e-9 * s.Hx.peak) << s.name;
    EXPECT_NEAR(s.storeys.front().shear_y.peak, s.Hy.peak, 1e-9 * s.Hy.peak + 1e-9) << s.name;
    const StoreyResult& top = s.storeys.back();
    const double slab_mass = s.mass / static_cast<double>(s.storeys.size());  // equal slabs (80 or 100 t)
    EXPECT_NEAR(top.shear_x.peak, slab_mass * top.acc_x.peak, 1e-6 * top.shear_x.peak) << s.name;
  }
}

}  // namespace
}  // namespace abut
