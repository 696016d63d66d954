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
// State (history()): (u_n, u_{n-1}, u_{n-2}) (u_{n-3} is kept too, for the
// estimate's predictor, but is not state); SetHistory(h, dt) places them at
// t_n, t_n - dt, t_n - 2 dt and ends the start-up (during the start-up, before two
// steps are taken, history() repeats u_n). state().v and .a are p' and p''
// at t_n (they satisfy (1) exactly at every step).
//
// Local error estimate (estimatesLocalError(), adaptive step control) from the
// scheme's own polynomial, by Milne's device. Let y be the exact solution through
// the committed history and D = y''''/24 (near t_{n+1}).
//   Corrector (the step itself): the cubic p interpolates y with the error
//   E(t) = y[nodes, t] w(t), w(t) = prod over its four nodes (t - t_j), so
//   p''(t_{n+1}) = y'' - D w''(t_{n+1}) + O(h^3); the equation of motion puts the
//   error a0 e = D w''(t_{n+1}) on u_{n+1} (a0 ~ 2/h^2 dominates C and K):
//       u_c - y(t_{n+1}) = C_c D,   C_c = w''(t_{n+1}) / a0 = 2 (d1 d2 + d1 d3 + d2 d3) / a0,
//   d_j = t_{n+1} - t_j over the three known nodes, a0 the weight of u_{n+1} in
//   p''(t_{n+1}) (coefficients(dt).a0). Equal steps: d = h, 2h, 3h, a0 = 2/h^2,
//   C_c = 11 h^4 (the difference formula 2u_{n+1} - 5u_n + 4u_{n-1} - u_{n-2} =
//   h^2 u''_{n+1} - (11/12) h^4 u'''' + O(h^5), divided by its leading 2:
//   e = (11/24) h^4 u'''').
//   Predictor: the previous step's cubic (through u_{n-3}, u_{n-2}, u_{n-1}, u_n; in
//   the start-up the previous step's start-up cubic with its v0, a0 data)
//   extrapolated to t_{n+1}:
//       u_p - y(t_{n+1}) = -C_p D,   C_p = prod over its four nodes (t_{n+1} - t_j),
//   equal steps C_p = 24 h^4 (u_p = 4u_n - 6u_{n-1} + 4u_{n-2} - u_{n-3}).
// Hence u_c - u_p = (C_c + C_p) D and
//       e = u_c - y(t_{n+1}) ~ C_c / (C_c + C_p) (u_c - u_p),   11/35 at equal steps,
// both constants from the actual times (any spacing; a confluent node counts once
// per datum). The neglected terms (y''''' over the spread of the nodes, C and K
// against a0 M) are O(h) relative: the estimate / true local error -> 1 as O(h),
// the local error itself being O(h^4) (tests/integrators/local_error_estimate_test.cpp).
// The first step after Start() or SetHistory() has no previous cubic:
// localErrorEstimateAvailable() is false and the estimate zero (the adaptive
// controller takes that step on its lowest rung, dt_min, and does not grow from it).
// Rounding: each component of u_c - u_p is reduced by 8 eps (|u_c| + sum |w_j x_j|),
// the rounding level of that difference of nearly equal numbers (at the smallest
// steps it would otherwise pass the criterion |e| <= tol V h^2 / T and hold the
// controller there). A rejected step commits nothing, so the history does not advance.
// The controller weighs e as a velocity error (localErrorMeasure() kVelocity): the
// history carries a perturbation e of u_{n+1} on as a lasting velocity error 2 e / h
// (the double root z = 1 of 2 z^3 - 5 z^2 + 4 z - 1: it grows by 2e per step), and
// for an oscillation (frequency omega, amplitude U, V = omega U) the systematic
// e = (11/24) h^4 u'''' changes the phase by e / (h V) = (11/24) (omega h)^3 per step,
// Houbolt's period elongation (11/24) (omega h)^2 per radian.
//
// Reference: J. C. Houbolt, "A recurrence matrix solution for the dynamic response
// of elastic aircraft", J. Aeronaut. Sci. 17 (1950) 540-550; K.-J. Bathe and
// E. L. Wilson, "Stability and accuracy analysis of direct integration methods",
// Earthquake Eng. Struct. Dyn. 1 (1973) 283-291; Milne's device: W. E. Milne,
// Numerical Solution of Differential Equations (1953); E. Hairer, S. P. Norsett,
// G. Wanner, Solving Ordinary Differential Equations I, III.7 (variable-step
// predictor-corrector error estimates).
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
  // The estimate's predictor (doLocalErrorEstimate): weights on its four data and C_p.
  struct PredictorMemo {
    int phase = -1;
    double dt = 0.0, h1 = 0.0, h2 = 0.0, h3 = 0.0;
    std::array<double, 4> weights{};
    double c_p = 0.0;
  };
  mutable PredictorMemo predictor_memo_;
  mutable Vector mass_part_, damp_part_;  // effectiveLoad work vectors
  mutable Vector rounding_;              // localErrorEstimate work vector

  void DoStart(const Vector& f0) override;
  EffectiveCoefficients doCoefficients(double dt) const override;
  void DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const override;
  void DoCommit(double dt, const Vector& u_next, const Vector& f_next_total) override;
  void DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const override;
  int doHistorySize() const override { return 3; }
  Matrix doHistory() const override;
  void DoSetHistory(const Matrix& h, double dt_past) override;
  bool doEstimatesLocalError() const override { return true; }
  void DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const override;
  bool doLocalErrorEstimateAvailable() const override { return predictor_ready_; }
  LocalErrorMeasure doLocalErrorMeasure() const override { return LocalErrorMeasure::kVelocity; }

  int steps_ = 0;
  bool predictor_ready_ = false;   // a step was committed since Start() / SetHistory()
  double t0_ = 0.0;
  Vector v0_, a0_;                 // initial velocity and acceleration (start-up data)
  std::array<double, 4> t_{};      // t_n, t_{n-1}, t_{n-2}, t_{n-3}
  std::array<Vector, 4> u_;        // u_n, u_{n-1}, u_{n-2}, u_{n-3} (the older ones valid once taken)
};

}  // namespace abut::integrators
