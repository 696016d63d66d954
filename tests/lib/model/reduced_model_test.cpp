// ReducedModel (lib/model/reduced_model.hpp): the row maps of the reduced DOFs against
// T itself, the dense block against the matrix, the ground-motion influence
// vectors against rigid-body motion, and the lookups' errors. A two-storey
// building of four columns under rigid slabs, with the massless column-end
// rotations condensed (T then has dense columns) and without condensation.
#include "lib/model/reduced_model.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace reduced_model_test {

struct Building {
  Domain d;
  StructureId s;
  std::vector<testing::Storey> storeys;
  Building() {
    s = d.AddStructure("B");
    const std::vector<testing::ColumnAt> cols = {{0, 0, Vec3::UnitX(), 0.5, 0.4},
                                                 {6, 0, Vec3::UnitX(), 0.5, 0.4},
                                                 {6, 4, Vec3::UnitY(), 0.5, 0.4},
                                                 {0, 4, Vec3::UnitY(), 0.5, 0.4}};
    storeys.push_back(testing::AddStorey(d, s, cols, 3.0, 2.0, 20.0, 80.0, false));
    storeys.push_back(testing::AddStorey(d, s, cols, 3.0, 2.0, 15.0, 60.0, false, testing::kH, storeys[0].tops));
  }
};

TEST(ReducedModel, RowMapsAreTheRowsOfT) {
  for (const bool condense : {true, false}) {
    Building b;
    AssemblyOptions o;
    o.condense_massless = condense;
    const ReducedModel rm = assemble(b.d, o);
    const int n = rm.size();
    ASSERT_GT(n, 0);
    EXPECT_EQ(condense, n == 6);  // 3 slab DOFs per storey once the rotations are condensed
    const Matrix T(rm.T);
    EXPECT_EQ(Matrix(rm.T_rows), T);
    // Every node's rows, fixed bases included (zero rows), are its block of T.
    for (int node = 0; node < static_cast<int>(rm.node_offsets.size()); ++node) {
      const Matrix rows = rm.nodeRows(NodeId(node));
      const int off = rm.node_offsets[static_cast<std::size_t>(node)];
      ASSERT_EQ(rows.rows(), rm.node_ndof[static_cast<std::size_t>(node)]);
      EXPECT_EQ(rows, T.middleRows(off, rows.rows())) << "node " << node;
      EXPECT_EQ(Matrix(rm.nodeRowsSparse(NodeId(node))), rows);
    }
    // A point on a slab moves with the master by rigid kinematics (1) of rigid_slab.hpp.
    const Vector u = Vector::LinSpaced(n, -0.01, 0.02);
    const Vec3 p(1.5, 3.0, testing::kH);
    const Vector at = rm.slabPointRows(b.storeys[0].slab, p) * u;
    const Vector master = rm.nodeDisplacement(rm.slab_masters[static_cast<std::size_t>(b.storeys[0].slab.value)], u);
    const Vec3 c = rm.node_coordinates[static_cast<std::size_t>(
        rm.slab_masters[static_cast<std::size_t>(b.storeys[0].slab.value)].value)];
    EXPECT_NEAR(at[0], master[0] - (p.y() - c.y()) * master[5], 1e-15);
    EXPECT_NEAR(at[1], master[1] + (p.x() - c.x()) * master[5], 1e-15);
    EXPECT_NEAR(at[2], master[5], 1e-15);
    // The dense block of one structure is the whole matrix here (one structure).
    EXPECT_EQ(rm.block(rm.K, b.s), Matrix(rm.K));
    EXPECT_EQ(rm.range(b.s).count, n);
  }
}

// The influence vectors hold the retained DOFs of a unit rigid ground motion:
// translations 1 on their own DOF; a rotation about the vertical through the
// structure's centre ux = -(y - yc), uy = x - xc, rz = 1 at each slab master.
// (The condensed DOFs, rows of T, follow statically with the base fixed: they are
// not part of the influence vector's meaning.)
TEST(ReducedModel, InfluenceVectorsAreRigidGroundMotions) {
  Building b;
  const ReducedModel rm = assemble(b.d);
  const Vector ix = rm.influenceVector(Dof::kUx), iy = rm.influenceVector(Dof::kUy), rz = rm.influenceVector(Dof::kRz);
  const Vec3 centre = rm.structures.front().centre;
  int masters = 0;
  for (int i = 0; i < rm.size(); ++i) {
    const DofLabel& l = rm.labels[static_cast<std::size_t>(i)];
    const Vec3 x = rm.node_coordinates[static_cast<std::size_t>(l.node.value)];
    EXPECT_EQ(ix[i], l.dof == Dof::kUx ? 1.0 : 0.0) << i;
    EXPECT_EQ(iy[i], l.dof == Dof::kUy ? 1.0 : 0.0) << i;
    const double expected = l.dof == Dof::kUx   ? -(x.y() - centre.y())
                            : l.dof == Dof::kUy ? x.x() - centre.x()
                            : l.dof == Dof::kRz ? 1.0
                                                : 0.0;
    EXPECT_NEAR(rz[i], expected, 1e-15) << i;
    masters += l.dof == Dof::kRz;
  }
  EXPECT_EQ(masters, 2);  // one slab per storey
}

TEST(ReducedModel, LookupsOfUnknownThingsAreErrors) {
  Building b;
  const ReducedModel rm = assemble(b.d);
  EXPECT_THROW((void)rm.structure(StructureId(5)), InputError);
  EXPECT_EQ(rm.index(b.storeys[0].tops[0], Dof::kRx), -1);  // condensed
  EXPECT_EQ(rm.effectiveStiffness().nonZeros(), SparseMatrix(rm.K + rm.G).nonZeros());
}

}  // namespace reduced_model_test
}  // namespace abut
