#pragma once
// Assembly of a Domain into a ReducedModel (lib/model/reduced_model.hpp).
//
// Steps:
//  1. full matrices (every node DOF): K_full = sum_e K_e, G_full = sum_e G_e(N_e)
//     with the Domain's axial forces N_e, M_full = sum_e M_e + nodal masses +
//     slab masses diag(m, m, J) on the slab master's (ux, uy, rz);
//  2. constraints: K_free = T_c^T K_full T_c etc. (lib/model/dof_map.hpp: fixed DOFs
//     dropped, rigid-slab slaves expressed through their master);
//  3. per structure: if the geometric stiffness is included, K + G is checked
//     positive definite (sparse LDL^T); if not, LossOfDefinitenessError names the
//     structure and lambda_cr (lib/model/pdelta.hpp). The elastic K is checked too;
//  4. per structure: static condensation (lib/model/condensation.hpp) of the massless
//     DOFs (zero diagonal of M_free), except those in `retain`; the condensed
//     matrix is K + G when G is included (exact Schur complement of K + G);
//  5. K = T^T K_full T, G = T^T G_full T, M = T^T M_full T, symmetrized.
// Reference points: Structure::reference_point if set, else the mass centre
// (x, y from the rigid-body translations: x_c = iota_x^T M r_x / iota_x^T M iota_x),
// else the centroid of the structure's nodes.
#include <utility>
#include <vector>

#include "lib/model/domain.hpp"
#include "lib/model/reduced_model.hpp"

namespace abut::inline model {

struct AssemblyOptions {
  bool condense_massless = true;   // false: keep every free DOF
  bool include_geometric = true;   // assemble G from the Domain's axial forces
  bool check_definiteness = true;  // step 3 above
  // Compute lambda_cr per structure even when K + G is positive definite (a dense
  // generalized eigenproblem on the structure's free DOFs; off = costs nothing).
  bool compute_critical_load_factor = false;
  // Free DOFs to keep although massless (e.g. where external forces act).
  std::vector<std::pair<NodeId, Dof>> retain;
};

// The full (unconstrained) matrices, n_full x n_full, in DofMap numbering.
struct FullMatrices {
  SparseMatrix K, G, M;
};
FullMatrices assembleFull(const Domain& domain, const DofMap& dofs, bool include_geometric);

ReducedModel assemble(const Domain& domain, const AssemblyOptions& options);
inline ReducedModel assemble(const Domain& domain) { return assemble(domain, AssemblyOptions{}); }

}  // namespace abut::model
