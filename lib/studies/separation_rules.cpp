#include "lib/studies/separation_rules.hpp"

#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::inline studies {

namespace {

constexpr const char* kSource = "<api>";

void CheckPeak(const char* field, double u) {
  if (!std::isfinite(u) || u < 0.0) throw InputError(kSource, field, fmt::format("{}", u), "a finite peak displacement >= 0");
}

}  // namespace

double modalCorrelation(double T_i, double zeta_i, double T_j, double zeta_j) {
  if (!std::isfinite(T_i) || T_i <= 0.0) throw InputError(kSource, "T_i", fmt::format("{}", T_i), "a period > 0 [s]");
  if (!std::isfinite(T_j) || T_j <= 0.0) throw InputError(kSource, "T_j", fmt::format("{}", T_j), "a period > 0 [s]");
  for (auto [field, z] : {std::pair{"zeta_i", zeta_i}, std::pair{"zeta_j", zeta_j}})
    if (!(z >= 0.0 && z < 1.0)) throw InputError(kSource, field, fmt::format("{}", z), "a damping ratio in [0, 1)");
  const double r = T_i / T_j;  // omega_j / omega_i
  const double num = 8.0 * std::sqrt(zeta_i * zeta_j) * (zeta_i + r * zeta_j) * r * std::sqrt(r);
  const double one_minus = 1.0 - r * r;
  const double den = one_minus * one_minus + 4.0 * zeta_i * zeta_j * r * (1.0 + r * r) +
                     4.0 * (zeta_i * zeta_i + zeta_j * zeta_j) * r * r;
  // Undamped and equal periods: 0/0; the limit of equal ratios zeta -> 0 is 1
  // (two identical oscillators move in phase). Undamped with r != 1: num = 0, rho = 0.
  if (den == 0.0) return 1.0;
  // Round-off may lift rho a few ulps above 1 at r = 1 with equal damping.
  return std::min(1.0, num / den);
}

double separationAbs(double u_a, double u_b) {
  CheckPeak("u_a", u_a);
  CheckPeak("u_b", u_b);
  return u_a + u_b;
}

double separationSrss(double u_a, double u_b) {
  CheckPeak("u_a", u_a);
  CheckPeak("u_b", u_b);
  return std::hypot(u_a, u_b);
}

double separationDdc(double u_a, double u_b, double rho) {
  CheckPeak("u_a", u_a);
  CheckPeak("u_b", u_b);
  if (!(rho >= -1.0 && rho <= 1.0)) throw InputError(kSource, "rho", fmt::format("{}", rho), "a correlation in [-1, 1]");
  // u_a^2 + u_b^2 - 2 rho u_a u_b = (u_a - u_b)^2 + 2 (1 - rho) u_a u_b >= 0: this
  // form cannot go negative by cancellation when rho = 1 and u_a = u_b.
  const double d = u_a - u_b;
  return std::sqrt(d * d + 2.0 * (1.0 - rho) * u_a * u_b);
}

SeparationRules requiredSeparation(const SeparationInput& in) {
  SeparationRules r;
  r.rho = modalCorrelation(in.T_a, in.zeta_a, in.T_b, in.zeta_b);
  r.abs = separationAbs(in.u_a, in.u_b);
  r.srss = separationSrss(in.u_a, in.u_b);
  r.ddc = separationDdc(in.u_a, in.u_b, r.rho);
  return r;
}

}  // namespace abut::studies
