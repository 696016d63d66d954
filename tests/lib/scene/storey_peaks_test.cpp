// Storey peaks (OutputSpec::storey_peaks, lib/scene/scene_runner.hpp): the drift
// of a one-storey building is its roof displacement over its height; the absolute
// floor acceleration of an undamped building whose mass is all on the slab times
// that mass is its base shear (Newton: m a_abs = -K u); storeys of a taller
// building are ordered by height, and the option off changes no other peak.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lib/io/scene_file.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/exact_pounding_solver.hpp"

namespace abut {
namespace storey_peaks_test {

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


// A hand-built two-storey shear building (slab masses m1, m2 on storey springs k1, k2,
// 3 m storeys, undamped) against its exact response (lib/studies/exact_pounding_solver
// with no gap spring: the closed-form modal solution under the paper's ground motion),
// sampled every 0.1 ms: drift ratios u1/h, (u2 - u1)/h; absolute accelerations
// -(K u)_k / m_k; storey shears k1 u1, k2 (u2 - u1). Newmark at 0.1 ms over about ten
// cycles of the first mode has a phase error of order 2 pi n (omega dt)^2 / 12 ~ 1e-5
// and the 0.1 ms sampling of the exact peaks misses them by ~1e-6 (measured: 2e-7 to
// 2e-6): bound 2e-5.
TEST(StoreyPeaks, TwoStoreyShearBuildingMatchesItsExactResponse) {
  const double m1 = 100, m2 = 80, k1 = 40000, k2 = 30000, h = 3.0;
  const nlohmann::json scene = {
      {"format", "abut-scene-1"},
      {"name", "two-storey"},
      {"units", {{"force", "kN"}, {"length", "m"}, {"time", "s"}, {"mass", "t"}}},
      {"structures",
       {{{"name", "S"},
         {"nodes",
          {{{"id", "base"}, {"xyz", {0, 0, 0}}, {"ndof", 3}, {"fix", "all"}},
           {{"id", "n1"}, {"xyz", {0, 0, h}}, {"ndof", 3}},
           {{"id", "n2"}, {"xyz", {0, 0, 2 * h}}, {"ndof", 3}}}},
         {"springs",
          {{{"id", "s1"}, {"nodes", {"base", "n1"}}, {"k", {k1, k1, 1e5}}},
           {{"id", "s2"}, {"nodes", {"n1", "n2"}}, {"k", {k2, k2, 1e5}}}}},
         {"slabs",
          {{{"id", "f1"}, {"master", {0, 0, h}}, {"slaves", {"n1"}}, {"mass", m1}, {"polar_inertia", 100}},
           {{"id", "f2"}, {"master", {0, 0, 2 * h}}, {"slaves", {"n2"}}, {"mass", m2}, {"polar_inertia", 100}}}}}}},
      {"pdelta", false},
      {"damping", {{"type", "none"}}},
      {"coupled", false},
      {"ground_motions", {{{"type", "decaying_sine"}, {"u0", 0.01}, {"decay", 2}, {"omega", 12.566370614359172},
                           {"duration", 5}, {"direction", "x"}}}},
      {"analysis", {{"integrator", "newmark"}, {"dt", 1e-4}, {"duration", 2.0}, {"step_control", "accept"}}},
      {"output", {{"history", false}, {"storeys", true}}}};
  const SceneResult r = RunScene(ParseScene(scene, "two-storey", "."));
  ASSERT_EQ(r.structures.size(), 1u);
  const auto& st = r.structures[0].storeys;
  ASSERT_EQ(st.size(), 2u);

  Matrix M = Matrix::Zero(2, 2), K(2, 2);
  M.diagonal() << m1, m2;
  K << k1 + k2, -k2, -k2, k2;
  ExactPoundingOptions options;
  options.duration = 2.0;
  const auto exact = ExactPoundingSolver::decayingSine(M, Matrix::Zero(2, 2), K, Vector::Ones(2), {});
  std::vector<double> times;
  for (int k = 1; k <= 20000; ++k) times.push_back(k * 1e-4);
  double d1 = 0, d2 = 0, a1 = 0, a2 = 0;
  for (const Vector& x : exact.statesAt(times, options)) {
    const Vector u = x.head(2), f = K * u;
    d1 = std::max(d1, std::abs(u(0)) / h), d2 = std::max(d2, std::abs(u(1) - u(0)) / h);
    a1 = std::max(a1, std::abs(f(0)) / m1), a2 = std::max(a2, std::abs(f(1)) / m2);
  }
  std::cout << fmt::format("two storeys: drift {:.2e} {:.2e}, acc {:.2e} {:.2e} relative to exact\n",
                           st[0].drift_x.peak / d1 - 1, st[1].drift_x.peak / d2 - 1, st[0].acc_x.peak / a1 - 1,
                           st[1].acc_x.peak / a2 - 1);
  EXPECT_NEAR(st[0].drift_x.peak, d1, 2e-5 * d1);
  EXPECT_NEAR(st[1].drift_x.peak, d2, 2e-5 * d2);
  EXPECT_NEAR(st[0].acc_x.peak, a1, 2e-5 * a1);
  EXPECT_NEAR(st[1].acc_x.peak, a2, 2e-5 * a2);
  EXPECT_NEAR(st[0].shear_x.peak, k1 * h * d1, 2e-5 * k1 * h * d1);
  EXPECT_NEAR(st[1].shear_x.peak, k2 * h * d2, 2e-5 * k2 * h * d2);
  EXPECT_NEAR(st[0].shear_x.peak, r.structures[0].Hx.peak, 1e-9 * r.structures[0].Hx.peak);
}

}  // namespace storey_peaks_test
}  // namespace abut
