// The scenes a study's check keeps for its runs (lib/batch/checked_scenes.hpp):
// taken once, never beyond the budget, and a study run with them gives the rows it
// gives without them, bit for bit (the runner's other tests compare with abut run).
#include "lib/batch/checked_scenes.hpp"

#include <gtest/gtest.h>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

namespace abut {
namespace checked_scenes_test {

Scene sceneWithRecord(std::size_t samples) {
  Scene scene;
  TabulatedAcceleration::Options options;
  scene.ground.push_back(makeExcitation(
      std::make_shared<TabulatedAcceleration>(0.01, std::vector<double>(samples, 0.5), options), Vec3::UnitX()));
  return scene;
}

TEST(CheckedScenes, EachSceneIsTakenOnce) {
  CheckedScenes kept(3);
  kept.Keep(1, sceneWithRecord(10));
  EXPECT_EQ(kept.kept(), 1u);
  EXPECT_EQ(kept.Take(0), nullptr);
  const std::unique_ptr<Scene> one = kept.Take(1);
  ASSERT_NE(one, nullptr);
  EXPECT_EQ(one->ground.size(), 1u);
  EXPECT_EQ(kept.Take(1), nullptr);
  EXPECT_EQ(kept.Take(-1), nullptr);
  EXPECT_EQ(kept.Take(3), nullptr);
}

// A record's samples count: a budget of two such scenes keeps two of five.
TEST(CheckedScenes, KeepsNoMoreThanTheBudget) {
  const std::size_t samples = 100000;  // 0.8 MB of values
  const std::size_t one = approximateSceneBytes(sceneWithRecord(samples));
  EXPECT_GE(one, samples * sizeof(double));
  EXPECT_LT(approximateSceneBytes(Scene{}), one);
  CheckedScenes kept(5, 2 * one + one / 2);
  for (std::int64_t t = 0; t < 5; ++t) kept.Keep(t, sceneWithRecord(samples));
  EXPECT_EQ(kept.kept(), 2u);
  EXPECT_NE(kept.Take(0), nullptr);
  EXPECT_NE(kept.Take(1), nullptr);
  for (std::int64_t t = 2; t < 5; ++t) EXPECT_EQ(kept.Take(t), nullptr) << t;
  CheckedScenes none(2, 0);
  none.Keep(0, Scene{});
  EXPECT_EQ(none.kept(), 0u);
}

}  // namespace checked_scenes_test
}  // namespace abut
