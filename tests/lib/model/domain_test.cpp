// Domain (model building and its checks) and DofMap (numbering, constraint
// transformation).
#include "lib/model/domain.hpp"

#include <gtest/gtest.h>

#include "elements/frame_element.hpp"
#include "elements/zero_length_spring.hpp"
#include "lib/core/errors.hpp"
#include "lib/model/dof_map.hpp"
#include "materials/elastic_section.hpp"

namespace abut {
namespace domain_test {

const materials::ElasticSection kSection = materials::rectangularSection(0.3, 0.3, 3e7, 1.25e7);

TEST(Domain, BuildsNodesElementsSlabsWithTypedIds) {
  Domain d;
  const StructureId a = d.AddStructure("A");
  const NodeId n0 = d.AddNode(a, {0, 0, 0});
  const NodeId n1 = d.AddNode(a, {0, 0, 4});
  d.FixAll(n0);
  const ElementId e = d.Emplace<elements::FrameElement>(n0, n1, kSection, Vec3::UnitX());
  const SlabId s = d.AddRigidSlab(a, {1, 2, 4}, {n1}, 10.0, 20.0);
  EXPECT_EQ(n0.value, 0);
  EXPECT_EQ(e.value, 0);
  EXPECT_EQ(d.numNodes(), 3);  // the slab's master node
  const Node& master = d.node(d.slab(s).masterNode());
  EXPECT_TRUE(master.coordinates.isApprox(Vec3(1, 2, 4)));
  EXPECT_TRUE(master.isFixed(2) && master.isFixed(3) && master.isFixed(4));
  EXPECT_FALSE(master.isFixed(0) || master.isFixed(1) || master.isFixed(5));
  EXPECT_EQ(d.slabOf(n1), s);
  EXPECT_FALSE(d.slabOf(n0).has_value());
  EXPECT_EQ(d.elementsAt(n1).size(), 1u);
  EXPECT_EQ(d.findStructure("A"), a);
  d.SetAxialForce(e, -100.0);
  EXPECT_EQ(d.axialForce(e), -100.0);
}

TEST(Domain, RejectsInconsistentModels) {
  Domain d;
  const StructureId a = d.AddStructure("A");
  const StructureId b = d.AddStructure("B");
  EXPECT_THROW(d.AddStructure("A"), InputError);
  EXPECT_THROW(d.AddNode(StructureId(7), {0, 0, 0}), InputError);
  EXPECT_THROW(d.AddNode(a, {0, 0, 0}, 4), InputError);
  const NodeId a0 = d.AddNode(a, {0, 0, 0}), a1 = d.AddNode(a, {0, 0, 4});
  const NodeId b0 = d.AddNode(b, {1, 0, 4});
  const NodeId p0 = d.AddNode(a, {5, 0, 0}, 3);
  // An element may not join two structures.
  try {
    d.Emplace<elements::FrameElement>(a1, b0, kSection, Vec3::UnitZ());
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("structures 'A' and 'B'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(d.Emplace<elements::FrameElement>(a0, p0, kSection, Vec3::UnitX()), InputError);  // 6 vs 3 DOFs
  EXPECT_THROW(d.Fix(p0, {Dof::kUz}), InputError);                                             // 2D node has no uz
  EXPECT_THROW(d.SetNodalMass(a0, Vector::Ones(3)), InputError);
  EXPECT_THROW(d.AddRigidSlab(a, {0, 0, 4}, {a1, b0}, 1, 1), InputError);  // other structure
  d.FixAll(a0);
  EXPECT_THROW(d.AddRigidSlab(a, {0, 0, 0}, {a0}, 1, 1), InputError);  // fixed in ux
  const int nodes_before = d.numNodes();
  EXPECT_THROW(d.AddRigidSlab(a, {0, 0, 4}, {a1}, -1, 1), InputError);
  EXPECT_EQ(d.numNodes(), nodes_before);  // a rejected slab leaves no master node behind
  d.AddRigidSlab(a, {0, 0, 4}, {a1}, 1, 1);
  EXPECT_THROW(d.AddRigidSlab(a, {0, 0, 4}, {a1}, 1, 1), InputError);  // already on a slab
  EXPECT_THROW(d.Fix(a1, {Dof::kUx}), InputError);                     // slaved DOF
  EXPECT_THROW(d.findStructure("C"), InputError);
}

TEST(DofMap, NumbersByStructureAndEliminatesFixedAndSlaved) {
  Domain d;
  const StructureId a = d.AddStructure("A");
  const StructureId b = d.AddStructure("B");
  const NodeId b0 = d.AddNode(b, {10, 0, 0});  // B's node comes first by id
  const NodeId a0 = d.AddNode(a, {0, 0, 0});
  const NodeId a1 = d.AddNode(a, {2, 3, 4});
  d.FixAll(a0);
  d.Fix(b0, {Dof::kUz});
  const SlabId s = d.AddRigidSlab(a, {1, 1, 4}, {a1}, 1, 1);
  const DofMap m(d);
  EXPECT_EQ(m.numFull(), 4 * 6);
  // A: a1's uz, rx, ry + master ux, uy, rz = 6; B: 5 free.
  EXPECT_EQ(m.freeRange(a).offset, 0);
  EXPECT_EQ(m.freeRange(a).count, 6);
  EXPECT_EQ(m.freeRange(b).offset, 6);
  EXPECT_EQ(m.freeRange(b).count, 5);
  EXPECT_EQ(m.status(m.fullIndex(a0, Dof::kRy)), DofStatus::kFixed);
  EXPECT_EQ(m.status(m.fullIndex(a1, Dof::kUx)), DofStatus::kSlaved);
  EXPECT_EQ(m.status(m.fullIndex(a1, Dof::kUz)), DofStatus::kFree);
  for (const DofLabel& l : m.freeLabels()) EXPECT_EQ(l.structure, d.node(l.node).structure);
  // T_c reproduces the rigid-slab relation at a1 = (2, 3): offsets (1, 2) from the master.
  const NodeId master = d.slab(s).masterNode();
  const Matrix T(m.constraint());
  const int Ux = m.freeIndex(m.fullIndex(master, Dof::kUx)), Rz = m.freeIndex(m.fullIndex(master, Dof::kRz));
  EXPECT_EQ(T(m.fullIndex(a1, Dof::kUx), Ux), 1.0);
  EXPECT_EQ(T(m.fullIndex(a1, Dof::kUx), Rz), -2.0);
  EXPECT_EQ(T(m.fullIndex(a1, Dof::kUy), Rz), 1.0);
  EXPECT_EQ(T(m.fullIndex(a1, Dof::kRz), Rz), 1.0);
  EXPECT_EQ(T.row(m.fullIndex(a0, Dof::kUx)).norm(), 0.0);
}

}  // namespace domain_test
}  // namespace abut
