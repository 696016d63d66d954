// RigidSlab: the in-plane rigid-body constraint.
#include "elements/rigid_slab.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::elements {
namespace rigid_slab_test {

TEST(RigidSlab, ConstraintIsTheInPlaneRigidBodyMotion) {
  const RigidSlab slab(NodeId(9), Vec3(-7.5, 25.5, 4), {NodeId(0), NodeId(1)}, 305.5, 18616.7);
  const Vec3 p(0, 14.25, 4);  // the scene's pair 1, offsets (7.5, -11.25) from CM_A
  const Mat3 S = slab.constraintMatrix(p);
  const Vec3 U(1e-3, 2e-3, 1e-4);
  const Vec3 u = S * U;
  // ux = Ux - (y - yc) Rz, uy = Uy + (x - xc) Rz, rz = Rz (exact arithmetic on short decimals).
  EXPECT_DOUBLE_EQ(u(0), 1e-3 + 11.25 * 1e-4);
  EXPECT_DOUBLE_EQ(u(1), 2e-3 + 7.5 * 1e-4);
  EXPECT_DOUBLE_EQ(u(2), 1e-4);
  // A small rigid rotation moves p perpendicular to its offset from the centre.
  const Vec3 r = p - slab.masterPoint();
  EXPECT_NEAR((S * Vec3(0, 0, 1)).head<2>().dot(r.head<2>()), 0.0, 1e-12);
}

TEST(RigidSlab, SlavedDofIndices) {
  EXPECT_EQ(RigidSlab::slavedDofs(6), (std::array<int, 3>{0, 1, 5}));
  EXPECT_EQ(RigidSlab::slavedDofs(3), (std::array<int, 3>{0, 1, 2}));
  EXPECT_THROW((void)RigidSlab::slavedDofs(4), InputError);
}

TEST(RigidSlab, RejectsBadInput) {
  EXPECT_THROW(RigidSlab(NodeId(9), Vec3::Zero(), {}, 1, 1), InputError);
  EXPECT_THROW(RigidSlab(NodeId(9), Vec3::Zero(), {NodeId(1), NodeId(1)}, 1, 1), InputError);
  EXPECT_THROW(RigidSlab(NodeId(9), Vec3::Zero(), {NodeId(9)}, 1, 1), InputError);
  EXPECT_THROW(RigidSlab(NodeId(9), Vec3::Zero(), {NodeId(1)}, -1, 1), InputError);
  EXPECT_THROW(RigidSlab(NodeId(9), Vec3::Zero(), {NodeId(1)}, 1, -1), InputError);
}

}  // namespace rigid_slab_test
}  // namespace abut::elements
