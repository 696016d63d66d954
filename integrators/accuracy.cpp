#include "integrators/accuracy.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "lib/core/errors.hpp"

namespace abut::integrators {

Matrix amplificationMatrix(const IntegratorMaker& make, double dt_over_T, double zeta) {
  if (!(dt_over_T > 0.0) || !std::isfinite(dt_over_T))
    throw InputError("<api>", "dt_over_T", fmt::format("{}", dt_over_T), "a finite value > 0");
  if (!(zeta >= 0.0) || !std::isfinite(zeta))
    throw InputError("<api>", "zeta", fmt::format("{}", zeta), "a finite damping ratio >= 0");
  const double omega = 2.0 * std::numbers::pi;  // T = 1 s
  const double dt = dt_over_T;
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  K.insert(0, 0) = omega * omega;
  if (zeta > 0.0) C.insert(0, 0) = 2.0 * zeta * omega;
  const SecondOrderSystem system{&M, &C, &K};
  const Vector zero = Vector::Zero(1);

  auto integrator = make();
  integrator->Start(system, 0.0, zero, zero, zero);
  const int m = integrator->historySize();
  Matrix A(m, m);
  for (int j = 0; j < m; ++j) {
    integrator->Start(system, 0.0, zero, zero, zero);
    Matrix h = Matrix::Zero(1, m);
    h(0, j) = 1.0;
    integrator->SetHistory(h, dt);
    const EffectiveCoefficients c = integrator->coefficients(dt);
    const double k_hat = c.a0 * M.coeff(0, 0) + c.a1 * C.coeff(0, 0) + K.coeff(0, 0);
    const Vector f_hat = integrator->effectiveLoad(dt, zero);
    integrator->Commit(dt, f_hat / k_hat, zero);
    A.col(j) = integrator->history().row(0).transpose();
  }
  return A;
}

AccuracyResult analyzeAccuracy(const IntegratorMaker& make, double dt_over_T) {
  AccuracyResult r;
  r.dt_over_T = dt_over_T;
  r.amplification = amplificationMatrix(make, dt_over_T, 0.0);
  const Eigen::EigenSolver<Matrix> es(r.amplification, false);
  if (es.info() != Eigen::Success)
    throw NumericalError(fmt::format("eigenvalues of the amplification matrix at dt/T = {} did not converge",
                                     dt_over_T));
  r.eigenvalues = es.eigenvalues();
  r.spectral_radius = r.eigenvalues.cwiseAbs().maxCoeff();
  // Principal pair: the complex pair of largest modulus. A pair is "complex" when
  // its imaginary part is above round-off of the matrix entries.
  const double tiny = 1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, r.spectral_radius);
  double best = -1.0;
  for (Eigen::Index i = 0; i < r.eigenvalues.size(); ++i) {
    const auto lam = r.eigenvalues[i];
    if (lam.imag() > tiny && std::abs(lam) > best) {
      best = std::abs(lam);
      r.principal = lam;
    }
  }
  r.oscillatory = best >= 0.0;
  if (r.oscillatory) {
    const double Omega = std::arg(r.principal);  // in (0, pi)
    const double modulus = std::abs(r.principal);
    r.period_elongation = 2.0 * std::numbers::pi * dt_over_T / Omega - 1.0;
    r.damping_ratio = -std::log(modulus) / Omega;
    r.amplitude_decay = 1.0 - std::pow(modulus, 2.0 * std::numbers::pi / Omega);
  } else {
    r.period_elongation = std::numeric_limits<double>::infinity();
    r.damping_ratio = std::numeric_limits<double>::quiet_NaN();
    r.amplitude_decay = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

AccuracyResult analyzeAccuracy(const std::string& integrator, double dt_over_T, const ParameterSet& options) {
  (void)makeIntegrator(integrator, options);  // validates the name before any work
  return analyzeAccuracy([&] { return makeIntegrator(integrator, options); }, dt_over_T);
}

}  // namespace abut::integrators
