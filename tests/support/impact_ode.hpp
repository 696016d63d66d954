#pragma once
// An independent reference for the impact tests: the single-impact ODE of two free
// masses in the approach x = u1 - u2 (reduced mass m),
//
//     m x'' = -F(x, x', phase),   x(0) = 0, x'(0) = v0 > 0,   F >= 0 (no tension)
//
// integrated by Boost.Odeint's dense-output Runge-Kutta-Dormand-Prince 5(4) with
// absolute and relative tolerances `tol` (default 1e-12), until the masses separate:
// the first time after t = 0 that x returns to 0 or F returns to 0 while x' < 0 (after
// it F stays 0 for the laws here: x' is then constant), located by bisection on the
// dense output to 1e-15 of the step. Every event where F changes its formula is also
// located and the integration restarted there, so that the adaptive stepper never
// steps across a kink of F:
//   * the approach / restitution switch at x' = 0 (phase 0 while x' > 0, 1 after);
// Restitution e = -x'(t_end) / v0; energy lost = m v0^2 (1 - e^2) / 2 follows.
// Nothing of abut's transient analysis, contact problem or law linearisation is used.
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <utility>

namespace abut::testing_support {

struct OdeImpact {
  double restitution = 0.0;
  double contact_time = 0.0;     // [s]
  double max_penetration = 0.0;  // [m]
  double peak_force = 0.0;       // [kN] (over the accepted steps and located events)
};

// force(x, v, phase, x_max): the contact force [kN] >= 0; phase 0 while approaching (v > 0), 1 after;
// x_max the largest penetration (0 in phase 0, the located turning point in phase 1).
// t_scale: the expected contact time [s] (the first step and the bisection's unit).
inline OdeImpact IntegrateImpact(const std::function<double(double, double, int, double)>& force, double m, double v0,
                                 double t_scale, double tol = 1e-12) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 2>;
  int phase = 0;
  double x_max = 0.0;
  const auto rhs = [&](const State& s, State& ds, double /*t*/) {
    ds[0] = s[1];
    ds[1] = -std::max(0.0, force(s[0], s[1], phase, x_max)) / m;
  };
  auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<State>());
  State s{0.0, v0};
  OdeImpact out;
  stepper.initialize(s, 0.0, 1e-6 * t_scale);
  // A predicate of the state that changes sign at an event; located by bisection.
  const auto locate = [&](const std::function<bool(const State&)>& happened, double t0, double t1) {
    State mid;
    for (int i = 0; i < 200 && t1 - t0 > 1e-15 * t_scale; ++i) {
      const double t = 0.5 * (t0 + t1);
      stepper.calc_state(t, mid);
      (happened(mid) ? t1 : t0) = t;
    }
    stepper.calc_state(t1, mid);
    return std::pair{t1, mid};
  };
  const auto separated = [&](const State& x) {
    return x[0] <= 0.0 || (x[1] < 0.0 && force(x[0], x[1], phase, x_max) <= 0.0);
  };
  const auto turned = [&](const State& x) { return x[1] <= 0.0; };
  for (int steps = 0; steps < 10'000'000; ++steps) {
    const auto [t0, t1] = stepper.do_step(rhs);
    const State& now = stepper.current_state();
    if (phase == 0 && turned(now)) {
      const auto [te, se] = locate(turned, t0, t1);
      out.max_penetration = se[0];
      out.peak_force = std::max(out.peak_force, force(se[0], 0.0, 0, 0.0));
      phase = 1;
      x_max = se[0];
      stepper.initialize(State{se[0], 0.0}, te, 1e-6 * t_scale);
      continue;
    }
    if (phase == 1 && separated(now)) {
      const auto [te, se] = locate(separated, t0, t1);
      out.contact_time = te;
      // After separation x' is constant: e from the velocity at the event.
      out.restitution = -se[1] / v0;
      return out;
    }
    out.peak_force = std::max(out.peak_force, force(now[0], now[1], phase, x_max));
  }
  out.restitution = std::nan("");
  return out;
}

}  // namespace abut::testing_support
