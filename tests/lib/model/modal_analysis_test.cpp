// Modal analysis: SDOF and two-storey shear building against closed forms,
// mass normalisation and effective masses.
#include "lib/model/modal_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace modal_analysis_test {

using testing::ColumnAt;
using testing::kG;
using testing::kH;

// Eigenvalues of small well-conditioned problems: relative round-off ~ n eps
// times the spread of the spectrum (< 1e3 here).
constexpr double kRel = 1e-11;

TEST(ModalAnalysis, SingleStoreyPeriodsAre2PiSqrtMOverK) {
  Domain d;
  const StructureId s = d.AddStructure("S");
  const ColumnAt c{0, 0, Vec3::UnitX(), 0.6, 0.4};
  const double m = 25.0, J = 40.0;
  testing::AddStorey(d, s, {c}, 0, 0, m, J, true);
  const ModalResult r = ModalAnalysis(assemble(d), s);
  const double kx = testing::swayY(c), ky = testing::swayZ(c);
  const double kt = kG * materials::rectangleTorsionConstant(0.6, 0.4) / kH;
  std::vector<double> expected = {2 * std::numbers::pi * std::sqrt(m / kx), 2 * std::numbers::pi * std::sqrt(m / ky),
                                  2 * std::numbers::pi * std::sqrt(J / kt)};
  std::sort(expected.begin(), expected.end(), std::greater<>());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.periods(i), expected[static_cast<std::size_t>(i)], kRel * expected[static_cast<std::size_t>(i)]);
  EXPECT_NEAR(r.frequencies(0), 1.0 / r.periods(0), kRel * r.frequencies(0));
}

TEST(ModalAnalysis, TwoStoreyShearBuildingAgainstClosedForm) {
  // Two rigid-beam storeys (rotations fixed at every floor), masses m1, m2,
  // storey stiffnesses k1, k2 (X direction):
  //   omega^2 = (a -+ sqrt(a^2 - 4 k1 k2 / (m1 m2))) / 2,  a = (k1 + k2)/m1 + k2/m2.
  Domain d;
  const StructureId s = d.AddStructure("S");
  const std::vector<ColumnAt> cols1 = {{0, 0, Vec3::UnitX(), 0.6, 0.4}, {6, 0, Vec3::UnitX(), 0.6, 0.4}};
  const std::vector<ColumnAt> cols2 = {{0, 0, Vec3::UnitX(), 0.3, 0.3}, {6, 0, Vec3::UnitX(), 0.3, 0.3}};
  const double m1 = 40.0, m2 = 25.0;
  const testing::Storey s1 = testing::AddStorey(d, s, cols1, 3, 0, m1, 100.0, true);
  testing::AddStorey(d, s, cols2, 3, 0, m2, 60.0, true, kH, s1.tops);
  const ReducedModel rm = assemble(d);
  ASSERT_EQ(rm.size(), 6);
  const ModalResult r = ModalAnalysis(rm, s);
  const double k1 = 2 * testing::swayY(cols1[0]), k2 = 2 * testing::swayY(cols2[0]);
  const double a = (k1 + k2) / m1 + k2 / m2, disc = std::sqrt(a * a - 4 * k1 * k2 / (m1 * m2));
  const double w1 = std::sqrt((a - disc) / 2), w2 = std::sqrt((a + disc) / 2);
  // The X modes are uncoupled from Y and torsion (symmetric plan): find them.
  const Vector ix = rm.influenceVector(Dof::kUx);
  std::vector<double> wx;
  for (int i = 0; i < 6; ++i)
    if (std::abs(r.participation(i, 0)) > 1e-6) wx.push_back(r.omega(i));
  ASSERT_EQ(wx.size(), 2u);
  EXPECT_NEAR(wx[0], w1, kRel * w1);
  EXPECT_NEAR(wx[1], w2, kRel * w2);
  // Mass normalisation and completeness of the effective masses.
  const Matrix M(rm.M);
  EXPECT_LT((r.shapes.transpose() * M * r.shapes - Matrix::Identity(6, 6)).norm(), 1e-12);
  EXPECT_NEAR(r.total_mass(0), m1 + m2, 1e-12 * (m1 + m2));
  EXPECT_NEAR(r.effective_mass.col(0).sum(), m1 + m2, 1e-11 * (m1 + m2));
  EXPECT_NEAR(r.effective_mass.col(1).sum(), m1 + m2, 1e-11 * (m1 + m2));
  EXPECT_NEAR(r.effective_mass.col(3).sum(), 160.0, 1e-11 * 160.0);  // polar inertia about the common centre
  EXPECT_EQ(r.total_mass(2), 0.0);                                   // no vertical mass retained
}

TEST(ModalAnalysis, RejectsSingularMassAndIndefiniteStiffness) {
  EXPECT_THROW((void)ModalAnalysis(Matrix::Identity(2, 2), Matrix::Zero(2, 2), Matrix()), NumericalError);
  Matrix K = Matrix::Identity(2, 2);
  K(1, 1) = -1;
  EXPECT_THROW((void)ModalAnalysis(K, Matrix::Identity(2, 2), Matrix()), NumericalError);
}

}  // namespace modal_analysis_test
}  // namespace abut
