// The step-size check (lib/scene/step_size_check.hpp): contact periods from the
// apparent mass at the pair points (exact for point masses and for rigid-slab
// points off the mass centre), the shortest mode, and the warnings: on the row of
// 1-, 3- and 5-storey buildings at dt = 5 ms (where a pair's peak N is half its
// converged value), none at 1 ms, none on the shipped paper scene at its dt.
#include "lib/scene/step_size_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/io/scene_file.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut {
namespace step_size_check_test {

constexpr double kTwoPi = 6.283185307179586;
const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(StepSizeCheck, TwoOscillatorsContactPeriodAndModes) {
  Scene scene = ReadSceneFile(kScenes + "two-oscillators.json");
  const PreparedScene prepared(scene);
  const StepSizeScales s = stepSizeScalesOf(prepared, prepared.periods());
  ASSERT_EQ(s.contact.size(), 1u);
  // Two point masses 100 t and 300 t: m_eff = 100 x 300 / 400 = 75 t; k = kc = 1e6 kN/m.
  EXPECT_NEAR(s.contact[0].m_eff, 75.0, 1e-12 * 75.0);
  EXPECT_EQ(s.contact[0].k, 1e6);
  EXPECT_NEAR(s.contact[0].period, kTwoPi * std::sqrt(75.0 / 1e6), 1e-12);
  ASSERT_EQ(s.modes.size(), 2u);
  EXPECT_NEAR(s.modes[0].period, kTwoPi * std::sqrt(100.0 / 40000.0), 1e-12);

  // The shipped dt (0.5 ms) is fine; 6 ms > T_c / 10 = 5.44 ms is not (contact only:
  // T_min / 10 = 31 ms); 40 ms is coarse for both.
  EXPECT_TRUE(prepared.stepSizeWarningsFor(scene.analysis, true).empty());
  scene.analysis.transient.dt = 0.006;
  auto w = prepared.stepSizeWarningsFor(scene.analysis, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(mentions(w, "coarse for the contacts: 1 of 1 pairs")) << w[0];
  EXPECT_TRUE(mentions(w, "use dt <= 5.44 ms")) << w[0];
  EXPECT_TRUE(mentions(w, "--tolerance")) << w[0];
  EXPECT_TRUE(prepared.stepSizeWarningsFor(scene.analysis, false).empty());  // uncoupled: no contact
  scene.analysis.transient.dt = 0.04;
  w = prepared.stepSizeWarningsFor(scene.analysis, true);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(mentions(w, "coarse for the shortest mode: structure 'A'")) << w[1];
  EXPECT_TRUE(mentions(w, "period elongation")) << w[1];
  // The run carries them.
  scene.analysis.transient.duration = 0.2;
  EXPECT_EQ(prepared.Run().warnings, w);
}

// A rigid-slab point off the mass centre: its mobility along x is 1/m + (y - yc)^2 / J
// (ux = Ux - (y - yc) Rz), one such term for each building of the pair.
TEST(StepSizeCheck, SlabPointsAddTheirRotation) {
  const Scene scene = ReadSceneFile(kScenes + "row-of-three.json");
  const PreparedScene prepared(scene);
  const StepSizeScales s = stepSizeScalesOf(prepared, prepared.periods());
  ASSERT_EQ(s.contact.size(), 8u);  // 1|3: floor 1; 3|5: floors 1-3; two pairs per floor
  // |y - yc| = 3 m; J = m (8^2 + 12^2) / 12 as the file writes it (6 decimals).
  const auto mobility = [](double m) { return 1.0 / m + 9.0 / (std::round(m * (64.0 + 144.0) / 12.0 * 1e6) / 1e6); };
  EXPECT_EQ(s.contact[0].pair, "B1|B2 f1 y=3");
  EXPECT_NEAR(1.0 / s.contact[0].m_eff, mobility(80.0) + mobility(90.0), 1e-12);
  EXPECT_EQ(s.contact[7].pair, "B2|B3 f3 y=9");
  EXPECT_NEAR(1.0 / s.contact[7].m_eff, mobility(90.0) + mobility(100.0), 1e-12);
}

// The row under El Centro: dt = 5 ms (the scene's) is coarse for its contacts (T_c =
// 33 ms; measured: pair B2|B3 f1's peak N is 570 kN at 5 ms, 1645 kN at 1 ms, 1695 kN
// at 0.1 ms), 1 ms is not.
TEST(StepSizeCheck, RowOfThreeWarnsAtFiveMillisecondsNotAtOne) {
  Scene scene = ReadSceneFile(kScenes + "row-of-three.json");
  const PreparedScene prepared(scene);
  const auto coarse = prepared.stepSizeWarningsFor(scene.analysis, true);
  EXPECT_TRUE(mentions(coarse, "dt = 5 ms is coarse for the contacts: 8 of 8 pairs")) << coarse.at(0);
  scene.analysis.transient.dt = 0.001;
  const auto fine = prepared.stepSizeWarningsFor(scene.analysis, true);
  EXPECT_TRUE(fine.empty()) << fine.at(0);
}

// The paper's scene at its own dt (1 ms): no warning, rightly (measured: from 1 ms to
// 0.25 ms its pair forces change by 0.2 %, Hx by 0.2 %, Mz by 0.05 %, A's small Hy by 1.8 %;
// shortest T_c = 43 ms, shortest mode 0.20 s).
TEST(StepSizeCheck, PaperSceneAtItsStepHasNoWarning) {
  const Scene scene = ReadSceneFile(kScenes + "liolios-two-buildings.json");
  const PreparedScene prepared(scene);
  const auto w = prepared.stepSizeWarningsFor(scene.analysis, true);
  EXPECT_TRUE(w.empty()) << w.at(0);
}

}  // namespace step_size_check_test
}  // namespace abut
