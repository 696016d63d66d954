#pragma once
// Houbolt integration of M u'' + C u' + K u = f(t): the cubic p(t) through
// u_{n-2}, u_{n-1}, u_n, u_{n+1} is differentiated at t_{n+1} and (1) is imposed there,
//
//     M p''(t_{n+1}) + C p'(t_{n+1}) + K u_{n+1} = f_{n+1} + f_x.
//
// Equal steps dt give the classical formulas
//
//     u''_{n+1} = (2 u_{n+1} - 5 u_n + 4 u_{n-1} - u_{n-2}) / dt^2
//     u'_{n+1}  = (11 u_{n+1} - 18 u_n + 9 u_{n-1} - 2 u_{n-2}) / (6 dt)
//
// so K_hat = a0 M + a1 C + K with a0 = 2/dt^2, a1 = 11/(6 dt). Second-order
// accurate (the difference formulas are exact for cubics; their error is O(dt^2)),
// unconditionally stable, with strong numerical damping of the high frequencies
// (the spectral radius tends to 0 as dt/T -> infinity).
//
// Unequal steps (a step split at a contact event, a controller changing dt): p is
// the Lagrange cubic through the actual times t_{n-2}, t_{n-1}, t_n, t_{n+1}; its
// differentiation weights w1, w2 at t_{n+1} are found by solving the 4x4 confluent
// Vandermonde system in the scaled variable s = (t - t_{n+1})/dt (exact for every
// cubic). coefficients(dt) returns a0 = w2_{n+1}, a1 = w1_{n+1} of the actual
// spacing, so a new step size means a new K_hat.
//
// Start-up (the first two steps have no u_{-1}, u_{-2}). The initial state gives
// u0, v0 and the consistent a0 (M a0 = f0 - C v0 - K u0); p is the cubic that matches
//   step 1 (t0 -> t1): u(t0), u'(t0), u''(t0), u(t1)   (Hermite-Taylor cubic)
//       p'(t1)  = 3 (u1 - u0)/h - 2 v0 - a0 h/2,
//       p''(t1) = 6 (u1 - u0)/h^2 - 6 v0/h - 2 a0,          h = t1 - t0,
//   step 2 (t1 -> t2): u(t0), u'(t0), u(t1), u(t2)       (cubic with v0 at t0)
// then the ordinary four-point cubic. Both start-up cubics interpolate the exact
// solution with an O(h^4) error, their second derivative at the new time has an
// O(h^2) error like the regular formula, so the start-up steps have the same local
// error O(h^4) in u as every other step and do not lower the global order (2);
// tests/integrators/houbolt_test.cpp measures the error after the first steps
// (order 4 at a fixed number of steps) and the global error constant with and
// without the start-up.
//
// State (history()): (u_n, u_{n-1}, u_{n-2}); SetHistory(h, dt) places them at
// t_n, t_n - dt, t_n - 2 dt and ends the start-up (during the start-up, before two
// steps are taken, history() repeats u_n). state().v and .a are p' and p''
// at t_n (they satisfy (1) exactly at every step).
//
// No local error estimate (estimatesLocalError() is false): adaptive step
// control (TransientOptions, StepControl::kAdaptive) refuses Houbolt with an
// InputError rather than restart its three-step history at every change of step.
//
// Reference: J. C. Houbolt, "A recurrence matrix solution for the dynamic response
// of elastic aircraft", J. Aeronaut. Sci. 17 (1950) 540-550; K.-J. Bathe and
// E. L. Wilson, "Stability and accuracy analysis of direct integration methods",
// Earthquake Eng. Struct. Dyn. 1 (1973) 283-291.
#include <array>
#include <vector>

#include "integrators/transient_integrator.hpp"

namespace abut::integrators {

class Houbolt final : public TransientIntegrator {
 public:
  struct Options {};  // no knobs: the start-up and the variable-step cubic are fixed

  Houbolt() = default;
  explicit Houbolt(const Options&) {}
  // Houbolt takes no options (any parameter is rejected by the registry).
  static std::unique_ptr<TransientIntegrator> FromParameters(Parameters&) { return std::make_unique<Houbolt>(); }

  std::string name() const override { return "houbolt"; }
  // Number of steps taken since Start() (2 or more: the regular formula is used).
  int stepsTaken() const { return steps_; }

 private:
  // One datum of the interpolating cubic: the derivative of order `order` (0, 1, 2)
  // at time t has the value x.
  struct Datum {
    double t;
    int order;
    const Vector* x;
  };
  struct Weights {
    std::array<Datum, 3> known;  // the history data
    std::array<double, 3> w1{};  // weights of p'(t_{n+1}) on the known data
    std::array<double, 3> w2{};  // weights of p''(t_{n+1})
    double a1 = 0.0, a0 = 0.0;   // weights on u_{n+1}
  };
  Weights weightsFor(double dt) const;
  // The weights depend only on the phase (steps_ 0, 1, >= 2), dt and the past step
  // sizes; with a constant step they repeat every step. The last ones are kept and
  // reused when the step sizes agree to 1e-9 dt (round-off of the accumulated
  // times), which also keeps the coefficients bit-identical so that the analysis
  // reuses its factor of K_hat.
  struct Memo {
    int phase = -1;
    double dt = 0.0, h1 = 0.0, h2 = 0.0;
    Weights weights;
  };
  mutable Memo memo_;
  mutable Vector mass_part_, damp_part_;  // effectiveLoad work vectors

  void DoStart(const Vector& f0) override;
  EffectiveCoefficients doCoefficients(double dt) const override;
  Vector doEffectiveLoad(double dt, const Vector& f_next) const override;
  void DoCommit(double dt, const Vector& u_next, const Vector& f_next_total) override;
  Vector doVelocityAt(double dt, const Vector& u_next) const override;
  int doHistorySize() const override { return 3; }
  Matrix doHistory() const override;
  void DoSetHistory(const Matrix& h, double dt_past) override;

  int steps_ = 0;
  double t0_ = 0.0;
  Vector v0_, a0_;                 // initial velocity and acceleration (start-up data)
  std::array<double, 3> t_{};      // t_n, t_{n-1}, t_{n-2}
  std::array<Vector, 3> u_;        // u_n, u_{n-1}, u_{n-2} (u_{n-1}, u_{n-2} valid once taken)
};

}  // namespace abut::integrators
