#pragma once
// ReducedModel: the assembled matrices in the retained ("reduced") DOFs.
//
//     M u'' + C u' + (K + G) u = f,      u_full = T u                          (1)
//
// u: the reduced DOFs (after eliminating fixed and rigid-slab-slaved DOFs and,
// optionally, statically condensing massless DOFs); u_full: every DOF of every
// node (lib/model/dof_map.hpp numbering). T = T_c T_cond where T_c is the constraint
// transformation and T_cond = [I; -K_cc^{-1} K_cr] (rows of the condensed DOFs c
// express them through the retained r); K_cc is the condensed block of the
// matrix that was condensed: K + G when the geometric stiffness is included (so
// K + G is the exact Schur complement), K otherwise. Then
//     K = T^T K_full T,  G = T^T G_full T,  M = T^T M_full T (= M_rr: massless
//     DOFs have zero mass rows).
// Static condensation is exact for the dynamics as long as loads act only on
// retained DOFs or on DOFs slaved to them (e.g. contact forces on slab nodes).
//
// All matrices are Eigen sparse (column-major), n x n, symmetric; T is sparse,
// n_full x n (dense columns where DOFs were condensed, stored sparse).
// The reduced DOFs are grouped by structure (one contiguous DofRange each), and
// no matrix couples two structures. C is zero until lib/model/damping.hpp sets it.
// Units: kN, m, s, tonne (K [kN/m, kN, kNm/rad], M [t, t m^2]).
#include <limits>
#include <string>
#include <vector>

#include "lib/model/dof_map.hpp"

namespace abut::inline model {

struct ReducedStructure {
  StructureId id;
  std::string name;
  DofRange range;       // its reduced DOFs
  Vec3 centre;          // reference point for Mz / Rz: explicit, else mass centre, else node centroid
  double total_mass = 0.0;  // translational mass along X [t]
  // Smallest lambda > 0 with K + lambda G singular (gravity load factor at
  // buckling); +inf if G does not destabilise; NaN if not computed
  // (AssemblyOptions::compute_critical_load_factor).
  double critical_load_factor = std::numeric_limits<double>::quiet_NaN();
};

struct ReducedModel {
  SparseMatrix K;  // elastic stiffness
  SparseMatrix G;  // geometric stiffness of the gravity axial forces (zero if not included)
  SparseMatrix M;  // mass
  SparseMatrix C;  // damping (zero until set)
  SparseMatrix T;  // u_full = T u
  // T in row-major storage (set by assemble), so that the rows of one node are
  // read in O(their nonzeros) rather than by a scan of the whole T.
  SparseRowMatrix T_rows;
  std::vector<DofLabel> labels;           // one per reduced DOF
  std::vector<ReducedStructure> structures;
  bool includes_geometric = false;

  // Full-DOF layout (copied from the DofMap) and geometry, for the row maps.
  std::vector<int> node_offsets;
  std::vector<int> node_ndof;
  std::vector<Vec3> node_coordinates;
  std::vector<NodeId> slab_masters;  // by SlabId

  int size() const { return static_cast<int>(labels.size()); }
  const ReducedStructure& structure(StructureId s) const;
  DofRange range(StructureId s) const { return structure(s).range; }
  // K + G if the geometric stiffness is included, else K.
  SparseMatrix effectiveStiffness() const { return includes_geometric ? SparseMatrix(K + G) : K; }
  // Dense diagonal block of a reduced matrix for one structure (O(the block), the
  // rest of `a` is never densified).
  Matrix block(const SparseMatrix& a, StructureId s) const;

  // Reduced index of a retained DOF, -1 if that DOF is not retained.
  int index(NodeId node, Dof dof) const;
  // Rows of T for a node: ndof x n, u_node = nodeRows(node) u (the node's DOFs in
  // its local order). Works for any node: free, slaved, condensed or fixed.
  // The sparse form costs O(its nonzeros) (T_rows); the dense one O(ndof x n).
  SparseRowMatrix nodeRowsSparse(NodeId node) const;
  Matrix nodeRows(NodeId node) const { return Matrix(nodeRowsSparse(node)); }
  // Rows (ux, uy, rz) at any point p of a rigid slab (3 x n), by (1) of
  // elements/rigid_slab.hpp from the slab's master node.
  SparseRowMatrix slabPointRowsSparse(SlabId slab, const Vec3& p) const;
  Matrix slabPointRows(SlabId slab, const Vec3& p) const { return Matrix(slabPointRowsSparse(slab, p)); }
  Vector nodeDisplacement(NodeId node, const Vector& u) const;

  // Ground-motion influence vector: the reduced displacements of a unit rigid
  // ground motion: kUx, kUy, kUz translations (1 on that DOF everywhere), kRz a
  // unit rotation about the vertical axis through each structure's centre
  // (ux = -(y - yc), uy = x - xc, rz = 1). Exact for retained DOFs.
  Vector influenceVector(Dof direction) const { return influenceVector(direction, DofRange{0, size()}); }
  // Its entries on the DOFs `rows` only (O(rows.count)).
  Vector influenceVector(Dof direction, DofRange rows) const;

 private:
  void CheckNode(NodeId node) const;
};

}  // namespace abut::model
