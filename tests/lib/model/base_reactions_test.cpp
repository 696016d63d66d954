// Base reactions R_s: equilibrium with the applied loads, with and without
// P-Delta, for a two-storey eccentric building and a planar portal.
#include "lib/model/base_reactions.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace base_reactions_test {

using testing::ColumnAt;
using testing::kH;

// Both slabs' masters at the same plan point (3, 2) = the structure's centre.
Domain twoStoreys(double P) {
  Domain d;
  const StructureId a = d.AddStructure("A");
  const std::vector<ColumnAt> c = {{0, 0, Vec3::UnitX(), 0.6, 0.4}, {6, 0, Vec3::UnitY(), 0.6, 0.4},
                                   {6, 5, Vec3::UnitX(), 0.3, 0.3}, {0, 5, Vec3::UnitY(), 0.3, 0.3}};
  const testing::Storey s1 = testing::AddStorey(d, a, c, 3, 2, 40.0, 200.0, false);
  const testing::Storey s2 = testing::AddStorey(d, a, c, 3, 2, 30.0, 150.0, false, kH, s1.tops);
  // Beams at both floors restrain the rotations (a real frame, not a shear building).
  const materials::ElasticSection beam = materials::rectangularSection(0.3, 0.6, testing::kE, testing::kG);
  for (const auto* st : {&s1, &s2})
    for (std::size_t k = 0; k < 4; ++k) {
      const NodeId i = st->tops[k], j = st->tops[(k + 1) % 4];
      d.Emplace<elements::FrameElement>(
          i, j, beam, elements::FrameTransformation::defaultVy(d.node(i).coordinates, d.node(j).coordinates));
    }
  for (const ElementId& e : s1.columns) d.SetAxialForce(e, -2 * P);
  for (const ElementId& e : s2.columns) d.SetAxialForce(e, -P);
  return d;
}

TEST(BaseReactions, BaseShearAndTorqueBalanceTheFloorLoads) {
  for (const double P : {0.0, 400.0}) {
    const Domain d = twoStoreys(P);
    const ReducedModel rm = assemble(d);
    ASSERT_EQ(rm.size(), 6);
    const StructureId a(0);
    ASSERT_TRUE(rm.structure(a).centre.head<2>().isApprox(Eigen::Vector2d(3, 2)));
    // Generalized loads (Fx, Fy, Mz) at both masters, static response.
    Vector f(6);
    f << 10, -4, 7, 5, 3, -2;
    const Vector u = Matrix(rm.effectiveStiffness()).ldlt().solve(f);
    const Vector H = baseReactionMatrix(d, rm, a) * u;
    // Global equilibrium: the base forces (with the restoring-force sign) equal
    // the sum of the applied loads, P-Delta included (the string terms are
    // self-equilibrated pairs in each column). Round-off of the solve.
    EXPECT_NEAR(H(0), 15.0, 1e-9 * 15) << "P = " << P;
    EXPECT_NEAR(H(1), -1.0, 1e-9 * 15) << "P = " << P;
    EXPECT_NEAR(H(2), 5.0, 1e-9 * 15 * 6) << "P = " << P;
  }
}

TEST(BaseReactions, PlanarPortalReactions) {
  // Portal with a horizontal load F at the left top; bases fixed.
  const double h = 3.0, L = 6.0, F = 12.0;
  const materials::ElasticSection sec = materials::rectangularSection(0.4, 0.3, testing::kE, testing::kG);
  Domain d;
  const StructureId s = d.AddStructure("portal");
  const NodeId b1 = d.AddNode(s, {0, 0, 0}, 3), b2 = d.AddNode(s, {L, 0, 0}, 3);
  const NodeId t1 = d.AddNode(s, {0, h, 0}, 3), t2 = d.AddNode(s, {L, h, 0}, 3);
  d.FixAll(b1);
  d.FixAll(b2);
  d.AddElement(elements::FrameElement::planar(b1, t1, sec));
  d.AddElement(elements::FrameElement::planar(b2, t2, sec));
  d.AddElement(elements::FrameElement::planar(t1, t2, sec));
  AssemblyOptions keep;
  keep.condense_massless = false;
  d.SetReferencePoint(s, {0, 0, 0});
  const ReducedModel rm = assemble(d, keep);
  Vector f = Vector::Zero(rm.size());
  f(rm.index(t1, Dof::kUx)) = F;
  const Vector u = Matrix(rm.K).ldlt().solve(f);
  const Vector H = baseReactionMatrix(d, rm, s) * u;
  EXPECT_NEAR(H(0), F, 1e-10 * F);
  EXPECT_NEAR(H(1), 0.0, 1e-10 * F);  // vertical reactions cancel
  // Moment about the origin in the frame's plane: the load F at height h gives
  // -F h (clockwise about +z), balanced by the reactions.
  EXPECT_NEAR(H(2), -F * h, 1e-10 * F * h);
  const Vector r1 = nodeReactionMatrix(d, rm, b1) * u, r2 = nodeReactionMatrix(d, rm, b2) * u;
  EXPECT_NEAR(r1(1) + r2(1), 0.0, 1e-10 * F);
  EXPECT_LT(r1(0), 0.0);  // the supports push back against the load
}

}  // namespace base_reactions_test
}  // namespace abut
