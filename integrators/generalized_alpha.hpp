#pragma once
// Generalized-alpha integration (Chung & Hulbert 1993) of M u'' + C u' + K u = f(t)
//
//     M a_{n+1-am} + C v_{n+1-af} + K u_{n+1-af} = f_{n+1-af},
//     x_{n+1-a} = (1 - a) x_{n+1} + a x_n,                                   (1)
//
// with Newmark's kinematics (beta, gamma) and, from the spectral radius at
// infinite frequency rho_inf in [0, 1],
//
//     am = (2 rho_inf - 1)/(rho_inf + 1),  af = rho_inf/(rho_inf + 1),
//     gamma = 1/2 - am + af,               beta = (1 - am + af)^2 / 4.
//
// Second order, unconditionally stable, with high-frequency dissipation set by
// rho_inf (1: none, the spectrum of average acceleration; 0: asymptotic
// annihilation) and minimal low-frequency damping.
//
// Normalisation (the contract of TransientIntegrator): (1) is divided by
// (1 - af) so that K u_{n+1} and the loads at t_{n+1} have factor 1:
//
//     K_hat = rm c0 M + c1 C + K,  rm = (1 - am)/(1 - af), c0 = 1/(beta dt^2), c1 = gamma/(beta dt)
//     F_hat = f_{n+1} + r (F_n - K u_n - C v_n) - (am/(1 - af)) M a_n
//             + rm M (c0 u_n + v_n/(beta dt) + (1/(2 beta) - 1) a_n)
//             + C (c1 u_n + (gamma/beta - 1) v_n + dt (gamma/(2 beta) - 1) a_n),  r = af/(1 - af).
//
// The unknown force f_x (contact forces) is a load like any other: its value at
// t_{n+1} enters (1) with weight (1 - af) -- factor 1 after the division -- and its
// value at t_n with weight af through F_n, the *total* load committed at t_n
// (Commit's f_next_total = f(t_{n+1}) + f_x). So the previous step's contact forces
// are part of the history; the first step uses F_0 = f0 of Start(). The contact
// condition itself is enforced at t_{n+1} on u_{n+1}. history() is (u_n, v_n, a_n);
// SetHistory() keeps F_n.
//
// Reference: J. Chung, G. M. Hulbert, "A time integration algorithm for structural
// dynamics with improved numerical dissipation: the generalized-alpha method",
// J. Appl. Mech. 60 (1993) 371-375.
#include "integrators/transient_integrator.hpp"

namespace abut::integrators {

class GeneralizedAlpha final : public TransientIntegrator {
 public:
  struct Options {
    double rho_inf = 0.9;  // spectral radius at dt/T -> infinity, in [0, 1]
  };

  GeneralizedAlpha() : GeneralizedAlpha(Options{}) {}
  explicit GeneralizedAlpha(const Options& options);
  // From the named option "rho_inf" (default as Options), checked as there.
  static std::unique_ptr<TransientIntegrator> FromParameters(Parameters& p);

  const Options& options() const { return options_; }
  double alphaM() const { return am_; }
  double alphaF() const { return af_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  std::string name() const override { return "generalized-alpha"; }

 private:
  void DoStart(const Vector& f0) override;
  EffectiveCoefficients doCoefficients(double dt) const override;
  void DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const override;
  void DoCommit(double dt, const Vector& u_next, const Vector& f_next_total) override;
  void DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const override;
  int doHistorySize() const override { return 3; }
  Matrix doHistory() const override;
  void DoSetHistory(const Matrix& h, double dt_past) override;
  bool doEstimatesLocalError() const override;
  void DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const override;

  Options options_;
  mutable Vector work_;  // per-step work vector (no allocation once sized)
  double am_, af_, beta_, gamma_;
  Vector f_prev_;  // total load committed at t_n (includes that step's f_x)
};

}  // namespace abut::integrators
