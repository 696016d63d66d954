// The bilinear impact law (materials/normal_law_bilinear_impact.hpp, Muthukumar and
// DesRoches 2006, OpenSees' ImpactMaterial): the hysteresis loop of one impact
// dissipates the energy dE its design equations assign.
//
// The design for (K_h, e, delta_m, a) makes the loop to delta_m a parallelogram of area
// dE whose loading branch stores K_eff delta_m^2 / 2 + dE / 2 (K1 to delta_y, then K2;
// the peak force is K_eff delta_m). An impact reaches delta_m exactly when
// m_r v0^2 / 2 equals that, so at v0 = sqrt((K_eff delta_m^2 + dE) / m_r) the energy lost
// must be dE and e = sqrt(1 - 2 dE / (m_r v0^2)).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <tuple>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/io/law_spec.hpp"
#include "lib/studies/two_mass_impact.hpp"
#include "materials/law_registry.hpp"
#include "materials/normal_law_bilinear_impact.hpp"

namespace abut {
namespace two_mass_impact_bilinear_test {

using materials::BilinearImpactLaw;

constexpr double kKh = 2.5e7;  // kN/m^1.5
constexpr double kM1 = 100.0, kM2 = 100.0;
constexpr double kDeltaM = 0.005;  // m

// The law driven quasi-statically 0 -> delta_m -> 0 in `steps` equal steps each way: the
// trapezoidal loop integral of p dd. The branch is piecewise linear, so the trapezoid is
// exact on every step that does not cross a kink; the kinks crossed (two per half) cost
// O(step^2) each.
double loopEnergy(BilinearImpactLaw law, int steps) {
  double w = 0.0, d = 0.0, p = 0.0;
  const auto go = [&](double to) {
    law.SetTrialPenetration(to);
    const double q = law.force(to);  // holonomic within the step: the committed branch
    w += 0.5 * (p + q) * (to - d);
    law.Commit();
    d = to;
    p = q;
  };
  for (int i = 1; i <= steps; ++i) go(kDeltaM * i / steps);
  for (int i = steps - 1; i >= 0; --i) go(kDeltaM * i / steps);
  return w;
}

TEST(BilinearImpactLaw, TheDesignedLoopDissipatesDeltaE) {
  for (double e : {0.3, 0.6, 0.9}) {
    const auto d = BilinearImpactLaw::design(kKh, e, kDeltaM);
    EXPECT_NEAR(d.delta_y, 0.1 * kDeltaM, 1e-18);
    // The parallelogram's area is dE exactly; the peak force K_eff delta_m.
    EXPECT_NEAR((d.k1 - d.k2) * d.delta_y * (kDeltaM - d.delta_y), d.dissipated, 1e-12 * d.dissipated);
    EXPECT_NEAR(d.k1 * d.delta_y + d.k2 * (kDeltaM - d.delta_y), d.k_eff * kDeltaM, 1e-9 * d.k_eff * kDeltaM);
    const BilinearImpactLaw law(d.k1, d.k2, d.delta_y);
    // 1000 steps each way: h = delta_m / 1000; the kink error is below (K1 - K2) h^2 per kink,
    // 4 (K1 - K2) h^2 in all, < 1e-5 dE here.
    EXPECT_NEAR(loopEnergy(law, 1000), d.dissipated, 1e-5 * d.dissipated) << e;
  }
}

TEST(BilinearImpactLaw, FollowsImpactMaterialsBranches) {
  const BilinearImpactLaw fresh(1e6, 2e5, 0.001);
  EXPECT_DOUBLE_EQ(fresh.force(0.0005), 500.0);                // K1
  EXPECT_DOUBLE_EQ(fresh.force(0.003), 1000.0 + 2e5 * 0.002);  // upper line
  BilinearImpactLaw law = fresh;
  law.SetTrialPenetration(0.003);
  law.Commit();  // d_a = 2 mm
  EXPECT_DOUBLE_EQ(law.offset(), 0.002);
  EXPECT_DOUBLE_EQ(law.force(0.0025), 1400.0 - 1e6 * 0.0005);  // unloading along K1
  EXPECT_DOUBLE_EQ(law.force(0.001), 2e5 * 0.001);             // lower line
  law.SetTrialPenetration(0.001);
  law.Commit();  // on the lower line
  EXPECT_DOUBLE_EQ(law.offset(), 0.001);
  law.SetTrialPenetration(-0.001);
  law.Commit();  // open: nothing changes
  EXPECT_DOUBLE_EQ(law.offset(), 0.001);
}

// One impact at the v0 that reaches delta_m: energy lost = dE. Newmark average acceleration
// conserves the energy of a linear branch exactly, and the branch changes (the loop's
// corners) fall at step ends (the law is holonomic within a step): the loop is integrated
// almost exactly at any step. Measured |energy lost - dE| / dE from dt = t_c,est / 50 down
// in halvings: 8.9e-7, 1.1e-6, 1.1e-6, 1.1e-6 (e = 0.4) and 2.4e-7, 1.3e-7, 1.1e-7, 1.0e-7
// (e = 0.7): checked to 1e-5 at every step, and at RunImpact's converged step to
// 2 x (dEnergy/de) x estimated error + 1e-5 dE.
TEST(BilinearImpact, OneImpactDissipatesTheDesignedEnergy) {
  const double m_r = reducedMass(kM1, kM2);
  for (double e : {0.4, 0.7}) {
    const auto d = BilinearImpactLaw::design(kKh, e, kDeltaM);
    const BilinearImpactLaw law(d.k1, d.k2, d.delta_y);
    const double v0 = std::sqrt((d.k_eff * kDeltaM * kDeltaM + d.dissipated) / m_r);
    const double e_design = std::sqrt(1.0 - 2.0 * d.dissipated / (m_r * v0 * v0));
    std::vector<double> errors;
    double dt = contactTimeEstimate(law, kM1, kM2) / 50.0;
    for (int i = 0; i < 4; ++i, dt /= 2.0)
      errors.push_back(std::abs(MeasureImpact(law, kM1, kM2, v0, dt).energy_lost - d.dissipated));
    std::string line = fmt::format("bilinear e {}: |energy lost - dE| / dE", e);
    for (double x : errors) line += fmt::format(" {:.2e}", x / d.dissipated);
    fmt::print("{}\n", line);
    for (double x : errors) EXPECT_LT(x, 1e-5 * d.dissipated) << line;
    const ImpactResult r = RunImpact(law, kM1, kM2, v0);
    ASSERT_TRUE(r.converged);
    fmt::print("bilinear e {}: energy lost {:.6e} (dE {:.6e}), e {:.6f} (design {:.6f}), delta {:.6e} ({:.6e})\n", e,
               r.energy_lost, d.dissipated, r.restitution, e_design, r.max_penetration, kDeltaM);
    EXPECT_NEAR(r.energy_lost, d.dissipated,
                2.0 * m_r * r.restitution * v0 * v0 * r.estimated_error + 1e-5 * d.dissipated);
    EXPECT_NEAR(r.max_penetration, kDeltaM, 1e-3 * kDeltaM);
    EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
  }
}

TEST(BilinearImpactLaw, RejectsBadParametersNamingThem) {
  auto& reg = materials::NormalLawRegistry::instance();
  using nlohmann::json;
  const std::pair<json, std::string> bad[] = {
      {{{"k1", 1e6}, {"k2", 2e6}, {"delta_y", 0.001}}, "/law/k2"},  // K2 >= K1
      {{{"k1", -1.0}, {"k2", 0.0}, {"delta_y", 0.001}}, "/law/k1"},
      {{{"k1", 1e6}, {"k2", 1e5}, {"delta_y", 0.0}}, "/law/delta_y"},
      {{{"k_h", 1e7}, {"e", 0.0}, {"delta_m", 0.01}}, "/law/e"},
      {{{"k_h", 1e7}, {"e", 1.1}, {"delta_m", 0.01}}, "/law/e"},
      {{{"k_h", 1e7}, {"e", 0.5}, {"delta_m", -0.01}}, "/law/delta_m"},
      {{{"k_h", 1e7}, {"e", 0.5}, {"delta_m", 0.01}, {"a", 1.0}}, "/law/a"},
      {{{"k_h", 0.0}, {"e", 0.5}, {"delta_m", 0.01}}, "/law/k_h"},
      {{{"k1", 1e6}, {"k2", 1e5}, {"delta_y", 0.001}, {"e", 0.5}}, "/law/e"},  // both ways
      {{{"e", 0.5}}, "/law/k1"},                                               // neither
  };
  for (const auto& [params, field] : bad) {
    try {
      (void)io::createLaw(reg, "bilinear_impact", params, "scene.json", "/law/");
      ADD_FAILURE() << params.dump();
    } catch (const InputError& err) {
      EXPECT_EQ(err.field(), field) << params.dump() << ": " << err.what();
    }
  }
}

}  // namespace two_mass_impact_bilinear_test
}  // namespace abut
