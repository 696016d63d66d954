#pragma once
// Code rules for the separation that keeps two adjacent buildings from pounding,
// from the peak displacements u_A, u_B (>= 0, along the line joining them, at the
// points that may touch) of each building computed ALONE (uncoupled):
//
//     ABS  (absolute sum)          S = u_A + u_B
//     SRSS (square root of the sum of squares)
//                                  S = sqrt(u_A^2 + u_B^2)
//     DDC  (double difference combination)
//                                  S = sqrt(u_A^2 + u_B^2 - 2 rho u_A u_B)
//
// ABS is the upper bound (both peaks at the same instant, in opposite
// directions). SRSS treats the two responses as uncorrelated; it is the rule of
// EN 1998-1 section 4.4.2.7(3) and UBC 1997 section 1633.2.11 for buildings on the
// same property. The DDC (Jeng, Kasai & Maison 1992; Penzien 1997) estimates the
// peak of the relative displacement u_A(t) - u_B(t) of two random responses with
// correlation coefficient rho: equal periods (rho = 1) give |u_A - u_B| (the two
// buildings move in phase), widely separated periods (rho -> 0) give SRSS.
//
// rho is the correlation coefficient of the responses of two linear oscillators
// with periods T_i, T_j and damping ratios zeta_i, zeta_j to the same white noise,
// as in the CQC modal combination (Der Kiureghian 1981):
//
//     rho = 8 sqrt(zeta_i zeta_j) (zeta_i + r zeta_j) r^(3/2)
//           / [ (1 - r^2)^2 + 4 zeta_i zeta_j r (1 + r^2) + 4 (zeta_i^2 + zeta_j^2) r^2 ],
//     r = omega_j / omega_i = T_i / T_j;
//
// symmetric in (i, j), rho = 1 for r = 1 and equal damping, rho in [0, 1]; for
// equal damping zeta: rho = 8 zeta^2 (1 + r) r^(3/2) / [(1 - r^2)^2 + 4 zeta^2 r (1 + r)^2].
//
// References:
//   A. Der Kiureghian, "A response spectrum method for random vibration analysis of
//     MDF systems", Earthquake Engng Struct. Dyn. 9 (1981) 419-435.
//   V. Jeng, K. Kasai, B. F. Maison, "A spectral difference method to estimate
//     building separations to avoid pounding", Earthquake Spectra 8 (1992) 201-223.
//   J. Penzien, "Evaluation of building separation distance required to prevent
//     pounding during strong earthquakes", Earthquake Engng Struct. Dyn. 26 (1997)
//     849-858.
// Units: displacements in any one unit (m in abut), periods [s], ratios [-].

namespace abut::inline studies {

// Der Kiureghian's rho; throws InputError unless T_i, T_j > 0 and the zetas are in
// [0, 1). Undamped (zeta_i = zeta_j = 0): rho = 0 for r != 1 and, at r = 1 where the
// formula is 0/0, 1 (the limit of equal ratios zeta -> 0).
[[nodiscard]] double modalCorrelation(double T_i, double zeta_i, double T_j, double zeta_j);

// The three rules; throw InputError for negative or non-finite peaks, or rho
// outside [-1, 1].
[[nodiscard]] double separationAbs(double u_a, double u_b);
[[nodiscard]] double separationSrss(double u_a, double u_b);
[[nodiscard]] double separationDdc(double u_a, double u_b, double rho);

struct SeparationInput {
  double u_a = 0.0, u_b = 0.0;        // peak |displacement| of each building alone [m]
  double T_a = 1.0, T_b = 1.0;        // dominant period of each building [s]
  double zeta_a = 0.05, zeta_b = 0.05;  // damping ratio of that mode
};

struct SeparationRules {
  double rho = 0.0;  // modal correlation of the two dominant periods
  double abs = 0.0, srss = 0.0, ddc = 0.0;  // required separations [m]
};

[[nodiscard]] SeparationRules requiredSeparation(const SeparationInput& input);

}  // namespace abut::studies
