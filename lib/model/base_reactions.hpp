#pragma once
// Support reactions and per-structure base forces as linear maps of the reduced
// displacements u (lib/model/reduced_model.hpp).
//
// Element end forces (elements/element.hpp): f_e = (K_e + G_e(N_e)) u_e with
// u_e = T_e u (T_e: the element's rows of T), so f_e = E_e u,
// E_e = (K_e + G_e) T_e. G_e is included iff the model includes the geometric
// stiffness (then with the Domain's axial forces N_e, which must be those the
// model was assembled with).
// The reaction at a node (force of the support on the structure, global axes) is,
// by nodal equilibrium with no nodal load at a support, the sum of the end forces
// of the elements at the node: r_node = sum_e f_e|node, kept only on the node's
// fixed DOFs (the other components vanish at equilibrium).
//
// Base forces of structure s about its reference point c (ReducedStructure::centre),
// with the sign of the restoring force ("sum of the column base shears", equal to
// (K + G) u of the condensed storey for a one-storey building):
//
//     Hx = -sum_n r_x,   Hy = -sum_n r_y,
//     Mz = -sum_n [ (x_n - x_c) r_y - (y_n - y_c) r_x + m_z ]
//
// over the structure's nodes with fixed DOFs (supports; a rigid-slab master has
// fixed uz, rx, ry but no elements and contributes nothing). For a 2D node
// (ux, uy, rz) the same formula uses its three DOFs.
// Units: kN, kNm.
#include <vector>

#include "lib/model/domain.hpp"
#include "lib/model/reduced_model.hpp"

namespace abut::inline model {

// numDofs(e) x n: global end forces of element e, f_e = E_e u.
Matrix elementEndForceMatrix(const Domain& domain, const ReducedModel& model, ElementId element);

// ndof x n: reaction at `node` (zero rows on its free DOFs).
Matrix nodeReactionMatrix(const Domain& domain, const ReducedModel& model, NodeId node);

// 3 x n: R_s with (Hx, Hy, Mz) = R_s u for structure s (columns outside the
// structure's DOF range are zero).
Matrix baseReactionMatrix(const Domain& domain, const ReducedModel& model, StructureId structure);

// The same maps, sparse: built in O(the nonzeros of the rows involved), never
// O(n) (the dense forms above convert these). For a row of many structures (a
// city block) the base rows of all structures then cost O(total DOFs), and a
// base force per step O(the structure's DOFs).
SparseRowMatrix elementEndForceRows(const Domain& domain, const ReducedModel& model, ElementId element);
SparseRowMatrix nodeReactionRows(const Domain& domain, const ReducedModel& model, NodeId node);
SparseRowMatrix baseReactionRows(const Domain& domain, const ReducedModel& model, StructureId structure);
// The base rows of every structure (by StructureId) in one pass over the nodes.
std::vector<SparseRowMatrix> baseReactionRows(const Domain& domain, const ReducedModel& model);

}  // namespace abut::model
