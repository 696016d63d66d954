#pragma once
// Node: a point of a structure with 3 or 6 degrees of freedom.
//
// DOF conventions (global axes X east, Y north, Z up, right-handed; rotations
// right-handed about the axes):
//   ndof = 6 (3D):            ux, uy, uz, rx, ry, rz   (local indices 0..5)
//   ndof = 3 (2D frame, x-y): ux, uy, rz               (local indices 0..2)
// A node belongs to exactly one structure (StructureId). Each DOF is free, fixed
// (zero displacement relative to the ground) or slaved to a rigid slab
// (lib/model/dof_map.hpp). Nodal mass: one entry per DOF, [t] on translations,
// [t m^2] on rotations.
#include <array>
#include <string_view>

#include "lib/core/types.hpp"

namespace abut::inline model {

enum class Dof { kUx = 0, kUy = 1, kUz = 2, kRx = 3, kRy = 4, kRz = 5 };

// "ux", "uy", ... for messages and labels.
std::string_view dofName(Dof dof);
// Local index of `dof` in a node with `ndof` DOFs, -1 if the node has no such DOF
// (e.g. uz of a 2D node).
int dofIndex(int ndof, Dof dof);
// The DOF at local index i of a node with ndof DOFs (0 <= i < ndof).
Dof dofAt(int ndof, int i);

struct Node {
  NodeId id;
  StructureId structure;
  Vec3 coordinates = Vec3::Zero();  // [m]
  int ndof = 6;                     // 3 or 6
  std::array<bool, 6> fixed{};      // per local index (first ndof used)
  Vector mass;                      // ndof entries, >= 0

  bool isFixed(int local) const { return fixed[static_cast<std::size_t>(local)]; }
  bool hasFixedDof() const {
    for (int i = 0; i < ndof; ++i)
      if (fixed[static_cast<std::size_t>(i)]) return true;
    return false;
  }
};

}  // namespace abut::model
