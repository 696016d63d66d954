// ElasticSection and rectangularSection against the Liolios scene's tabulated
// section properties (shared/scenes/liolios-two-buildings.md, section 2).
#include "materials/elastic_section.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::materials {
namespace elastic_section_test {

constexpr double kE = 3.0e7;
constexpr double kG = kE / 2.4;

// The scene prints J as %.6e: the value is exact to half a unit in the 7th
// significant digit, 5e-10 m^4 for values of order 1e-3.
constexpr double kPrinted = 5e-10;
// A, Iy, Iz are products of short decimals: exact to a few ulps.
constexpr double kExact = 1e-15;

TEST(rectangularSection, MatchesSceneColumnA30x30) {
  const ElasticSection s = rectangularSection(0.3, 0.3, kE, kG);
  EXPECT_NEAR(s.A, 0.09, kExact);
  EXPECT_NEAR(s.Iz, 6.75e-4, kExact);
  EXPECT_NEAR(s.Iy, 6.75e-4, kExact);
  EXPECT_NEAR(s.J, 1.140750e-03, kPrinted);
  EXPECT_EQ(s.E, kE);
  EXPECT_EQ(s.G, 1.25e7);
}

TEST(rectangularSection, MatchesSceneColumnB40x60) {
  const ElasticSection s = rectangularSection(0.6, 0.4, kE, kG);  // dy = 0.6 (60 cm side along local y)
  EXPECT_NEAR(s.A, 0.24, kExact);
  EXPECT_NEAR(s.Iz, 7.2e-3, kExact);
  EXPECT_NEAR(s.Iy, 3.2e-3, kExact);
  EXPECT_NEAR(s.J, 7.512494e-03, kPrinted);
}

TEST(rectangularSection, MatchesSceneBeam30x80) {
  const ElasticSection s = rectangularSection(0.3, 0.8, kE, kG);
  EXPECT_NEAR(s.A, 0.24, kExact);
  EXPECT_NEAR(s.Iz, 1.8e-3, kExact);
  EXPECT_NEAR(s.Iy, 1.28e-2, kExact);
  EXPECT_NEAR(s.J, 5.501803e-03, kPrinted);
}

TEST(rectangleTorsionConstant, SymmetricAndThinStripLimit) {
  EXPECT_DOUBLE_EQ(rectangleTorsionConstant(0.3, 0.8), rectangleTorsionConstant(0.8, 0.3));
  // Thin strip b/a -> 0: J -> a b^3 / 3 - 0.21 b^4; the relative difference to
  // a b^3 / 3 is 0.63 b / a (first order), here 0.63e-3.
  const double a = 1.0, b = 1e-3;
  const double J = rectangleTorsionConstant(a, b);
  EXPECT_NEAR(J / (a * b * b * b / 3.0), 1.0 - 0.63 * b / a, 1e-12);
}

TEST(rectangularSection, RejectsNonPositiveInput) {
  EXPECT_THROW((void)rectangularSection(0.0, 0.3, kE, kG), InputError);
  EXPECT_THROW((void)rectangularSection(0.3, -1.0, kE, kG), InputError);
  EXPECT_THROW((void)rectangularSection(0.3, 0.3, 0.0, kG), InputError);
  EXPECT_THROW((void)rectangularSection(0.3, 0.3, kE, std::nan("")), InputError);
  ElasticSection s{kE, kG, 0.1, 1e-3, 1e-3, -1.0};
  try {
    s.Validate("beam");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "beam.J");
  }
}

}  // namespace elastic_section_test
}  // namespace abut::materials
