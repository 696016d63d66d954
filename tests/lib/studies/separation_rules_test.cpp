// Separation rules (ABS, SRSS, DDC) and Der Kiureghian's correlation coefficient
// against hand-computed values and their limiting cases.
#include "lib/studies/separation_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut {
namespace separation_rules_test {

// Closed forms of a few flops: relative round-off a few eps.
constexpr double kRel = 1e-14;

TEST(modalCorrelation, HandComputedValues) {
  // zeta = 0.05 both, T_i = 1, T_j = 2: r = 0.5,
  //   num = 8 (0.05^2) (1.5) 0.5^1.5 = 0.03 * 0.353553390593 = 0.0106066017178
  //   den = (1 - 0.25)^2 + 4 (0.05^2) 0.5 (1.5)^2 = 0.5625 + 0.01125 = 0.57375
  EXPECT_NEAR(modalCorrelation(1.0, 0.05, 2.0, 0.05), 0.0106066017178 / 0.57375, 1e-12);
  // T_j = 1.1 T_i, zeta = 0.05: r = 1/1.1 = 0.909091,
  //   num = 0.02 (1.909091) (0.866784) = 0.0330954
  //   den = (1 - 0.826446)^2 + 0.01 (0.909091)(3.644628) = 0.0301209 + 0.0331330 = 0.0632539
  //   rho = 0.523215 (6 digits carried by hand)
  EXPECT_NEAR(modalCorrelation(1.0, 0.05, 1.1, 0.05), 0.523215, 1e-6);
}

TEST(modalCorrelation, EqualPeriodsAndDampingGiveOne) {
  for (double T : {0.05, 0.3, 2.0})
    for (double z : {0.01, 0.05, 0.2}) EXPECT_NEAR(modalCorrelation(T, z, T, z), 1.0, kRel);
}

TEST(modalCorrelation, SymmetricAndMatchesTheEqualDampingForm) {
  EXPECT_NEAR(modalCorrelation(1.0, 0.02, 1.1, 0.05), modalCorrelation(1.1, 0.05, 1.0, 0.02), kRel);
  // Equal damping: rho = 8 z^2 (1 + r) r^1.5 / ((1 - r^2)^2 + 4 z^2 r (1 + r)^2).
  const double z = 0.05;
  for (double r : {0.2, 0.7, 0.95, 1.3, 4.0}) {
    const double expected = 8 * z * z * (1 + r) * std::pow(r, 1.5) /
                            (std::pow(1 - r * r, 2) + 4 * z * z * r * (1 + r) * (1 + r));
    EXPECT_NEAR(modalCorrelation(r, z, 1.0, z), expected, kRel * expected) << "r = " << r;
  }
}

TEST(modalCorrelation, DecaysWithPeriodRatioAndGrowsWithDamping) {
  EXPECT_GT(modalCorrelation(1.0, 0.05, 1.1, 0.05), modalCorrelation(1.0, 0.05, 1.5, 0.05));
  EXPECT_LT(modalCorrelation(1.0, 0.05, 10.0, 0.05), 1e-3);
  EXPECT_GT(modalCorrelation(1.0, 0.10, 1.5, 0.10), modalCorrelation(1.0, 0.05, 1.5, 0.05));
}

TEST(Separation, RulesOnA345Triangle) {
  EXPECT_DOUBLE_EQ(separationAbs(3.0, 4.0), 7.0);
  EXPECT_DOUBLE_EQ(separationSrss(3.0, 4.0), 5.0);
  EXPECT_DOUBLE_EQ(separationDdc(3.0, 4.0, 0.0), 5.0);                 // rho = 0: SRSS
  EXPECT_NEAR(separationDdc(3.0, 4.0, 0.5), std::sqrt(13.0), kRel);     // 9 + 16 - 12
  EXPECT_NEAR(separationDdc(3.0, 4.0, 1.0), 1.0, kRel);                // in phase: |uA - uB|
  EXPECT_NEAR(separationDdc(3.0, 4.0, -1.0), 7.0, kRel);               // opposite phase: ABS
  EXPECT_EQ(separationDdc(2.5, 2.5, 1.0), 0.0);                        // identical buildings never touch
}

TEST(Separation, RequiredSeparationOrdersTheRules) {
  // Equal periods: DDC = |uA - uB| <= SRSS <= ABS.
  const SeparationRules same = requiredSeparation({0.010, 0.004, 0.5, 0.5, 0.05, 0.05});
  EXPECT_NEAR(same.rho, 1.0, kRel);
  EXPECT_NEAR(same.ddc, 0.006, 1e-15);
  EXPECT_NEAR(same.srss, std::hypot(0.010, 0.004), 1e-15);
  EXPECT_NEAR(same.abs, 0.014, 1e-15);
  // Far-apart periods: DDC -> SRSS from below.
  const SeparationRules far = requiredSeparation({0.010, 0.004, 0.1, 1.0, 0.05, 0.05});
  EXPECT_LT(far.rho, 1e-2);
  EXPECT_LT(far.ddc, far.srss);
  EXPECT_GT(far.ddc, 0.99 * far.srss);
}

TEST(Separation, BadInputNamesTheField) {
  try {
    (void)separationAbs(-1.0, 0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "u_a");
  }
  EXPECT_THROW((void)separationDdc(1.0, 1.0, 1.5), InputError);
  EXPECT_THROW((void)modalCorrelation(0.0, 0.05, 1.0, 0.05), InputError);
  EXPECT_THROW((void)modalCorrelation(1.0, -0.01, 1.0, 0.05), InputError);
  EXPECT_THROW((void)modalCorrelation(1.0, 0.05, 1.0, 1.0), InputError);
}

// Undamped structures (a scene with "damping": {"type": "none"}) are valid input:
// the formula's numerator carries sqrt(zeta_i zeta_j), so rho = 0 for distinct
// periods, and 1 (the limit of equal ratios zeta -> 0) where it is 0/0.
TEST(modalCorrelation, UndampedLimits) {
  EXPECT_EQ(modalCorrelation(0.3, 0.0, 0.5, 0.0), 0.0);
  EXPECT_EQ(modalCorrelation(0.5, 0.0, 0.5, 0.0), 1.0);
  EXPECT_GT(modalCorrelation(0.5, 1e-6, 0.5, 1e-6), 1.0 - 1e-12);  // the limit it continues
  const SeparationRules r = requiredSeparation({0.03, 0.04, 0.3, 0.5, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(r.ddc, r.srss);  // rho = 0
}

}  // namespace separation_rules_test
}  // namespace abut
