// Normal laws: the piecewise-linear form (1) of normal_law.hpp reproduces each
// law's curve; validation; fracture-memory state (trial / commit / revert).
#include "materials/normal_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"

namespace abut::materials {
namespace normal_law_test {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The scene's crushing law (liolios-two-buildings.md 7.2).
constexpr double kFc = 1125.0, kD1 = 0.0006, kD2 = 0.003;

double sceneLaw(double d) {
  if (d <= 0.0) return 0.0;
  if (d <= kD1) return kFc * d / kD1;
  if (d <= kD2) return kFc * (kD2 - d) / (kD2 - kD1);
  return 0.0;
}

TEST(PiecewiseLinearForm, CrushingLawHasTheDesignSlopeChanges) {
  const auto law = PiecewiseLinearLaw::crushing(kFc, kD1, kD2);
  const auto& f = law.piecewise();
  const double k0 = kFc / kD1, ks = kFc / (kD2 - kD1);
  ASSERT_EQ(f.numKinks(), 3);
  EXPECT_EQ(f.kinks[0], 0.0);
  EXPECT_EQ(f.kinks[1], kD1);
  EXPECT_EQ(f.kinks[2], kD2);
  // Slope changes are differences of secant slopes: relative round-off of a few eps.
  EXPECT_NEAR(f.slope_changes[0], k0, 4 * kEps * k0);
  EXPECT_NEAR(f.slope_changes[1], -k0 - ks, 4 * kEps * (k0 + ks));
  EXPECT_NEAR(f.slope_changes[2], ks, 4 * kEps * (k0 + ks));
  EXPECT_NEAR(f.minSlope(), -ks, 4 * kEps * (k0 + ks));
  EXPECT_NEAR(f.maxAbsSlope(), k0, 4 * kEps * k0);
  EXPECT_EQ(f.segment(-1e-3), -1);
  EXPECT_EQ(f.segment(0.0), -1);
  EXPECT_EQ(f.segment(1e-4), 0);
  EXPECT_EQ(f.segment(1e-3), 1);
  EXPECT_EQ(f.segment(5e-3), 2);
}

TEST(PiecewiseLinearLaw, ReproducesTheSceneCurveEverywhere) {
  const auto law = PiecewiseLinearLaw::crushing(kFc, kD1, kD2);
  // p = sum k_i (d - d_i): each term is at most (k0 + ks) * d ~ Fc * d / d1, so the
  // round-off is a few eps times that scale.
  for (int i = -10; i <= 600; ++i) {
    const double d = i * 1e-5;
    const double scale = kFc * std::max(1.0, std::abs(d) / kD1);
    EXPECT_NEAR(law.force(d), sceneLaw(d), 16 * kEps * scale) << "d = " << d;
  }
}

TEST(PiecewiseLinearLaw, BeyondTheLastPointHoldsOrExtends) {
  using P = PiecewiseLinearLaw;
  const std::vector<P::Point> pts{{0.0, 0.0}, {0.001, 100.0}, {0.002, 150.0}};
  P hold(pts);
  P::Options ext;
  ext.beyond = P::Beyond::kExtend;
  P extend(pts, ext);
  EXPECT_NEAR(hold.force(0.0015), 125.0, 1e-12);
  EXPECT_NEAR(hold.force(0.01), 150.0, 1e-12);
  EXPECT_NEAR(extend.force(0.01), 150.0 + 50.0 / 0.001 * 0.008, 1e-10);
  EXPECT_EQ(hold.force(-0.1), 0.0);
}

TEST(PiecewiseLinearLaw, RejectsBadPointsNamingTheField) {
  using P = PiecewiseLinearLaw;
  const auto expectField = [](const std::vector<P::Point>& pts, const std::string& what) {
    try {
      P law(pts);
      FAIL() << "accepted " << what;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "points") << what;
      EXPECT_NE(std::string(e.what()).find("points"), std::string::npos);
    }
  };
  expectField({{0.0, 0.0}}, "one point");
  expectField({{0.001, 0.0}, {0.002, 10.0}}, "not starting at 0");
  expectField({{0.0, 5.0}, {0.002, 10.0}}, "starting with a force");
  expectField({{0.0, 0.0}, {0.002, 10.0}, {0.001, 20.0}}, "decreasing d");
  expectField({{0.0, 0.0}, {0.002, 10.0}, {0.002, 20.0}}, "repeated d");
  expectField({{0.0, 0.0}, {0.002, -10.0}}, "tension");
  expectField({{0.0, 0.0}, {0.002, 0.0}}, "no positive force");
  expectField({{0.0, 0.0}, {std::nan(""), 1.0}}, "NaN");
  try {
    P::Options o;
    o.fracture_memory = true;
    P bad({{0.0, 0.0}, {0.001, 10.0}, {0.002, 5.0}}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "fracture_memory");
  }
  P::Options ext;
  ext.beyond = P::Beyond::kExtend;
  EXPECT_THROW(P({{0.0, 0.0}, {0.001, 10.0}, {0.002, 5.0}}, ext), InputError);
  P::Options damp;
  damp.damping = -1.0;
  EXPECT_THROW(P({{0.0, 0.0}, {0.001, 10.0}}, damp), InputError);
  // The value is in the message: the offending point list.
  try {
    P law({{0.0, 0.0}, {0.002, 10.0}, {0.001, 20.0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[0.001, 20]"), std::string::npos) << e.what();
  }
}

TEST(PiecewiseLinearLaw, FractureMemoryBreaksOnlyOnCommitAndRevertUndoes) {
  PiecewiseLinearLaw::Options o;
  o.fracture_memory = true;
  auto law = PiecewiseLinearLaw::crushing(kFc, kD1, kD2, o);
  EXPECT_EQ(law.breakPenetration(), kD2);
  law.SetTrialPenetration(kD2);  // at d2, not past it
  EXPECT_FALSE(law.trialBroken());
  law.SetTrialPenetration(kD2 * 1.01);
  EXPECT_TRUE(law.trialBroken());
  EXPECT_FALSE(law.broken());
  EXPECT_NEAR(law.force(kD1), kFc, 1e-9);  // still intact within the step
  law.Revert();
  EXPECT_FALSE(law.trialBroken());
  law.Commit();
  EXPECT_FALSE(law.broken());
  law.SetTrialPenetration(kD2 * 1.01);
  law.Commit();
  EXPECT_TRUE(law.broken());
  EXPECT_EQ(law.piecewise().numKinks(), 0);
  for (double d : {1e-5, kD1, 2e-3, 1e-2}) EXPECT_EQ(law.force(d), 0.0);
  law.SetTrialPenetration(0.0);  // broken stays broken
  law.Commit();
  EXPECT_TRUE(law.broken());
  // clone() copies state
  EXPECT_TRUE(law.clone()->broken());
  // Holonomic (no memory): never breaks.
  auto holo = PiecewiseLinearLaw::crushing(kFc, kD1, kD2);
  holo.SetTrialPenetration(1.0);
  holo.Commit();
  EXPECT_FALSE(holo.broken());
  EXPECT_NEAR(holo.force(kD1), kFc, 1e-9);
}

TEST(PiecewiseLinearLaw, BreakPenetrationIsTheStartOfTheFinalZeroRun) {
  PiecewiseLinearLaw::Options o;
  o.fracture_memory = true;
  PiecewiseLinearLaw law({{0.0, 0.0}, {0.001, 10.0}, {0.002, 0.0}, {0.004, 0.0}}, o);
  EXPECT_EQ(law.breakPenetration(), 0.002);
}

TEST(LinearElasticLaw, IsOneKinkAndRejectsBadStiffness) {
  LinearElasticLaw law(1e6);
  EXPECT_EQ(law.piecewise().numKinks(), 1);
  EXPECT_EQ(law.force(0.002), 2000.0);
  EXPECT_EQ(law.force(-0.002), 0.0);
  EXPECT_EQ(law.name(), "linear");
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    try {
      LinearElasticLaw l(bad);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "kc");
    }
  }
  EXPECT_THROW((void)law.force(std::nan("")), InputError);
}

TEST(HertzLaw, SecantLinearisationConvergesWithOrderThreeHalves) {
  // The largest error of the secant interpolation of kh d^1.5 with N uniform
  // segments on [0, d_max] (secants lie above the convex curve) is (4/27) kh h^1.5 at d = 4h/9 on the first segment
  // (the header derives it): check the value at that point to round-off and the
  // measured order over 5 halvings of h.
  const double kh = 2.0e7, d_max = 0.004;
  double previous = 0.0;
  for (int n = 4; n <= 128; n *= 2) {
    HertzLaw::Options o;
    o.segments = n;
    HertzLaw law(kh, d_max, o);
    const double h = d_max / n;
    const double expected = 4.0 / 27.0 * kh * std::pow(h, 1.5);
    const double err = law.force(4.0 * h / 9.0) - law.exactForce(4.0 * h / 9.0);
    EXPECT_NEAR(err, expected, 64 * kEps * kh * std::pow(h, 1.5)) << "N = " << n;
    // Nowhere on [0, d_max] is the error larger nor the secant below the curve.
    double worst = 0.0;
    for (int i = 0; i <= 20 * n; ++i) {
      const double d = d_max * i / (20.0 * n);
      const double e = law.force(d) - law.exactForce(d);
      EXPECT_GE(e, -64 * kEps * law.exactForce(d_max)) << d;
      worst = std::max(worst, e);
    }
    EXPECT_LE(worst, expected * (1 + 1e-9));
    if (previous > 0.0) {
      EXPECT_NEAR(std::log2(previous / err), 1.5, 1e-9);
    }
    previous = err;
    // Nodes are exact and the extension continues with the last slope.
    EXPECT_NEAR(law.force(d_max), law.exactForce(d_max), 64 * kEps * law.exactForce(d_max));
    const double last = (law.exactForce(d_max) - law.exactForce(d_max - h)) / h;
    EXPECT_NEAR(law.force(2 * d_max), law.exactForce(d_max) + last * d_max, 1e-9 * law.exactForce(d_max));
  }
  HertzLaw::Options bad;
  bad.segments = 0;
  try {
    HertzLaw law(kh, d_max, bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "segments");
  }
  EXPECT_THROW(HertzLaw(kh, 0.0), InputError);
  EXPECT_THROW(HertzLaw(-kh, d_max), InputError);
}

}  // namespace normal_law_test
}  // namespace abut::materials
