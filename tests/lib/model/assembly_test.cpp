// Assembly against closed forms: column and portal sway stiffness, rigid-slab
// storeys (torsional stiffness, eccentricity coupling).
#include "lib/model/assembly.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace assembly_test {

using testing::ColumnAt;
using testing::kE;
using testing::kG;
using testing::kH;

// Condensed stiffnesses are Schur complements of well-conditioned matrices
// (condition ~ EA h^2 / EI ~ 1e3): relative round-off well below 1e-12.
constexpr double kRel = 1e-12;

TEST(Assembly, FixedFixedColumnUnderRigidSlab) {
  Domain d;
  const StructureId s = d.AddStructure("S");
  const ColumnAt c{0, 0, Vec3::UnitX(), 0.6, 0.4};
  testing::AddStorey(d, s, {c}, 0, 0, 10.0, 5.0, true);
  const ReducedModel rm = assemble(d);
  ASSERT_EQ(rm.size(), 3);
  const Matrix K(rm.K);
  EXPECT_NEAR(K(0, 0), 12 * kE * 0.0072 / 64, kRel * K(0, 0));  // 12 E Iz / h^3, local y = X
  EXPECT_NEAR(K(1, 1), 12 * kE * 0.0032 / 64, kRel * K(1, 1));
  const double J = materials::rectangleTorsionConstant(0.6, 0.4);
  EXPECT_NEAR(K(2, 2), kG * J / kH, kRel * K(2, 2));  // GJ / h
}

TEST(Assembly, CantileverColumnUnderRigidSlab) {
  // No beams, top rotations free: the slab restrains only ux, uy, rz.
  Domain d;
  const StructureId s = d.AddStructure("S");
  const ColumnAt c{0, 0, Vec3::UnitY(), 0.6, 0.4};  // strong axis along Y
  testing::AddStorey(d, s, {c}, 0, 0, 10.0, 5.0, false);
  const ReducedModel rm = assemble(d);
  const Matrix K(rm.K);
  EXPECT_NEAR(K(0, 0), 3 * kE * 0.0032 / 64, kRel * K(0, 0));
  EXPECT_NEAR(K(1, 1), 3 * kE * 0.0072 / 64, kRel * K(1, 1));
  EXPECT_NEAR(K(0, 1), 0.0, kRel * K(0, 0));
}

TEST(Assembly, PlanarPortalFrameWithFlexibleBeam) {
  // Fixed-base portal, columns h (Ic), beam span L (Ib), in the x-y plane (y up).
  // Inextensible columns (top uy fixed) and equal sway Delta of both tops:
  //   k = (24 E Ic / h^3) (1 + 6 rho) / (4 + 6 rho),  rho = (Ib / L) / (Ic / h)
  // (Chopra, Dynamics of Structures, Example 1.1 in this notation).
  const double h = 3.0, L = 6.0;
  const materials::ElasticSection col = materials::rectangularSection(0.4, 0.3, kE, kG);  // Iz = 0.3*0.4^3/12
  for (const double beam_depth : {0.2, 0.5, 1.2}) {
    const materials::ElasticSection beam = materials::rectangularSection(beam_depth, 0.3, kE, kG);
    Domain d;
    const StructureId s = d.AddStructure("portal");
    const NodeId b1 = d.AddNode(s, {0, 0, 0}, 3), b2 = d.AddNode(s, {L, 0, 0}, 3);
    const NodeId t1 = d.AddNode(s, {0, h, 0}, 3), t2 = d.AddNode(s, {L, h, 0}, 3);
    d.FixAll(b1);
    d.FixAll(b2);
    d.Fix(t1, {Dof::kUy});
    d.Fix(t2, {Dof::kUy});
    d.AddElement(elements::FrameElement::planar(b1, t1, col));
    d.AddElement(elements::FrameElement::planar(b2, t2, col));
    d.AddElement(elements::FrameElement::planar(t1, t2, beam));
    d.SetNodalMass(t1, Vector::Unit(3, 0));
    d.SetNodalMass(t2, Vector::Unit(3, 0));
    const ReducedModel rm = assemble(d);
    ASSERT_EQ(rm.size(), 2);  // ux of both tops; rotations condensed
    const double rho = (beam.Iz / L) / (col.Iz / h);
    const double k = 24 * kE * col.Iz / (h * h * h) * (1 + 6 * rho) / (4 + 6 * rho);
    const Vector one = Vector::Ones(2);
    EXPECT_NEAR(one.dot(rm.K * one), k, kRel * k) << "beam depth " << beam_depth;
  }
}

