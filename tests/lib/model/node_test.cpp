// Node DOF conventions (lib/model/node.hpp): names, local indices of 3D and 2D nodes,
// and the fixity queries.
#include "lib/model/node.hpp"

#include <gtest/gtest.h>

namespace abut {
namespace node_test {

TEST(Node, DofNamesAndIndicesFollowTheConvention) {
  EXPECT_EQ(dofName(Dof::kUx), "ux");
  EXPECT_EQ(dofName(Dof::kRz), "rz");
  // 3D: ux uy uz rx ry rz.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(dofIndex(6, dofAt(6, i)), i);
    EXPECT_EQ(static_cast<int>(dofAt(6, i)), i);
  }
  // 2D frame in x-y: ux uy rz; no uz, rx, ry.
  EXPECT_EQ(dofAt(3, 0), Dof::kUx);
  EXPECT_EQ(dofAt(3, 1), Dof::kUy);
  EXPECT_EQ(dofAt(3, 2), Dof::kRz);
  EXPECT_EQ(dofIndex(3, Dof::kRz), 2);
  EXPECT_EQ(dofIndex(3, Dof::kUz), -1);
  EXPECT_EQ(dofIndex(3, Dof::kRx), -1);
  EXPECT_EQ(dofIndex(3, Dof::kRy), -1);
}

TEST(Node, FixityQueries) {
  Node n;
  n.ndof = 3;
  EXPECT_FALSE(n.hasFixedDof());
  n.fixed[5] = true;  // beyond ndof: not a DOF of this node
  EXPECT_FALSE(n.hasFixedDof());
  n.fixed[2] = true;
  EXPECT_TRUE(n.hasFixedDof());
  EXPECT_TRUE(n.isFixed(2));
  EXPECT_FALSE(n.isFixed(0));
}

}  // namespace node_test
}  // namespace abut
