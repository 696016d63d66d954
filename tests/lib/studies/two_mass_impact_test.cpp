// The impact test of lib/studies/two_mass_impact.hpp against the closed forms of the
// standard impact laws (docs/impact-laws/linear.md, hertz.md and kelvin_voigt.md; the
// tables there are this file's output, printed by each test):
//   linear undamped:  e = 1, t_c = pi / omega, F = v0 sqrt(k m_r), delta = v0 / omega
//   Kelvin-Voigt:     without tension (the default) the dashpot never pulls, so the closed
//                     form is the force-based separation of Schwager & Poeschel (2007)
//                     (kelvinVoigtNoTension); "tension": true is tested against the classical
//                     form in two_mass_impact_kelvin_voigt_tension_test.cpp;
//                     the classical tension-allowed e = exp(-pi xi / sqrt(1 - xi^2)),
//                     t_c = pi / omega_d is shown to be a different model
//   Hertz undamped:   delta = (5 m_r v0^2 / (4 k))^(2/5), F = k delta^1.5,
//                     t_c = 2.9432 delta / v0, e = 1 (Goldsmith 1960)
//   every case:       energy lost = m_r (1 - e^2) v0^2 / 2, momentum conserved.
//
// Tolerances. RunImpact stops when two successive restitutions differ by less than
// 1e-4 relative; Newmark with located events is second order, so the finest run's own
// error is about a third of that difference (estimated_error): e is checked to
// 2 x estimated_error + 1e-9 (the 1e-9: the undamped cases, where the difference can
// vanish). The other outputs converge at the same order but are not part of the
// stopping test: contact time and peak force to 1e-4 relative, the peak taken over
// samples (its error ~ (omega dt)^2 / 8, ~ 1e-5 at the converged dt).
#include "lib/studies/two_mass_impact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "lib/core/errors.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/impact_closed_forms.hpp"

