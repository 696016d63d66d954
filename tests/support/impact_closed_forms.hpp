#pragma once
// Closed forms of the impact of two free masses through a linear spring k and dashpot
// c = 2 xi sqrt(k m_r) (omega = sqrt(k / m_r), xi < 1), for the impact tests:
//   classical (tension allowed, the contact ends when d returns to 0):
//       e = exp(-pi xi / sqrt(1 - xi^2)),   t_c = pi / omega_d
//   no tension (the contact ends when k d + c d' returns to 0; Schwager and Poeschel
//   2007, xi < 1/sqrt(2)): omega_d t_c = pi - atan(2 xi s / (1 - 2 xi^2)), s = sqrt(1 - xi^2),
//       e = exp(-xi omega t_c) |cos(omega_d t_c) - xi / s sin(omega_d t_c)|.
#include <cmath>
#include <numbers>

namespace abut::testing_support {

struct ImpactClosedForm {
  double e, t_c;
};

inline ImpactClosedForm kelvinVoigtClassical(double xi, double omega) {
  const double s = std::sqrt(1.0 - xi * xi);
  return {std::exp(-std::numbers::pi * xi / s), std::numbers::pi / (omega * s)};
}

inline ImpactClosedForm kelvinVoigtNoTension(double xi, double omega) {
  const double s = std::sqrt(1.0 - xi * xi);
  const double phi = std::numbers::pi - std::atan2(2.0 * xi * s, 1.0 - 2.0 * xi * xi);
  const double t = phi / (omega * s);
  return {std::exp(-xi * omega * t) * std::abs(std::cos(phi) - xi / s * std::sin(phi)), t};
}

}  // namespace abut::testing_support
