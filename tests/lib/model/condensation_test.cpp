// Static condensation: the Schur complement, and the condensed storey of a 3D
// frame against the full (uncondensed) model.
#include "lib/model/condensation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace condensation_test {

using testing::kE;
using testing::kG;
using testing::kH;

TEST(staticCondensation, IsTheSchurComplement) {
  // A fixed SPD matrix (diagonally dominant, so the condition number is small).
  Matrix A(5, 5);
  A << 10, 1, 2, 0, 1,  //
      1, 8, 0, 3, 0,    //
      2, 0, 9, 1, 2,    //
      0, 3, 1, 7, 1,    //
      1, 0, 2, 1, 6;
  const SparseMatrix K = A.sparseView();
  const CondensationResult r = staticCondensation(K, {3, 1}, "S");
  EXPECT_EQ(r.retained, (std::vector<int>{1, 3}));
  const std::vector<int> ret = {1, 3}, con = {0, 2, 4};
  const Matrix schur = A(ret, ret) - A(ret, con) * A(con, con).inverse() * A(con, ret);
  // Round-off of a 3x3 solve with condition ~ 2: a few ulps of |A| ~ 10.
  EXPECT_LT((r.T.transpose() * A * r.T - schur).norm(), 1e-13 * A.norm());
  EXPECT_EQ(r.T(1, 0), 1.0);
  EXPECT_EQ(r.T(3, 1), 1.0);
  // Condensed rows are the static response: A_cc T_c + A_cr = 0.
  EXPECT_LT((A(con, Eigen::all) * r.T).norm(), 1e-13 * A.norm());
}

TEST(staticCondensation, NamesTheDofOfAMechanism) {
  Matrix A = Matrix::Identity(3, 3);
  A(2, 2) = 0.0;
  try {
    (void)staticCondensation(A.sparseView(), {0}, "B", {"a", "b", "node 7 uz"});
    FAIL() << "no throw";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("'B'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("node 7 uz"), std::string::npos) << e.what();
  }
}

// A one-storey 3D frame with flexible beams: 4 columns (one 40/60 each way, two
// 30/30) at the corners of a 6 x 4 plan, perimeter 30/50 beams, slab master off
// the plan centre so that every coupling term is non-zero.
Domain FrameStorey(SlabId* slab) {
  Domain d;
  const StructureId s = d.AddStructure("frame");
  const std::vector<testing::ColumnAt> cols = {{0, 0, Vec3::UnitX(), 0.6, 0.4},
                                               {6, 0, Vec3::UnitY(), 0.6, 0.4},
                                               {6, 4, Vec3::UnitX(), 0.3, 0.3},
                                               {0, 4, Vec3::UnitX(), 0.3, 0.3}};
  const testing::Storey st = testing::AddStorey(d, s, cols, 2.5, 1.5, 50.0, 300.0, false);
  const materials::ElasticSection beam = materials::rectangularSection(0.3, 0.5, kE, kG);
  for (std::size_t k = 0; k < 4; ++k) {
    const NodeId i = st.tops[k], j = st.tops[(k + 1) % 4];
    d.Emplace<elements::FrameElement>(
        i, j, beam, elements::FrameTransformation::defaultVy(d.node(i).coordinates, d.node(j).coordinates));
  }
  *slab = st.slab;
  return d;
}

TEST(Condensation, CondensedStoreyEqualsFullModelResponse) {
  SlabId slab;
  const Domain d = FrameStorey(&slab);
  const ReducedModel rm = assemble(d);
  ASSERT_EQ(rm.size(), 3);
  const Matrix Kc(rm.K);

  // Full model: every free DOF kept (uz, rx, ry of the tops + the master).
  AssemblyOptions keep_all;
  keep_all.condense_massless = false;
  const ReducedModel full = assemble(d, keep_all);
  ASSERT_EQ(full.size(), 4 * 3 + 3);
  const NodeId master = d.slab(slab).masterNode();
  const int im[3] = {full.index(master, Dof::kUx), full.index(master, Dof::kUy), full.index(master, Dof::kRz)};
  // Unit generalized forces at the master, solved on the full model: the
  // master displacements are the flexibility F, and K_condensed = F^-1.
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(full.K);
  Matrix F(3, 3), U(full.size(), 3);
  for (int j = 0; j < 3; ++j) {
    U.col(j) = ldlt.solve(Vector(Vector::Unit(full.size(), im[j])));
    for (int i = 0; i < 3; ++i) F(i, j) = U(im[i], j);
  }
  // Condition of K_full ~ EA/(EI/h^2) ~ 1e3..1e4: relative error ~ 1e-12.
  EXPECT_LT((Kc * F - Matrix::Identity(3, 3)).norm(), 1e-10);
  // The condensed model's T reproduces every nodal displacement of the full model.
  for (int i = 0; i < d.numNodes(); ++i) {
    const Matrix a = rm.nodeRows(NodeId(i)) * F;
    const Matrix b = full.nodeRows(NodeId(i)) * U;
    EXPECT_LT((a - b).norm(), 1e-10 * (b.norm() + 1e-30)) << "node " << i;
  }
}

TEST(Condensation, RetainKeepsAMasslessDof) {
  SlabId slab;
  const Domain d = FrameStorey(&slab);
  const NodeId top0 = d.slab(slab).slaves()[0];
  AssemblyOptions o;
  o.retain = {{top0, Dof::kUz}};
  const ReducedModel rm = assemble(d, o);
  EXPECT_EQ(rm.size(), 4);
  EXPECT_GE(rm.index(top0, Dof::kUz), 0);
  o.retain = {{top0, Dof::kUx}};  // slaved
  EXPECT_THROW((void)assemble(d, o), InputError);
}

TEST(Condensation, MechanismIsReportedWithStructureAndDof) {
  Domain d;
  const StructureId s = d.AddStructure("loose");
  testing::AddStorey(d, s, {{0, 0, Vec3::UnitX(), 0.3, 0.3}}, 0, 0, 1.0, 1.0, false);
  const NodeId dangling = d.AddNode(s, {9, 9, 4});  // no element, nothing fixed
  d.SetNodalMass(dangling, Vector::Zero(6));
  try {
    (void)assemble(d);
    FAIL() << "no throw";
  } catch (const LossOfDefinitenessError& e) {
    EXPECT_EQ(e.structure(), "loose");
    EXPECT_NE(std::string(e.what()).find(fmt::format("node {}", dangling.value)), std::string::npos) << e.what();
  }
  AssemblyOptions o;
  o.check_definiteness = false;
  EXPECT_THROW((void)assemble(d, o), NumericalError);  // from the condensation itself
}

}  // namespace condensation_test
}  // namespace abut
