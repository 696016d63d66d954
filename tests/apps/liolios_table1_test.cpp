// Golden-result regression for our Table 1 of the paper's two-building example
// (apps/models/liolios_two_buildings.cpp, shared/scenes/liolios-two-buildings.md):
// U0 and C-H-0 with Houbolt at dt = 1 ms, the acceptance checks against the
// paper's uncoupled row, and Houbolt/Newmark agreement as dt shrinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "apps/cli/table1.hpp"
#include "apps/models/liolios_two_buildings.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::cli {
namespace liolios_table1_test {

// Stored with Houbolt, dt = 1 ms, 0-5 s, Lemke (12 significant digits); the peaks
// interpolated between the samples (OutputSpec::peaks, the default since 2026-12-20).
constexpr Table1Row kGoldenU0{9.020359502174e+02, 0.0, 0.0, 3.080848072779e+03, 5.934761346286e+02,
                              1.211119764781e+04};
constexpr Table1Row kGoldenCH0{8.125836941497e+02, 1.099855631858e+02, 3.781618449751e+03,
                               3.199971158942e+03, 7.681626662851e+02, 1.184637377187e+04};
// The same runs with the largest samples as the peaks ("peaks": "sampled"): the rows
// stored before the interpolation, unchanged, so it is the only change (it moves
// the peaks by 4e-8 to 3.5e-5 relative at this step).
constexpr Table1Row kSampledU0{9.020359104521e+02, 0.0, 0.0, 3.080818730527e+03, 5.934556036986e+02,
                               1.211086867047e+04};
constexpr Table1Row kSampledCH0{8.125796175157e+02, 1.099850092025e+02, 3.781584365095e+03,
                                3.199971011726e+03, 7.681597703641e+02, 1.184618339597e+04};

// Tolerances. What may legitimately differ between builds (compiler, -O level,
// FMA contraction, ASan/Debug) is floating-point round-off. U0 is linear: its
// peaks change by a few 1e-13 relative at most, so 1e-6 leaves a margin of 1e7
// and still catches any change of the model (a 1 mm shift of a column moves the
// peaks by ~1e-4). C-H-0 has ~250 contact episodes, but its laws are
// continuous (N(d) and the stick/slip force have no jumps), so a round-off
// perturbation does not switch the trajectory: running it with another exact
// LCP solver (Murty instead of Lemke: different pivoting, same solutions to
// round-off) changes its peaks by 1.3e-12 relative (measured; asserted below
// with 1e-8). 1e-5 is a wide margin over that, far below what a change of
// physics does (friction 0.40 -> 0.41, or dt 1 -> 0.5 ms, moves peaks by 1e-3).
constexpr double kRelU0 = 1e-6;
constexpr double kRelCH0 = 1e-5;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

Table1Row run(const std::string& id, const std::string& integrator, double dt, double duration = 5.0,
              const std::string& solver = "lemke", PeakEstimate peaks = PeakEstimate::kInterpolated) {
  models::LioliosSettings s;
  s.integrator = integrator;
  s.dt = dt;
  s.duration = duration;
  s.lcp_solver = solver;
  Scene scene = models::buildLioliosScene(models::lioliosCaseById(id), s);
  scene.output.record_history = false;
  scene.output.peaks = peaks;
  return table1RowOf(RunScene(scene));
}

void ExpectRow(const Table1Row& got, const Table1Row& want, double rel, double zero_scale) {
  const auto g = valuesOf(got), w = valuesOf(want);
  for (int i = 0; i < 6; ++i) {
    const double tol = w[i] == 0.0 ? 1e-9 * zero_scale : rel * std::abs(w[i]);
    EXPECT_NEAR(g[i], w[i], tol) << kTable1Labels[i];
  }
}

double maxRelDifference(const Table1Row& a, const Table1Row& b) {
  const auto va = valuesOf(a), vb = valuesOf(b);
  double m = 0.0;
  for (int i = 0; i < 6; ++i)
    if (va[i] != 0.0) m = std::max(m, std::abs(vb[i] - va[i]) / std::abs(va[i]));
  return m;
}

TEST(LioliosTable1, UncoupledU0MatchesTheStoredRow) {
  const Table1Row u0 = run("U0", "houbolt", 0.001);
  ExpectRow(u0, kGoldenU0, kRelU0, kGoldenU0.HxA);
}

TEST(LioliosTable1, CoupledCH0MatchesTheStoredRow) {
  const Table1Row c = run("C-H-0", "houbolt", 0.001);
  ExpectRow(c, kGoldenCH0, kRelCH0, kGoldenCH0.HxA);
}

TEST(LioliosTable1, SampledPeaksMatchTheRowsStoredBeforeTheInterpolation) {
  ExpectRow(run("U0", "houbolt", 0.001, 5.0, "lemke", PeakEstimate::kSampled), kSampledU0, kRelU0, kSampledU0.HxA);
  ExpectRow(run("C-H-0", "houbolt", 0.001, 5.0, "lemke", PeakEstimate::kSampled), kSampledCH0, kRelCH0,
            kSampledCH0.HxA);
}

TEST(LioliosTable1, U0WithinOnePercentOfThePaperAndASymmetric) {
  const Table1Row u0 = run("U0", "houbolt", 0.001);
  const auto& p = models::kPaperUncoupled;
  // The acceptance criterion of issue 5: 1 % on the four non-zero entries.
  EXPECT_NEAR(u0.HxA, p.HxA, 0.01 * p.HxA);
  EXPECT_NEAR(u0.HxB, p.HxB, 0.01 * p.HxB);
  EXPECT_NEAR(u0.HyB, p.HyB, 0.01 * p.HyB);
  EXPECT_NEAR(u0.MzB, p.MzB, 0.01 * p.MzB);
  // A is symmetric and shaken along X: Hy and Mz are round-off (measured 2e-16 kN
  // and 2e-11 kNm against Hx = 902 kN).
  EXPECT_LE(std::abs(u0.HyA), 1e-9 * u0.HxA);
  EXPECT_LE(std::abs(u0.MzA), 1e-9 * u0.HxA);
  // Its influence coefficients are therefore undefined, not huge numbers.
  const auto c = influenceOf(run("C-H-0", "houbolt", 0.001), u0);
  EXPECT_TRUE(c[0].has_value());
  EXPECT_FALSE(c[1].has_value());
  EXPECT_FALSE(c[2].has_value());
  EXPECT_EQ(formatCoefficient(c[1]), "n/a");
}

TEST(LioliosTable1, CH0IsInsensitiveToRoundOff) {
  // Same problem, different exact LCP solver: differences are round-off only.
  const Table1Row lemke = run("C-H-0", "houbolt", 0.001, kSanitized ? 1.5 : 5.0, "lemke");
  const Table1Row murty = run("C-H-0", "houbolt", 0.001, kSanitized ? 1.5 : 5.0, "murty");
  EXPECT_LT(maxRelDifference(lemke, murty), 1e-8);
}

TEST(LioliosTable1, HouboltAndNewmarkAgreeAsDtShrinks) {
  // Both second order: their difference is the sum of two O(dt^2) errors plus
  // contact-timing errors O(dt). Measured max relative difference over the six
  // peaks: 1.3 % at 2 ms, 0.33 % at 0.5 ms (over 5 s); over the first 1.5 s
  // (sanitizer builds): 1.7 % and 0.23 %.
  const double T = kSanitized ? 1.5 : 5.0;
  const double coarse = maxRelDifference(run("C-H-0", "houbolt", 0.002, T), run("C-H-0", "newmark", 0.002, T));
  const double fine = maxRelDifference(run("C-H-0", "houbolt", 0.0005, T), run("C-H-0", "newmark", 0.0005, T));
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 0.01);  // the two integrators within 1 % at 0.5 ms
}

TEST(LioliosTable1, FormattedTableHasAllColumns) {
  const std::string t = formatTable1(models::kPaperUncoupled, kGoldenU0, models::kPaperCoupled, kGoldenCH0);
  for (const char* s : {"paper", "abut U0", "abut C-H-0", "A Hx [kN]", "B Mz [kNm]", "n/a", "-0.130", "+0.039"})
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
}

}  // namespace liolios_table1_test
}  // namespace abut::cli
