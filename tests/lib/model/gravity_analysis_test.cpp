// Gravity analysis: axial forces from nodal loads, and the G they produce.
#include "lib/model/gravity_analysis.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace gravity_analysis_test {

using testing::ColumnAt;
using testing::kH;

TEST(GravityAnalysis, ColumnAxialForcesAndTheirGeometricStiffness) {
  Domain d;
  const StructureId s = d.AddStructure("S");
  const std::vector<ColumnAt> cols = {{0, 0, Vec3::UnitX(), 0.3, 0.3},
                                      {5, 0, Vec3::UnitX(), 0.3, 0.3},
                                      {5, 4, Vec3::UnitX(), 0.3, 0.3},
                                      {0, 4, Vec3::UnitX(), 0.3, 0.3}};
  const testing::Storey st = testing::AddStorey(d, s, cols, 2.5, 2, 10.0, 40.0, false);
  const materials::ElasticSection beam = materials::rectangularSection(0.3, 0.6, testing::kE, testing::kG);
  std::vector<ElementId> beams;
  for (std::size_t k = 0; k < 4; ++k) {
    const NodeId i = st.tops[k], j = st.tops[(k + 1) % 4];
    beams.push_back(d.Emplace<elements::FrameElement>(
        i, j, beam, elements::FrameTransformation::defaultVy(d.node(i).coordinates, d.node(j).coordinates)));
  }
  // Unequal loads: the beams redistribute them, but the column forces must
  // add up to the total load (vertical equilibrium) and be compressive.
  const double loads[4] = {100, 150, 200, 250};
  std::vector<NodalLoad> g;
  for (int k = 0; k < 4; ++k) g.push_back({st.tops[static_cast<std::size_t>(k)], Dof::kUz, -loads[k]});
  const GravityResult r = RunGravityAnalysis(d, g);
  double sum = 0;
  for (const ElementId& e : st.columns) {
    EXPECT_LT(d.axialForce(e), 0.0);
    sum += d.axialForce(e);
    EXPECT_EQ(r.axial_forces[static_cast<std::size_t>(e.value)], d.axialForce(e));
  }
  EXPECT_NEAR(sum, -700.0, 1e-9 * 700);
  for (const ElementId& e : beams) EXPECT_NEAR(d.axialForce(e), 0.0, 1e-9 * 700);  // slab takes no in-plane force
  // String G at the master: -sum P / h on Ux and Uy.
  const Matrix G(assemble(d).G);
  EXPECT_NEAR(G(0, 0), -700.0 / kH, 1e-9 * 700 / kH);
  EXPECT_NEAR(G(1, 1), -700.0 / kH, 1e-9 * 700 / kH);
}

TEST(GravityAnalysis, EqualLoadsGiveExactColumnForces) {
  // Equal loads on a doubly symmetric storey: equal shortening, no beam
  // bending, N = -load in every column (to round-off).
  Domain d;
  const StructureId s = d.AddStructure("S");
  const std::vector<ColumnAt> cols = {{0, 0, Vec3::UnitX(), 0.3, 0.3}, {5, 0, Vec3::UnitX(), 0.3, 0.3},
                                      {5, 4, Vec3::UnitX(), 0.3, 0.3}, {0, 4, Vec3::UnitX(), 0.3, 0.3}};
  const testing::Storey st = testing::AddStorey(d, s, cols, 2.5, 2, 10.0, 40.0, true);
  std::vector<NodalLoad> g;
  for (const NodeId& t : st.tops) g.push_back({t, Dof::kUz, -180.0});
  (void)RunGravityAnalysis(d, g);
  for (const ElementId& e : st.columns) EXPECT_NEAR(d.axialForce(e), -180.0, 1e-9 * 180);
}

TEST(GravityAnalysis, RejectsBadLoadsAndMechanisms) {
  Domain d;
  const StructureId s = d.AddStructure("S");
  const testing::Storey st = testing::AddStorey(d, s, {{0, 0, Vec3::UnitX(), 0.3, 0.3}}, 0, 0, 1, 1, false);
  EXPECT_THROW((void)RunGravityAnalysis(d, {{st.tops[0], Dof::kUz, std::nan("")}}), InputError);
  (void)d.AddNode(s, {3, 3, 3});  // a free node without stiffness
  EXPECT_THROW((void)RunGravityAnalysis(d, {{st.tops[0], Dof::kUz, -1.0}}), LossOfDefinitenessError);
}

}  // namespace gravity_analysis_test
}  // namespace abut
