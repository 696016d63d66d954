#pragma once
// Linear static gravity analysis: the axial forces N_e for the geometric
// stiffness.
//
//     K_free u_free = T_c^T F_full,   u_full = T_c u_free,   N_e = axialForce_e(u_e)
//
// on every free DOF (constraints eliminated, nothing condensed), K the elastic
// stiffness; F_full the given nodal loads (gravity: negative uz). A load on a
// slaved DOF goes to the slab's master by T_c^T. The resulting N_e (tension
// positive) replace the Domain's axial forces (Domain::SetAxialForce), so a
// following assemble() builds G from them. Sparse LDL^T (Eigen SimplicialLDLT);
// LossOfDefinitenessError (factor 0, naming the structure) if K is singular.
// Note: a rigid slab carries no vertical load (its master's uz is fixed): put the
// slab's weight on its nodes.
// Units: kN, m.
#include <vector>

#include "lib/model/domain.hpp"

namespace abut::inline model {

struct NodalLoad {
  NodeId node;
  Dof dof = Dof::kUz;
  double value = 0.0;  // [kN] or [kNm]
};

struct GravityResult {
  Vector displacements;              // u_full, DofMap numbering
  std::vector<double> axial_forces;  // N_e by ElementId [kN], tension positive
};

GravityResult RunGravityAnalysis(Domain& domain, const std::vector<NodalLoad>& loads);

}  // namespace abut::model