TEST(Assembly, SymmetricStoreyTorsionalStiffnessIsSumKrSquared) {
  // Four 40/60 columns at (+-a, +-b), two oriented X and two Y, placed
  // symmetrically about the master point (xc, yc); rigid beams (rotations fixed).
  const double xc = 3.0, yc = -2.0, a = 5.0, b = 3.5;
  const std::vector<ColumnAt> cols = {{xc - a, yc - b, Vec3::UnitX(), 0.6, 0.4},
                                      {xc + a, yc - b, Vec3::UnitY(), 0.6, 0.4},
                                      {xc + a, yc + b, Vec3::UnitX(), 0.6, 0.4},
                                      {xc - a, yc + b, Vec3::UnitY(), 0.6, 0.4}};
  Domain d;
  const StructureId s = d.AddStructure("S");
  testing::AddStorey(d, s, cols, xc, yc, 1.0, 1.0, true);
  const Matrix K(assemble(d).K);
  double kx = 0, ky = 0, ktheta = 0;
  for (const ColumnAt& c : cols) {
    // vy = X: sway along X is along local y; vy = Y: along local y too for Y.
    const double kxi = c.vy.x() != 0 ? testing::swayY(c) : testing::swayZ(c);
    const double kyi = c.vy.x() != 0 ? testing::swayZ(c) : testing::swayY(c);
    kx += kxi;
    ky += kyi;
    // sum k_i r_i^2 plus the columns' own torsion G J / h.
    ktheta += kxi * (c.y - yc) * (c.y - yc) + kyi * (c.x - xc) * (c.x - xc) +
              kG * materials::rectangleTorsionConstant(0.6, 0.4) / kH;
  }
  EXPECT_NEAR(K(0, 0), kx, kRel * kx);
  EXPECT_NEAR(K(1, 1), ky, kRel * ky);
  EXPECT_NEAR(K(2, 2), ktheta, kRel * ktheta);
  EXPECT_NEAR(K(0, 1), 0.0, kRel * kx);
  EXPECT_NEAR(K(0, 2), 0.0, kRel * std::sqrt(kx * ktheta));
  EXPECT_NEAR(K(1, 2), 0.0, kRel * std::sqrt(ky * ktheta));
}

TEST(Assembly, EccentricStoreyCouplingIsEccentricityTimesStiffness) {
  // Stiff columns on the west line x = 0, weak ones on the east line x = 8:
  // the stiffness centre x_s = sum k_yi x_i / K_y is west of the master point,
  // and K_y,theta = K_y (x_s - xc) = K_y e_x; likewise K_x,theta = -K_x e_y.
  const double xc = 4.0, yc = 3.0;
  const std::vector<ColumnAt> cols = {{0, 0, Vec3::UnitY(), 0.6, 0.4},
                                      {0, 6, Vec3::UnitY(), 0.6, 0.4},
                                      {8, 0, Vec3::UnitX(), 0.6, 0.4},
                                      {8, 6, Vec3::UnitX(), 0.3, 0.3}};
  Domain d;
  const StructureId s = d.AddStructure("S");
  testing::AddStorey(d, s, cols, xc, yc, 1.0, 1.0, true);
  const Matrix K(assemble(d).K);
  double kx = 0, ky = 0, sx = 0, sy = 0;
  for (const ColumnAt& c : cols) {
    const double kxi = c.vy.x() != 0 ? testing::swayY(c) : testing::swayZ(c);
    const double kyi = c.vy.x() != 0 ? testing::swayZ(c) : testing::swayY(c);
    kx += kxi;
    ky += kyi;
    sx += kyi * c.x;
    sy += kxi * c.y;
  }
  const double ex = sx / ky - xc, ey = sy / kx - yc;
  ASSERT_GT(std::abs(ex), 1.0);
  EXPECT_NEAR(K(1, 2), ky * ex, kRel * ky * std::abs(ex));
  EXPECT_NEAR(K(0, 2), -kx * ey, kRel * kx * (std::abs(ey) + 1.0));
  EXPECT_NEAR(K(0, 1), 0.0, kRel * kx);
}

TEST(Assembly, MassOfNodesElementsAndSlabs) {
  Domain d;
  const StructureId s = d.AddStructure("S");
  const ColumnAt c{1, 2, Vec3::UnitX(), 0.3, 0.3};
  const testing::Storey st = testing::AddStorey(d, s, {c}, 1, 2, 10.0, 7.0, true);
  d.SetNodalMass(st.tops[0], (Vector(6) << 2, 2, 0, 0, 0, 0).finished());
  const ReducedModel rm = assemble(d);
  const Matrix M(rm.M);
  EXPECT_DOUBLE_EQ(M(0, 0), 12.0);
  EXPECT_DOUBLE_EQ(M(1, 1), 12.0);
  EXPECT_DOUBLE_EQ(M(2, 2), 7.0);  // the slave node is at the master point: no r^2 term
  EXPECT_DOUBLE_EQ(rm.structure(s).total_mass, 12.0);
  EXPECT_TRUE(rm.structure(s).centre.head<2>().isApprox(Eigen::Vector2d(1, 2)));
}

}  // namespace assembly_test
}  // namespace abut
