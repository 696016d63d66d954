#pragma once
// Elastic response spectra of a tabulated ground acceleration, exact for its
// piecewise-linear interpolation (lib/ground/ground_motion_tabulated_acceleration.hpp).
//
// The oscillator, relative to the ground (unit mass, period T, damping ratio zeta):
//
//     u'' + 2 zeta omega u' + omega^2 u = -a_g(t),   omega = 2 pi / T,  u(t_0) = u'(t_0) = 0,
//
// and over a step [t_i, t_i + h] on which a_g is linear from a_i to a_{i+1} its state
// x = (u, u') moves by the recursion of Nigam & Jennings (N. C. Nigam and P. C.
// Jennings, "Calculation of response spectra from strong-motion earthquake records",
// Bull. Seism. Soc. Am. 59(2), 909-922, 1969):
//
//     x_{i+1} = A(h) x_i + B(h) (a_i, a_{i+1}),
//
// with A = exp(h [[0, 1], [-omega^2, -2 zeta omega]]) and B its forced part,
//
//     u(tau) = e^{-zeta omega tau} (C cos(omega_d tau) + D sin(omega_d tau)) + P + Q tau,
//     Q = -s / omega^2,  P = -a_i / omega^2 + 2 zeta s / omega^3,  s = (a_{i+1} - a_i) / h,
//     C = u_i - P,       D = (u'_i + zeta omega C - Q) / omega_d,  omega_d = omega sqrt(1 - zeta^2),
//
// (sdofStep(): the eight coefficients a11..a22, b11..b22 of that paper). The
// recursion is exact: it reproduces the closed-form solution for any h, so the
// result does not depend on how finely the record is cut (tested to round-off).
// The coefficients are evaluated in long double, by the closed form above for
// omega h > 1 and by the Taylor series of exp(Z) and phi_k(Z) = sum Z^j/(j+k)! for
// omega h <= 1, where the closed form loses digits to cancellation (its terms are
// O(1/(omega^3 h)) for a result O(h^2)).
//
// The peak |u| is that of the continuous response, not of the samples: each record
// step is cut into substeps h <= T / kSubstepsPerPeriod, and wherever u' changes
// sign in a substep its zero is found (safeguarded Newton on the closed form) and
// u there taken. With `free_vibration` the oscillator's free vibration after the
// record's end (a_g = 0 from t_{N-1} on, as TabulatedAcceleration defines it) is
// followed for one damped period, which holds its largest later excursion.
//
//     Sd = max_t |u(t)| [m],  Sv = omega Sd [m/s] (pseudo-velocity),
//     Sa = omega^2 Sd [m/s^2] (pseudo-acceleration),  PGA = max_t |a_g(t)| = max_i |a_i|.
//
// Units: s, m, m/s^2 (the record's values times its scale).
#include <vector>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

namespace abut::inline ground {

// The recursion's coefficients over a step h: u_{i+1} = a11 u_i + a12 u'_i + b11 a_i + b12 a_{i+1},
// u'_{i+1} = a21 u_i + a22 u'_i + b21 a_i + b22 a_{i+1}. omega > 0, 0 <= zeta < 1, h >= 0.
struct SdofStep {
  double a11 = 1.0, a12 = 0.0, a21 = 0.0, a22 = 1.0;
  double b11 = 0.0, b12 = 0.0, b21 = 0.0, b22 = 0.0;
};
[[nodiscard]] SdofStep sdofStep(double omega, double zeta, double h);
// The same coefficients by the closed form alone (for tests of the series branch).
[[nodiscard]] SdofStep sdofStepClosedForm(double omega, double zeta, double h);

struct ResponseSpectrumOptions {
  bool free_vibration = true;  // also the free vibration after the record's end
};

// Substeps per oscillator period (see the file comment).
inline constexpr int kSubstepsPerPeriod = 20;

// The peak relative displacement Sd [m] of the oscillator (period > 0 [s], 0 <= damping < 1).
[[nodiscard]] double peakRelativeDisplacement(const TabulatedAcceleration& record, double period, double damping,
                                              const ResponseSpectrumOptions& options = {});
// Sa(T, zeta) = omega^2 Sd [m/s^2].
[[nodiscard]] double spectralAcceleration(const TabulatedAcceleration& record, double period, double damping,
                                          const ResponseSpectrumOptions& options = {});
// max |a_g| [m/s^2].
[[nodiscard]] double peakGroundAcceleration(const TabulatedAcceleration& record);

struct ResponseSpectrum {
  double damping = 0.05;
  std::vector<double> periods;  // [s]
  std::vector<double> Sd;       // [m]
  std::vector<double> Sv;       // [m/s]
  std::vector<double> Sa;       // [m/s^2]
  double pga = 0.0;             // [m/s^2]
};
[[nodiscard]] ResponseSpectrum responseSpectrum(const TabulatedAcceleration& record, double damping,
                                                const std::vector<double>& periods,
                                                const ResponseSpectrumOptions& options = {});

// The response at the record's sample times t_i, every record step cut into
// `substeps` equal parts (tests: the exactness of the recursion).
struct SdofHistory {
  std::vector<double> t, u, v;
};
[[nodiscard]] SdofHistory sdofHistory(const TabulatedAcceleration& record, double period, double damping,
                                      int substeps);

}  // namespace abut::ground
