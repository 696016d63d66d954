// Damping: modal damping is exact per mode, Rayleigh hits its two targets, no
// damping couples two structures.
#include "lib/model/damping.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "lib/model/modal_analysis.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace damping_test {

using testing::ColumnAt;
using testing::kH;

// Two structures: a two-storey eccentric building and a one-storey one.
Domain twoStructures() {
  Domain d;
  const StructureId a = d.AddStructure("A");
  const std::vector<ColumnAt> c1 = {{0, 0, Vec3::UnitX(), 0.6, 0.4}, {6, 0, Vec3::UnitY(), 0.6, 0.4},
                                    {6, 5, Vec3::UnitX(), 0.3, 0.3}};
  const testing::Storey s1 = testing::AddStorey(d, a, c1, 3, 2, 40.0, 200.0, true);
  testing::AddStorey(d, a, c1, 3, 2, 30.0, 150.0, true, kH, s1.tops);
  const StructureId b = d.AddStructure("B");
  testing::AddStorey(d, b, {{20, 0, Vec3::UnitX(), 0.3, 0.3}, {25, 0, Vec3::UnitY(), 0.3, 0.3}}, 22, 0, 10.0, 50.0,
                     false);
  return d;
}

TEST(Damping, ModalDampingIsExactInEveryMode) {
  const Domain d = twoStructures();
  ReducedModel rm = assemble(d);
  const StructureId a = d.findStructure("A");
  const std::vector<double> zeta = {0.02, 0.03, 0.05, 0.04, 0.06, 0.01};
  SetDamping(rm, a, ModalDamping{zeta});
  const ModalResult m = ModalAnalysis(rm, a);
  const Matrix modal_c = m.shapes.transpose() * rm.block(rm.C, a) * m.shapes;
  Vector expected(6);
  for (int i = 0; i < 6; ++i) expected(i) = 2 * zeta[static_cast<std::size_t>(i)] * m.omega(i);
  // Phi^T C Phi = Phi^T M Phi D Phi^T M Phi with Phi^T M Phi = I to round-off.
  EXPECT_LT((modal_c - Matrix(expected.asDiagonal())).norm(), 1e-12 * expected.norm());
  // B untouched, no coupling.
  const Matrix C(rm.C);
  const DofRange ra = rm.range(a), rb = rm.range(d.findStructure("B"));
  EXPECT_EQ(C.block(rb.offset, rb.offset, rb.count, rb.count).norm(), 0.0);
  EXPECT_EQ(C.block(ra.offset, rb.offset, ra.count, rb.count).norm(), 0.0);
}

TEST(Damping, ModalDampingUsesTheGeometricStiffness) {
  Domain d = twoStructures();
  const StructureId b = d.findStructure("B");
  for (int e = 0; e < d.numElements(); ++e)
    if (d.elementStructure(ElementId(e)) == b) d.SetAxialForce(ElementId(e), -300.0);
  ReducedModel rm = assemble(d);
  SetDamping(rm, ModalDamping{{0.05}});
  const ModalResult m = ModalAnalysis(rm, b);  // modes of K + G
  const Matrix modal_c = m.shapes.transpose() * rm.block(rm.C, b) * m.shapes;
  EXPECT_LT((modal_c - Matrix(Vector(0.1 * m.omega).asDiagonal())).norm(), 1e-12 * m.omega.norm());
}

TEST(Damping, RayleighHitsItsTwoTargetRatios) {
  const Domain d = twoStructures();
  ReducedModel rm = assemble(d);
  const StructureId a = d.findStructure("A");
  const ModalResult m = ModalAnalysis(rm, a);
  const RayleighDamping r = RayleighDamping::fromRatios(m.omega(0), 0.05, m.omega(4), 0.03);
  SetDamping(rm, a, r);
  const Matrix modal_c = m.shapes.transpose() * rm.block(rm.C, a) * m.shapes;
  // Rayleigh damping is classical: Phi^T C Phi is diagonal; zeta_i = c_ii / (2 omega_i).
  EXPECT_LT((modal_c - Matrix(modal_c.diagonal().asDiagonal())).norm(), 1e-12 * modal_c.norm());
  EXPECT_NEAR(modal_c(0, 0) / (2 * m.omega(0)), 0.05, 1e-13);
  EXPECT_NEAR(modal_c(4, 4) / (2 * m.omega(4)), 0.03, 1e-13);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(modal_c(i, i) / (2 * m.omega(i)), r.ratioAt(m.omega(i)), 1e-13);
}

TEST(Damping, RejectsBadInput) {
  EXPECT_THROW((void)RayleighDamping::fromRatios(10, 0.05, 10, 0.05), InputError);
  EXPECT_THROW((void)RayleighDamping::fromRatios(1, 0.5, 100, 0.001), InputError);  // alpha > 0, beta < 0
  const Domain d = twoStructures();
  ReducedModel rm = assemble(d);
  EXPECT_THROW(SetDamping(rm, d.findStructure("A"), ModalDamping{{0.05, 0.05}}), InputError);
  EXPECT_THROW(SetDamping(rm, d.findStructure("A"), ModalDamping{{1.5}}), InputError);
}

}  // namespace damping_test
}  // namespace abut
