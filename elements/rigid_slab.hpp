#pragma once
// RigidSlab (rigid diaphragm): a floor that is rigid in its own (horizontal)
// plane and has no out-of-plane stiffness.
//
// The slab has a master point c = (xc, yc, zc) (normally its mass centre) with
// three retained DOFs (Ux, Uy, Rz). Every slave node s at (x, y, .) follows the
// in-plane rigid-body motion
//
//     ux_s = Ux - (y - yc) Rz,   uy_s = Uy + (x - xc) Rz,   rz_s = Rz          (1)
//
// i.e. (ux, uy, rz)_s = S_s (Ux, Uy, Rz) with S_s = [1 0 -(y-yc); 0 1 (x-xc); 0 0 1].
// uz, rx, ry of a 3D slave stay free (no slab bending stiffness). For 2D nodes
// (ux, uy, rz in the x-y plane) the same relation makes the slave nodes one rigid
// body. The constraint is enforced by the transformation method: the slaved
// DOFs are eliminated (lib/model/dof_map.hpp), never by penalty or multipliers.
//
// The slab carries an optional mass m [t] on Ux, Uy and a polar moment of inertia
// J [t m^2] about the master point on Rz, diag(m, m, J).
// The Domain creates the master node at c (lib/model/domain.hpp): for 3D slaves a
// 6-DOF node with uz, rx, ry fixed, for 2D slaves a 3-DOF node.
// Sign conventions: right-handed, Rz > 0 counter-clockwise seen from +Z.
#include <array>
#include <vector>

#include "lib/core/types.hpp"

namespace abut::elements {

class RigidSlab final {
 public:
  // master: the master node at `master_point`; slaves: distinct, not the master;
  // mass >= 0 [t]; polar_inertia >= 0 [t m^2] about the master point.
  RigidSlab(NodeId master, const Vec3& master_point, std::vector<NodeId> slaves, double mass, double polar_inertia);

  NodeId masterNode() const { return master_; }
  const Vec3& masterPoint() const { return master_point_; }
  const std::vector<NodeId>& slaves() const { return slaves_; }
  double mass() const { return mass_; }
  double polarInertia() const { return polar_inertia_; }

  // S of (1) for a point p: rows (ux, uy, rz) at p, columns (Ux, Uy, Rz).
  Mat3 constraintMatrix(const Vec3& p) const;
  // Local indices of the slaved DOFs (ux, uy, rz) in a node with `ndof` DOFs
  // (3: {0, 1, 2}; 6: {0, 1, 5}).
  static std::array<int, 3> slavedDofs(int ndof);

 private:
  NodeId master_;
  Vec3 master_point_;
  std::vector<NodeId> slaves_;
  double mass_;
  double polar_inertia_;
};

}  // namespace abut::elements
