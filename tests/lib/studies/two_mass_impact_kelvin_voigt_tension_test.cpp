// Kelvin-Voigt with tension allowed (materials/normal_law_kelvin_voigt.hpp, "tension":
// true: the dashpot pulls while d > 0, the contact ends at d = 0) in the impact test of
// lib/studies/two_mass_impact.hpp, against the classical closed form of two free masses
// (reduced mass m_r, omega = sqrt(k / m_r), omega_d = omega sqrt(1 - xi^2)):
//
//     e = exp(-pi xi / sqrt(1 - xi^2)),    t_c = pi / omega_d
//
// (half a cycle of the damped oscillator from d = 0, d' = v0 back to d = 0). The table of
// docs/impact-laws/kelvin_voigt.md is printed here.
//
// Tolerances. RunImpact stops when two successive runs differ by less than 1e-4 relative
// (restitution, contact time, peak force). The dashpot's force jumps to c v0 at t = 0 and
// (pulling) from c d' to 0 at the end; Newmark's trapezoidal rule integrates each jump
// from the acceleration before it: O(dt) impulse errors, so e converges at FIRST order
// (measured below) and the finest run's own error is about |e(dt) - e(2 dt)| =
// estimated_error: e is checked to 2 x estimated_error (the separation's impulse error
// varies with where the contact ends in a step, below: the margin of 2). t_c: the end of
// contact is a located event (d = 0 at a step end, to 1e-9 s), second order (below), and
// settled to the stopping test's 1e-4 relative: checked to 2e-4 relative (measured
// 6e-9 ... 4e-7).
// Energy lost = m_r (1 - e^2) v0^2 / 2 follows from momentum conservation; checked with
// the e measured to 1e-5 of the initial kinetic energy (as in two_mass_impact_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <numbers>
#include <tuple>
#include <vector>

#include "lib/studies/two_mass_impact.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"

