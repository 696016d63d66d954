#pragma once
// Viscous damping of a reduced model, set per structure (no damping couples two
// structures).
//
// Rayleigh:  C = alpha M + beta K_t,  zeta(omega) = alpha / (2 omega) + beta omega / 2.
//   From two target ratios (omega_1, zeta_1), (omega_2, zeta_2), omega_1 != omega_2:
//     alpha = 2 omega_1 omega_2 (zeta_1 omega_2 - zeta_2 omega_1) / (omega_2^2 - omega_1^2)
//     beta  = 2 (zeta_2 omega_2 - zeta_1 omega_1) / (omega_2^2 - omega_1^2)
// Classical modal damping (ratio zeta_i per mode, e.g. 5 % in all):
//     C = M Phi diag(2 zeta_i omega_i) Phi^T M,   Phi mass-normalised (Phi^T M Phi = I),
//   so Phi^T C Phi = diag(2 zeta_i omega_i) exactly.
// K_t = K + G when the model includes the geometric stiffness (the modes of the
// P-Delta-softened structure), else K.
// Reference: A. K. Chopra, Dynamics of Structures, 4th ed., ch. 11.
// Units: C [kN s/m], alpha [1/s], beta [s], omega [rad/s].
#include <variant>
#include <vector>

#include "lib/model/reduced_model.hpp"

namespace abut::inline model {

struct RayleighDamping {
  double alpha = 0.0;  // mass-proportional [1/s], >= 0
  double beta = 0.0;   // stiffness-proportional [s], >= 0
  // Throws InputError unless omegas > 0 and distinct, zetas >= 0, and the
  // resulting alpha, beta >= 0.
  static RayleighDamping fromRatios(double omega1, double zeta1, double omega2, double zeta2);
  double ratioAt(double omega) const { return alpha / (2.0 * omega) + beta * omega / 2.0; }
};

struct ModalDamping {
  // One ratio for every mode, or one per mode (as many as the structure's DOFs);
  // each in [0, 1).
  std::vector<double> ratios = {0.05};
};

using DampingModel = std::variant<RayleighDamping, ModalDamping>;

// Dense damping matrices from raw K_t and M (same checks as above).
Matrix rayleighDampingMatrix(const Matrix& K, const Matrix& M, const RayleighDamping& rayleigh);
Matrix modalDampingMatrix(const Matrix& K, const Matrix& M, const ModalDamping& modal);

// Replaces structure s's diagonal block of model.C.
void SetDamping(ReducedModel& model, StructureId structure, const DampingModel& damping);
// The same damping for every structure (each from its own K_t and M).
void SetDamping(ReducedModel& model, const DampingModel& damping);

}  // namespace abut::model
