#pragma once
// Newmark (beta, gamma) integration of M u'' + C u' + K u = f(t)
//
//     u_{n+1} = u_n + dt v_n + dt^2 [ (1/2 - beta) a_n + beta a_{n+1} ]
//     v_{n+1} = v_n + dt [ (1 - gamma) a_n + gamma a_{n+1} ]
//     M a_{n+1} + C v_{n+1} + K u_{n+1} = f_{n+1} + f_x                     (1)
//
// Solved for u_{n+1}: K_hat = a0 M + a1 C + K with a0 = 1/(beta dt^2),
// a1 = gamma/(beta dt), and
//
//     F_hat = f_{n+1} + M [a0 u_n + v_n/(beta dt) + (1/(2 beta) - 1) a_n]
//                     + C [a1 u_n + (gamma/beta - 1) v_n + dt (gamma/(2 beta) - 1) a_n].
//
// f_x (the contact forces) enters with factor 1 at t_{n+1}, like f_{n+1}.
// Average acceleration (beta = 1/4, gamma = 1/2, the default) is unconditionally
// stable, second-order accurate, without numerical damping (it conserves the
// energy of an undamped linear system exactly) and has the period elongation
// omega_num dt = 2 atan(omega dt / 2). Linear acceleration (beta = 1/6,
// gamma = 1/2) is more accurate but only stable for dt/T < sqrt(3)/pi = 0.551.
// gamma > 1/2 adds first-order numerical damping.
//
// State (history()): (u_n, v_n, a_n).
// Reference: N. M. Newmark, "A method of computation for structural dynamics",
// J. Eng. Mech. Div. ASCE 85 (1959); K.-J. Bathe, Finite Element Procedures, 9.2.4.
#include "integrators/transient_integrator.hpp"

namespace abut::integrators {

class Newmark final : public TransientIntegrator {
 public:
  struct Options {
    double beta = 0.25;   // (0, 1/2]; 1/4 average acceleration, 1/6 linear acceleration
    double gamma = 0.5;   // [1/2, 1]; > 1/2 damps numerically (first order)
    static Options averageAcceleration() { return {0.25, 0.5}; }
    static Options linearAcceleration() { return {1.0 / 6.0, 0.5}; }
  };

  Newmark() : Newmark(Options{}) {}
  explicit Newmark(const Options& options);
  // From named options "beta", "gamma" (defaults as Options), checked as there.
  static std::unique_ptr<TransientIntegrator> FromParameters(Parameters& p);

  const Options& options() const { return options_; }
  std::string name() const override;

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
};

}  // namespace abut::integrators