namespace abut {
namespace two_mass_impact_kelvin_voigt_tension_test {

using materials::KelvinVoigtLaw;
using std::numbers::pi;

constexpr double kK = 1e6;  // kN/m
constexpr double kM1 = 100.0, kM2 = 100.0, kV0 = 1.0;

struct ClosedForm {
  double e, t_c;
};

ClosedForm classical(double xi, double omega) {
  const double s = std::sqrt(1.0 - xi * xi);
  return {std::exp(-pi * xi / s), pi / (omega * s)};
}

KelvinVoigtLaw tensionLaw(double xi, double m_r) {
  return KelvinVoigtLaw(kK, 2.0 * xi * std::sqrt(kK * m_r), KelvinVoigtLaw::Options{.tension = true});
}

void ExpectBalances(const ImpactResult& r, double m1, double m2, double v0) {
  const double m_r = reducedMass(m1, m2), e = r.restitution;
  EXPECT_NEAR(r.energy_lost, 0.5 * m_r * (1.0 - e * e) * v0 * v0, 1e-5 * 0.5 * m1 * v0 * v0);
  EXPECT_NEAR(r.momentum_error, 0.0, 1e-5);
}

class KelvinVoigtTensionImpact : public ::testing::TestWithParam<double> {};

TEST_P(KelvinVoigtTensionImpact, RestitutionAndContactTimeAreTheClassicalClosedForm) {
  const double xi = GetParam();
  const double m_r = reducedMass(kM1, kM2), omega = std::sqrt(kK / m_r);
  const KelvinVoigtLaw law = tensionLaw(xi, m_r);
  ASSERT_TRUE(law.allowsTension());
  const ImpactResult r = RunImpact(law, kM1, kM2, kV0);
  ASSERT_TRUE(r.converged);
  const ClosedForm cl = classical(xi, omega);
  fmt::print("kelvin_voigt tension xi {}: e {:.6f} (classical {:.6f}, error {:.1e})  t_c {:.6e} (classical {:.6e}, "
             "relative error {:.1e})  dt {:.3e} estimated error {:.1e}  energy lost {:.6e} ({:.6e})\n",
             xi, r.restitution, cl.e, r.restitution - cl.e, r.contact_time, cl.t_c, r.contact_time / cl.t_c - 1.0,
             r.dt, r.estimated_error, r.energy_lost, 0.5 * m_r * (1.0 - cl.e * cl.e) * kV0 * kV0);
  EXPECT_NEAR(r.restitution, cl.e, 2.0 * r.estimated_error);
  EXPECT_NEAR(r.contact_time, cl.t_c, 2e-4 * cl.t_c);
  ExpectBalances(r, kM1, kM2, kV0);
  // And against the exact e: the energy lost m_r (1 - e^2) v0^2 / 2 to the error of e.
  EXPECT_NEAR(r.energy_lost, 0.5 * m_r * (1.0 - cl.e * cl.e) * kV0 * kV0,
              m_r * cl.e * 2.0 * r.estimated_error * kV0 * kV0 + 1e-5 * 0.5 * kM1 * kV0 * kV0);

  // e depends on xi alone: not on v0, nor on the masses at equal reduced mass (and c).
  for (const auto& [m1, m2, v0] : {std::tuple{kM1, kM2, 0.1}, std::tuple{kM1, kM2, 7.0}, std::tuple{75.0, 150.0, kV0},
                                   std::tuple{1e4, 1e4 * 50.0 / (1e4 - 50.0), kV0}}) {
    const ImpactResult other = RunImpact(law, m1, m2, v0);
    ASSERT_TRUE(other.converged);
    EXPECT_NEAR(other.restitution, cl.e, 2.0 * other.estimated_error) << m1 << " " << m2 << " " << v0;
    EXPECT_NEAR(other.contact_time, cl.t_c, 2e-4 * cl.t_c) << m1 << " " << m2 << " " << v0;
    ExpectBalances(other, m1, m2, v0);
  }
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, KelvinVoigtTensionImpact, ::testing::Values(0.05, 0.2, 0.5));

// Convergence orders over four step sizes dt0 = t_c / 200 ... / 1600 (t_c the exact
// contact time, so that the end of the contact falls on the step grid): errors of e and
// t_c against the closed form, order = log2(err(dt) / err(dt/2)). Both jumps of the
// dashpot force are integrated by Newmark from the acceleration before them: at impact
// (c v0, over the first step) and at separation (the pull c d', over the sub-step after
// the located event, whose length is the rest of the step). Each is an O(h) impulse, so
// e is first order; t_c, located at the d = 0 crossing, is second order. Measured: e 1.009,
// 1.005, 0.998 (xi 0.05), 1.010, 1.005, 1.002 (0.2), 1.011, 1.005, 1.003 (0.5); t_c 2.000
// within 0.004: checked to 1 +- 0.05 and 2 +- 0.05. On a grid the contact does not end
// on (RunImpact's t_c,est / 200 / 2^k) the separation sub-step, and so the constant of
// the O(dt) error of e, changes from step to step: first order in size, not in its
// observed ratios (docs/impact-laws/kelvin_voigt.md shows both); one more halving here
// (dt0 / 16) makes the two impulses cancel at xi = 0.5 (e error 6e-8).
TEST_P(KelvinVoigtTensionImpact, RestitutionConvergesAtFirstOrderContactTimeAtSecond) {
  const double xi = GetParam();
  const double m_r = reducedMass(kM1, kM2), omega = std::sqrt(kK / m_r);
  const KelvinVoigtLaw law = tensionLaw(xi, m_r);
  const ClosedForm cl = classical(xi, omega);
  const double dt0 = cl.t_c / 200.0;
  std::vector<double> err_e, err_t;
  for (int i = 0; i < 4; ++i) {
    const ImpactMeasurement m = MeasureImpact(law, kM1, kM2, kV0, dt0 / std::pow(2.0, i));
    err_e.push_back(m.restitution - cl.e);
    err_t.push_back(m.contact_time / cl.t_c - 1.0);
  }
  std::string line = fmt::format("kelvin_voigt tension xi {}: e - e_exact {:.2e}; t_c relative error {:.2e}; orders",
                                 xi, fmt::join(err_e, ", "), fmt::join(err_t, ", "));
  for (std::size_t i = 1; i < err_e.size(); ++i) {
    const double pe = std::log2(std::abs(err_e[i - 1] / err_e[i])), pt = std::log2(std::abs(err_t[i - 1] / err_t[i]));
    line += fmt::format(" e {:.3f} t_c {:.3f};", pe, pt);
    EXPECT_NEAR(pe, 1.0, 0.05) << i;
    EXPECT_NEAR(pt, 2.0, 0.05) << i;
  }
  fmt::print("{}\n", line);
}

}  // namespace two_mass_impact_kelvin_voigt_tension_test
}  // namespace abut
