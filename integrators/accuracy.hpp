#pragma once
// Spectral accuracy of a TransientIntegrator on the undamped oscillator
// u'' + omega^2 u = 0, omega = 2 pi / T.
//
// Amplification matrix A: x_{n+1} = A x_n for the integrator's own state x
// (TransientIntegrator::history(): (u, v, a) for Newmark and generalized-alpha,
// (u_n, u_{n-1}, u_{n-2}) for Houbolt). It is built numerically through the real
// class: column j is the state after one step of size dt started from the unit
// state e_j (SetHistory), so it tests the implementation, not a formula.
//
// From its eigenvalues: the spectral radius rho(A) = max |lambda|; the principal
// pair lambda = r exp(+-i Omega) (the complex pair of largest modulus) gives
//   numerical frequency  omega_num = Omega / dt,      T_num = 2 pi dt / Omega
//   period elongation    PE = (T_num - T)/T = 2 pi (dt/T) / Omega - 1
//   numerical damping    xi_num = -ln(r) / Omega
//   amplitude decay      AD = 1 - r^(2 pi / Omega) = 1 - exp(-2 pi xi_num),
// AD being the fraction of the amplitude lost in one cycle (one numerical period
// T_num = 2 pi/Omega steps of dt) of free vibration. If the principal roots are
// real (no oscillation left, e.g. Houbolt at very large dt/T), `oscillatory` is
// false, PE = +infinity and AD, xi_num are NaN.
// Reference: K.-J. Bathe, E. L. Wilson, Earthquake Eng. Struct. Dyn. 1 (1973) 283-291;
// H. M. Hilber, T. J. R. Hughes, R. L. Taylor, EESD 5 (1977) 283-292.
#include <complex>
#include <functional>
#include <memory>
#include <string>

#include "integrators/integrator_registry.hpp"
#include "integrators/transient_integrator.hpp"

namespace abut::integrators {

using IntegratorMaker = std::function<std::unique_ptr<TransientIntegrator>()>;

struct AccuracyResult {
  double dt_over_T = 0.0;
  Matrix amplification;                     // historySize() x historySize()
  Eigen::VectorXcd eigenvalues;             // of `amplification`
  double spectral_radius = 0.0;
  bool oscillatory = false;                 // a complex principal pair exists
  std::complex<double> principal{0.0, 0.0}; // the principal eigenvalue with Im > 0
  double period_elongation = 0.0;           // (T_num - T)/T
  double amplitude_decay = 0.0;             // fraction of amplitude lost per cycle
  double damping_ratio = 0.0;               // xi_num
};

// The amplification matrix for the SDOF with T = 1 s, dt = dt_over_T s, damping
// ratio zeta (0 for the accuracy measures). `make` builds a fresh integrator.
Matrix amplificationMatrix(const IntegratorMaker& make, double dt_over_T, double zeta = 0.0);

// Eigen-analysis of the undamped amplification matrix (see the file comment).
AccuracyResult analyzeAccuracy(const IntegratorMaker& make, double dt_over_T);

// The same by registered name (integrators/integrator_registry.hpp).
AccuracyResult analyzeAccuracy(const std::string& integrator, double dt_over_T,
                               const ParameterSet& options = ParameterSet());

}  // namespace abut::integrators