namespace abut {
namespace two_mass_impact_test {

using materials::HertzLaw;
using materials::KelvinVoigtLaw;
using materials::LinearElasticLaw;
using std::numbers::pi;

constexpr double kK = 1e6;  // kN/m
constexpr double kM1 = 100.0, kM2 = 100.0, kV0 = 1.0;

using testing_support::kelvinVoigtClassical;
using testing_support::kelvinVoigtNoTension;

// The checks every case passes: energy and momentum balance.
void ExpectBalances(const ImpactResult& r, double m1, double m2, double v0) {
  const double m_r = reducedMass(m1, m2);
  const double e = r.restitution;
  // The forces are equal and opposite, so momentum is kept up to round-off, which
  // accumulates with the number of steps (Newmark's velocities come from differences of
  // displacements): measured 5e-9 at ~1e3 steps, 1.1e-6 at ~3e5 (xi = 0.5). 1e-5 of
  // the momentum and of the initial kinetic energy.
  EXPECT_NEAR(r.energy_lost, 0.5 * m_r * (1.0 - e * e) * v0 * v0, 1e-5 * 0.5 * m1 * v0 * v0);
  EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
}

TEST(TwoMassImpact, LinearUndampedMatchesTheHalfCycleOfTheOscillator) {
  const LinearElasticLaw law(kK);
  const ImpactResult r = RunImpact(law, kM1, kM2, kV0);
  ASSERT_TRUE(r.converged);
  const double m_r = reducedMass(kM1, kM2), omega = std::sqrt(kK / m_r);
  fmt::print("linear: e {:.7f} (1)  t_c {:.7e} ({:.7e})  F {:.7e} ({:.7e})  delta {:.7e} ({:.7e})  dt {:.3e} err {:.1e}\n",
             r.restitution, r.contact_time, pi / omega, r.peak_force, kV0 * std::sqrt(kK * m_r), r.max_penetration,
             kV0 / omega, r.dt, r.estimated_error);
  EXPECT_NEAR(r.restitution, 1.0, 2.0 * r.estimated_error + 1e-9);
  EXPECT_NEAR(r.contact_time, pi / omega, 1e-4 * pi / omega);
  EXPECT_NEAR(r.peak_force, kV0 * std::sqrt(kK * m_r), 1e-4 * kV0 * std::sqrt(kK * m_r));
  EXPECT_NEAR(r.max_penetration, kV0 / omega, 1e-4 * kV0 / omega);
  ExpectBalances(r, kM1, kM2, kV0);
}

class KelvinVoigtImpact : public ::testing::TestWithParam<double> {};

TEST_P(KelvinVoigtImpact, RestitutionAndContactTimeAreTheNoTensionClosedForm) {
  const double xi = GetParam();
  const double m_r = reducedMass(kM1, kM2), omega = std::sqrt(kK / m_r);
  const KelvinVoigtLaw law(kK, 2.0 * xi * std::sqrt(kK * m_r));
  const ImpactResult r = RunImpact(law, kM1, kM2, kV0);
  ASSERT_TRUE(r.converged);
  const testing_support::ImpactClosedForm nt = kelvinVoigtNoTension(xi, omega), cl = kelvinVoigtClassical(xi, omega);
  fmt::print("kelvin_voigt xi {}: e {:.6f} (no tension {:.6f}, classical {:.6f})  t_c {:.6e} (no tension {:.6e}, "
             "classical {:.6e})  dt {:.3e} err {:.1e}\n",
             xi, r.restitution, nt.e, cl.e, r.contact_time, nt.t_c, cl.t_c, r.dt, r.estimated_error);
  EXPECT_NEAR(r.restitution, nt.e, 2.0 * r.estimated_error + 1e-9);
  EXPECT_NEAR(r.contact_time, nt.t_c, 1e-4 * nt.t_c);
  // The classical (tension-allowed) model is a different one: less restitution and a
  // longer contact (by 0.004 and 3 % at xi = 0.05, 0.135 and 50 % at xi = 0.5).
  EXPECT_GT(r.restitution - cl.e, 0.5 * (nt.e - cl.e));
  EXPECT_GT(cl.t_c - r.contact_time, 0.5 * (cl.t_c - nt.t_c));
  EXPECT_GT(nt.e - cl.e, 40.0 * r.estimated_error);
  ExpectBalances(r, kM1, kM2, kV0);

  // e depends on xi alone: not on v0, nor on the masses at equal reduced mass (and c).
  for (const auto& [m1, m2, v0] : {std::tuple{kM1, kM2, 0.1}, std::tuple{kM1, kM2, 7.0}, std::tuple{75.0, 150.0, kV0},
                                   std::tuple{1e4, 1e4 * 50.0 / (1e4 - 50.0), kV0}}) {
    const ImpactResult other = RunImpact(law, m1, m2, v0);
    ASSERT_TRUE(other.converged);
    EXPECT_NEAR(reducedMass(m1, m2), m_r, 1e-12 * m_r);
    EXPECT_NEAR(other.restitution, nt.e, 2.0 * other.estimated_error + 1e-9) << m1 << " " << m2 << " " << v0;
    EXPECT_NEAR(other.contact_time, nt.t_c, 1e-4 * nt.t_c) << m1 << " " << m2 << " " << v0;
    ExpectBalances(other, m1, m2, v0);
  }
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, KelvinVoigtImpact, ::testing::Values(0.05, 0.2, 0.5));

// The calibration from a target e gives the xi of the classical formula.
TEST(KelvinVoigtLaw, DampingFromRestitutionInvertsTheClassicalFormula) {
  for (double e : {0.3, 0.5, 0.65, 0.9, 0.999}) {
    const double xi = KelvinVoigtLaw::dampingRatioForRestitution(e);
    EXPECT_NEAR(kelvinVoigtClassical(xi, 1.0).e, e, 1e-14) << e;
    EXPECT_NEAR(KelvinVoigtLaw::dampingForRestitution(kK, 50.0, e), 2.0 * xi * std::sqrt(kK * 50.0), 1e-9);
  }
  EXPECT_EQ(KelvinVoigtLaw::dampingRatioForRestitution(1.0), 0.0);
}

// Hertz with N = 50 secant segments up to d_max = 1.1 delta: segment h = 0.022 delta
// (more segments make every step's LCP larger: 100 take 20 times as long). The secants
// lie above the curve; the energy they store up to delta exceeds k delta^2.5 / 2.5 by
// the trapezoid error (h^2 / 12) (f'(delta) - f'(0)), i.e. 0.3125 (h / delta)^2 =
// 1.5e-4 relative, so delta and F are off by about 0.4 and 0.6 times that: a tolerance
// of 3e-4 covers the law and the step; t_c is given to 5 digits (2.9432): 3e-4 too.
TEST(TwoMassImpact, HertzUndampedMatchesTheHertzImpact) {
  const double kh = 2.5e7, m_r = reducedMass(kM1, kM2);
  for (double v0 : {0.5, 1.0}) {
    const double delta = std::pow(5.0 * m_r * v0 * v0 / (4.0 * kh), 0.4);
    const HertzLaw law(kh, 1.1 * delta, HertzLaw::Options{.segments = 50});
    const ImpactResult r = RunImpact(law, kM1, kM2, v0);
    ASSERT_TRUE(r.converged);
    const double f = kh * std::pow(delta, 1.5), t_c = 2.9432 * delta / v0;
    fmt::print("hertz v0 {}: e {:.7f} (1)  t_c {:.7e} ({:.7e})  F {:.7e} ({:.7e})  delta {:.7e} ({:.7e})  dt {:.3e} "
               "err {:.1e}\n",
               v0, r.restitution, r.contact_time, t_c, r.peak_force, f, r.max_penetration, delta, r.dt,
               r.estimated_error);
    EXPECT_NEAR(r.restitution, 1.0, 2.0 * r.estimated_error + 1e-9);
    EXPECT_NEAR(r.max_penetration, delta, 3e-4 * delta);
    EXPECT_NEAR(r.peak_force, f, 3e-4 * f);
    EXPECT_NEAR(r.contact_time, t_c, 3e-4 * t_c);
    ExpectBalances(r, kM1, kM2, v0);
  }
}

TEST(TwoMassImpact, RejectsBadInputNamingIt) {
  const LinearElasticLaw law(kK);
  for (const auto& [m1, m2, v0, field] : {std::tuple{0.0, 1.0, 1.0, "m1"}, std::tuple{1.0, -1.0, 1.0, "m2"},
                                          std::tuple{1.0, 1.0, 0.0, "v0"}, std::tuple{1.0, 1.0, std::nan(""), "v0"}}) {
    try {
      (void)RunImpact(law, m1, m2, v0);
      ADD_FAILURE() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
    }
  }
}

}  // namespace two_mass_impact_test
}  // namespace abut
