// Spectral accuracy (integrators/accuracy.hpp): the amplification-matrix values
// against (a) closed forms and characteristic polynomials derived here
// independently (Newmark: cos(Omega) = 1 - W^2 / (2 (1 + beta W^2)), W = omega dt,
// which for beta = 1/4 is the published Omega = 2 atan(W/2); Houbolt:
// (2 + W^2) l^3 - 5 l^2 + 4 l - 1 = 0, the polynomial behind Bathe & Wilson's 1973
// curves), (b) the frequency and decay fitted (Prony) to a free vibration run through
// the real class with TransientIntegrator's public stepping API only, and (c) the
// generalized-alpha design property rho(dt/T -> infinity) = rho_inf.
#include "integrators/accuracy.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>

#include "lib/core/errors.hpp"
#include "tests/contracts/integrator_test_support.hpp"
#include "tests/integrators/builtin_integrator_cases.hpp"

namespace abut::integrators {
namespace accuracy_test {

using namespace abut::integrators::testing;
const std::vector<double> kRatios = {0.01, 0.05, 0.1, 0.2, 0.5};

struct Spectral {
  double pe, ad;
};

// PE and AD from a principal root l = r exp(i Omega) (definitions of accuracy.hpp).
Spectral fromRoot(std::complex<double> l, double dt_over_T) {
  const double Omega = std::arg(l);
  return {2 * kPi * dt_over_T / Omega - 1.0, 1.0 - std::pow(std::abs(l), 2 * kPi / Omega)};
}

// Roots of sum_j c_j l^j (c.back() is the leading coefficient) from the companion matrix.
Eigen::VectorXcd roots(const std::vector<double>& c) {
  const int p = static_cast<int>(c.size()) - 1;
  Matrix comp = Matrix::Zero(p, p);
  for (int j = 0; j < p; ++j) comp(0, j) = -c[p - 1 - j] / c[p];
  for (int i = 1; i < p; ++i) comp(i, i - 1) = 1.0;
  return Eigen::EigenSolver<Matrix>(comp, false).eigenvalues();
}

std::complex<double> upperPrincipal(const Eigen::VectorXcd& l) {
  std::complex<double> best{0.0, 0.0};
  for (auto z : l)
    if (z.imag() > 0 && std::abs(z) > std::abs(best)) best = z;
  return best;
}

TEST(Accuracy, NewmarkMatchesItsClosedForm) {
  for (const auto& [name, beta] : std::vector<std::pair<std::string, double>>{{"newmark", 0.25},
                                                                              {"newmark-linear", 1.0 / 6.0}}) {
    for (double x : kRatios) {
      const AccuracyResult r = analyzeAccuracy(name, x);
      const double W = 2 * kPi * x;
      const double Omega = std::acos(1.0 - W * W / (2.0 * (1.0 + beta * W * W)));
      const double pe = 2 * kPi * x / Omega - 1.0;
      if (beta == 0.25) {
        EXPECT_NEAR(Omega, 2.0 * std::atan(W / 2.0), 1e-14);
      }
      std::printf("%-15s dt/T %-5g PE %.6e (closed form %.6e) AD %.2e rho %.15f\n", name.c_str(), x,
                  r.period_elongation, pe, r.amplitude_decay, r.spectral_radius);
      // The matrix is built from one step of the class: entries carry round-off of
      // ~1/(beta W^2) relative ulps; acos near 1 amplifies by 1/Omega: 1e-9 relative.
      EXPECT_NEAR(r.period_elongation, pe, 1e-9 * (1.0 + pe)) << name << " " << x;
      EXPECT_NEAR(r.amplitude_decay, 0.0, 1e-9) << name << " " << x;  // no numerical damping
      EXPECT_NEAR(r.spectral_radius, 1.0, 1e-12) << name << " " << x;
    }
  }
}

TEST(Accuracy, HouboltMatchesItsCharacteristicPolynomial) {
  for (double x : kRatios) {
    const AccuracyResult r = analyzeAccuracy("houbolt", x);
    const double W = 2 * kPi * x;
    const auto l = roots({-1.0, 4.0, -5.0, 2.0 + W * W});
    const Spectral s = fromRoot(upperPrincipal(l), x);
    std::printf("houbolt dt/T %-5g PE %.6e (polynomial %.6e) AD %.6e (polynomial %.6e) rho %.6f\n", x,
                r.period_elongation, s.pe, r.amplitude_decay, s.ad, r.spectral_radius);
    EXPECT_NEAR(r.period_elongation, s.pe, 1e-9 * (1.0 + s.pe)) << x;
    EXPECT_NEAR(r.amplitude_decay, s.ad, 1e-9) << x;
    EXPECT_NEAR(r.spectral_radius, l.cwiseAbs().maxCoeff(), 1e-12) << x;
  }
  // Houbolt annihilates the high frequencies: rho decreases towards 0.
  EXPECT_LT(analyzeAccuracy("houbolt", 1.0).spectral_radius, 0.4);
  EXPECT_LT(analyzeAccuracy("houbolt", 100.0).spectral_radius, 0.02);
}

// Prony: the free-vibration displacements of an integrator with an m-dimensional
// state satisfy the recurrence of the characteristic polynomial of its amplification
// matrix; fit its coefficients by least squares and compare the principal root.
TEST(Accuracy, FreeVibrationThroughTheClassAgreesWithTheAmplificationMatrix) {
  const OwnedSystem sys = sdof(2 * kPi, 0.0);
  for (const SchemeTraits& scheme : builtInSchemes()) {
    const std::string& name = scheme.name;
    const int p = scheme.recurrence;
    for (double x : kRatios) {
      if (x >= scheme.stability_limit) continue;
      auto integ = makeIntegrator(name);
      const int skip = 3, n = 40;
      const Trajectory tr = integrate(*integ, sys, [](double) { return Vector::Zero(1); }, Vector::Ones(1),
                                      Vector::Constant(1, 0.3), std::vector<double>(skip + n + p, x));
      Matrix A(n, p);
      Vector b(n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < p; ++j) A(i, j) = tr.u[skip + i + j][0];
        b[i] = tr.u[skip + i + p][0];
      }
      const Vector c = A.colPivHouseholderQr().solve(b);
      std::vector<double> poly(c.data(), c.data() + p);
      for (double& q : poly) q = -q;
      poly.push_back(1.0);
      const Spectral fit = fromRoot(upperPrincipal(roots(poly)), x);
      const AccuracyResult r = analyzeAccuracy(name, x);
      // The fit solves an exactly consistent system with round-off data: errors of
      // ~1e-13 in c move a root at Omega = 2 pi x by ~1e-13 / Omega^(p-1) (clustered
      // roots near 1 at small x): 1e-6 relative covers x = 0.01.
      EXPECT_NEAR(fit.pe, r.period_elongation, 1e-6 * (1.0 + r.period_elongation)) << name << " " << x;
      EXPECT_NEAR(fit.ad, r.amplitude_decay, 1e-6) << name << " " << x;
    }
  }
}

TEST(Accuracy, GeneralizedAlphaReachesItsHighFrequencyRadius) {
  for (double rho : {0.0, 0.5, 0.9, 1.0}) {
    const ParameterSet o = ParameterSet().Set("rho_inf", rho);
    // At W -> infinity the three roots coincide at -rho_inf (Chung & Hulbert's
    // design); a triple root perturbed by O(1/W^2) moves by O(W^(-2/3)), so from
    // dt/T = 1e2 to 1e4 the deviation shrinks by ~100^(-2/3) = 0.046 (held to < 0.1)
    // and is below 1e-3 at dt/T = 1e4.
    const double d2 = std::abs(analyzeAccuracy("generalized-alpha", 1e2, o).spectral_radius - rho);
    const double d4 = std::abs(analyzeAccuracy("generalized-alpha", 1e4, o).spectral_radius - rho);
    std::printf("generalized-alpha rho_inf %.1f: |rho - rho_inf| at dt/T 1e2: %.3e, 1e4: %.3e\n", rho, d2, d4);
    EXPECT_LE(d4, 1e-3) << rho;
    if (rho < 1.0) {
      EXPECT_LT(d4, 0.1 * d2) << rho;
    }
    // Second order: PE = O(W^2) and the numerical damping ratio O(W^3) at low W:
    // log2 of the ratios between dt/T = 0.02 and 0.01 are 2 and 3 (+- 0.1 for the
    // next terms, relative O(W^2) ~ 0.016).
    const AccuracyResult a = analyzeAccuracy("generalized-alpha", 0.02, o);
    const AccuracyResult b = analyzeAccuracy("generalized-alpha", 0.01, o);
    EXPECT_NEAR(std::log2(a.period_elongation / b.period_elongation), 2.0, 0.1) << rho;
    if (rho < 1.0) {
      EXPECT_NEAR(std::log2(a.damping_ratio / b.damping_ratio), 3.0, 0.1) << rho;
    } else {
      EXPECT_NEAR(b.damping_ratio, 0.0, 1e-12);  // rho_inf = 1: no dissipation
    }
  }
}

TEST(Accuracy, RejectsBadInput) {
  EXPECT_THROW((void)analyzeAccuracy("houbolt", 0.0), InputError);
  EXPECT_THROW((void)analyzeAccuracy("houbolt", -1.0), InputError);
  EXPECT_THROW((void)analyzeAccuracy("central-difference", 0.1), InputError);
}

TEST(Accuracy, NonOscillatoryRootsAreReported) {
  // Linear acceleration beyond its stability limit dt/T = sqrt(3)/pi: real roots, rho > 1.
  const AccuracyResult r = analyzeAccuracy("newmark-linear", 1.0);
  EXPECT_FALSE(r.oscillatory);
  EXPECT_GT(r.spectral_radius, 1.0);
  EXPECT_TRUE(std::isinf(r.period_elongation));
  EXPECT_TRUE(std::isnan(r.amplitude_decay));
}

}  // namespace accuracy_test
}  // namespace abut::integrators
