// Scene (lib/scene/scene.hpp): the documented defaults, and the pair kinematics it
// defines, z_N = n . (u_a - u_b) and z_T,k = t_k . (u_a - u_b), as the rows the
// prepared scene builds from a node and from a rigid-slab point (DESIGN.md section 1).
#include "lib/scene/scene.hpp"

#include <gtest/gtest.h>

#include "lib/scene/scene_runner.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace scene_test {

TEST(Scene, Defaults) {
  const Scene s;
  EXPECT_TRUE(s.pdelta);
  EXPECT_TRUE(s.coupled);
  EXPECT_EQ(std::get<ModalDamping>(s.damping).ratios, std::vector<double>{0.05});
  EXPECT_EQ(s.analysis.integrator, "houbolt");
  EXPECT_EQ(s.analysis.lcp_solver, "lemke");
  const AttachPoint n = AttachPoint::atNode(NodeId(3)), p = AttachPoint::onSlab(SlabId(1), {1, 2, 3});
  EXPECT_EQ(n.node, NodeId(3));
  EXPECT_FALSE(n.slab.has_value());
  EXPECT_EQ(p.slab, SlabId(1));
  EXPECT_FALSE(p.node.has_value());
  EXPECT_EQ(p.point, Vec3(1, 2, 3));
}

TEST(Scene, PairRowsAreTheRelativeMotionAlongNormalAndTangents) {
  Scene scene;
  const StructureId a = scene.domain.AddStructure("A"), b = scene.domain.AddStructure("B");
  const std::vector<testing::ColumnAt> ca = {{0, 0, Vec3::UnitX(), 0.4, 0.4}, {4, 0, Vec3::UnitX(), 0.4, 0.4},
                                             {4, 5, Vec3::UnitX(), 0.4, 0.4}};
  const std::vector<testing::ColumnAt> cb = {{4.1, 0, Vec3::UnitX(), 0.5, 0.4}, {9, 0, Vec3::UnitX(), 0.5, 0.4},
                                             {4.1, 5, Vec3::UnitX(), 0.5, 0.4}};
  const auto sa = testing::AddStorey(scene.domain, a, ca, 2.0, 2.0, 30.0, 100.0, false);
  const auto sb = testing::AddStorey(scene.domain, b, cb, 6.5, 2.5, 40.0, 150.0, false);
  const auto add = [&](AttachPoint pa, AttachPoint pb, Vec3 n, Vec3 t) {
    PairSpec p;
    p.name = fmt::format("p{}", scene.interfaces.empty() ? 0 : scene.interfaces[0].pairs.size());
    p.a = pa, p.b = pb, p.normal = n, p.tangents = {t};
    p.normal_law = std::make_unique<materials::LinearElasticLaw>(1e5);
    materials::CoulombFriction::Options fo;
    fo.k_t = 1e5;
    p.tangential_law = std::make_unique<materials::CoulombFriction>(fo);
    if (scene.interfaces.empty()) scene.interfaces.push_back({"AB", {}});
    scene.interfaces[0].pairs.push_back(std::move(p));
  };
  const Vec3 point(4.05, 3.0, testing::kH);
  add(AttachPoint::onSlab(sa.slab, point), AttachPoint::onSlab(sb.slab, point), Vec3::UnitX(), Vec3::UnitY());
  const Vec3 n(0.6, 0.8, 0.0), t(-0.8, 0.6, 0.0);
  add(AttachPoint::atNode(sa.tops[1]), AttachPoint::atNode(sb.tops[0]), n, t);
  const PreparedScene prepared(scene);
  const ReducedModel& m = prepared.model();
  ASSERT_EQ(prepared.pairRows().size(), 2u);
  for (int trial = 0; trial < 3; ++trial) {
    const Vector u = Vector::Random(m.size()) * 0.01;
    // Slab points: the slabs' in-plane rigid motion at the point.
    const Vector ua = m.slabPointRows(sa.slab, point) * u, ub = m.slabPointRows(sb.slab, point) * u;
    const auto& r0 = prepared.pairRows()[0];
    EXPECT_NEAR(r0.bN.dot(u), ua[0] - ub[0], 1e-15);
    EXPECT_NEAR((Matrix(r0.bT).transpose() * u)[0], ua[1] - ub[1], 1e-15);
    // Nodes: their translations.
    const Vector na = m.nodeRows(sa.tops[1]) * u, nb = m.nodeRows(sb.tops[0]) * u;
    const Vec3 d = (na - nb).head<3>();
    const auto& r1 = prepared.pairRows()[1];
    EXPECT_NEAR(r1.bN.dot(u), n.dot(d), 1e-15);
    EXPECT_NEAR((Matrix(r1.bT).transpose() * u)[0], t.dot(d), 1e-15);
  }
}

}  // namespace scene_test
}  // namespace abut
