#include "materials/normal_law_bilinear_impact.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

BilinearImpactLaw::BilinearImpactLaw(double k1, double k2, double delta_y, const std::string& source,
                                     const std::string& field_prefix)
    : k1_(k1), k2_(k2), delta_y_(delta_y) {
  if (!std::isfinite(k1) || k1 <= 0.0)
    throw InputError(source, field_prefix + "k1", fmt::format("{}", k1), "a finite initial stiffness K1 > 0 [kN/m]");
  if (!std::isfinite(k2) || k2 < 0.0 || k2 >= k1)
    throw InputError(source, field_prefix + "k2", fmt::format("{}", k2),
                     fmt::format("a secondary stiffness 0 <= K2 < K1 = {} [kN/m]", k1));
  if (!std::isfinite(delta_y) || delta_y <= 0.0)
    throw InputError(source, field_prefix + "delta_y", fmt::format("{}", delta_y),
                     "a finite yield penetration > 0 [m]");
  form_ = branch(0.0);
}

BilinearImpactLaw::Design BilinearImpactLaw::design(double k_h, double e, double delta_m, double a) {
  Design d{};
  d.k_eff = k_h * std::sqrt(delta_m);
  d.dissipated = k_h * std::pow(delta_m, 2.5) * (1.0 - e * e) / 5.0;
  d.delta_y = a * delta_m;
  d.k1 = d.k_eff + d.dissipated / (a * delta_m * delta_m);
  d.k2 = d.k_eff - d.dissipated / ((1.0 - a) * delta_m * delta_m);
  return d;
}

PiecewiseLinearForm BilinearImpactLaw::branch(double d_a) const {
  if (d_a > 0.0) return {{0.0, d_a, d_a + delta_y_}, {k2_, k1_ - k2_, k2_ - k1_}};
  return {{0.0, delta_y_}, {k1_, k2_ - k1_}};
}

void BilinearImpactLaw::DoSetTrialPenetration(double d) {
  // Open: nothing changes (see the header).
  trial_d_a_ = d > 0.0 ? std::min(std::max(d_a_, d - delta_y_), d) : d_a_;
}

void BilinearImpactLaw::DoCommit() {
  if (trial_d_a_ == d_a_) return;
  d_a_ = trial_d_a_;
  form_ = branch(d_a_);
}

}  // namespace abut::materials
