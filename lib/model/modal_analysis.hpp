#pragma once
// Modal analysis: undamped free vibration of a reduced model,
//
//     (K + G) phi = omega^2 M phi,   Phi^T M Phi = I,   T_i = 2 pi / omega_i,
//
// solved as a dense generalized symmetric eigenproblem (Eigen
// GeneralizedSelfAdjointEigenSolver, Cholesky of M: M must be positive definite,
// i.e. every retained DOF carries mass; dense is fine for the sizes abut's
// condensed buildings have, a few DOFs per storey). Modes ascend in omega; each
// is signed so that its largest-magnitude component is positive.
// Participation factors and effective modal masses per ground direction d with
// influence vector iota_d (ReducedModel::influenceVector):
//     Gamma_id = phi_i^T M iota_d,   M_eff,id = Gamma_id^2,
//     sum_i M_eff,id = iota_d^T M iota_d  (the total mass in that direction).
// Directions in the columns: 0 = X, 1 = Y, 2 = Z, 3 = Rz (about each structure's
// centre; the "mass" is then the polar inertia [t m^2]).
// Reference: A. K. Chopra, Dynamics of Structures, 4th ed., ch. 10 and 13.
#include "lib/model/reduced_model.hpp"

namespace abut::inline model {

struct ModalOptions {
  bool include_geometric = true;  // use K + G when the model includes G
};

struct ModalResult {
  Vector omega;            // circular frequencies [rad/s], ascending
  Vector periods;          // [s]
  Vector frequencies;      // [Hz]
  Matrix shapes;           // n x modes, mass-normalised
  Matrix participation;    // modes x 4 (X, Y, Z, Rz)
  Matrix effective_mass;   // modes x 4
  Vector total_mass;       // 4: iota_d^T M iota_d
};

// Raw matrices; influence: n x k (columns are influence vectors; may be empty).
// Throws NumericalError if M is not positive definite or an eigenvalue omega^2
// is not positive (K indefinite: see lib/model/pdelta.hpp).
ModalResult ModalAnalysis(const Matrix& K, const Matrix& M, const Matrix& influence);

// One structure of a reduced model (its diagonal blocks).
ModalResult ModalAnalysis(const ReducedModel& model, StructureId structure, const ModalOptions& options = {});
// The whole reduced model (all structures together; modes of different
// structures are uncoupled).
ModalResult ModalAnalysis(const ReducedModel& model, const ModalOptions& options = {});

}  // namespace abut::model
