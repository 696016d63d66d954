#pragma once
// The two pounding oscillators of ../shared/scenes/two-oscillators.md as a 2-DOF
// system, and the paper's ground motion, shared by the tests of tests/lib (test
// helpers, not library code):
//   A: m = 100 t, k = 40000 kN/m;  B: m = 300 t, k = 60000 kN/m (T = 0.314 s, 0.444 s);
//   variant D: C = diag(2 m_A, sqrt(2) m_B) [kN s/m]; variant U: no damping;
//   one pair, approach u_A - u_B (b_N = (1, -1)), gap 5 mm, linear law k_c = 1e6 kN/m;
//   both excited by the same ground acceleration (influence vector (1, 1)).
#include <cmath>

#include "integrators/transient_integrator.hpp"
#include "lib/core/types.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "lib/studies/exact_pounding_solver.hpp"

namespace abut::testing {

// The paper's ground acceleration a_g(t) [m/s^2] (ground_motion_analytic_decaying_sine.hpp
// defaults: 10 mm exp(-2 t) sin(4 pi t)), as the function the analysis takes.
inline double paperGroundAcc(double t) {
  static const AnalyticDecayingSine motion;
  return motion.acceleration(t);
}

struct TwoOscillators {
  Matrix Md = Matrix::Zero(2, 2), Cd = Matrix::Zero(2, 2), Kd = Matrix::Zero(2, 2);
  SparseMatrix M, C, K;
  Vector bN = (Vector(2) << 1.0, -1.0).finished();
  Vector iota = Vector::Ones(2);
  double gap = 0.005, kc = 1e6;  // [m], [kN/m]

  // Variant D (damped) or U; other masses and stiffnesses for parameter studies
  // (the damping stays C = diag(2 m_A, sqrt(2) m_B)).
  explicit TwoOscillators(bool damped = true, double mA = 100.0, double mB = 300.0, double kA = 40000.0,
                          double kB = 60000.0) {
    Md.diagonal() << mA, mB;
    Kd.diagonal() << kA, kB;
    if (damped) Cd.diagonal() << 2.0 * mA, std::sqrt(2.0) * mB;
    M = Md.sparseView(), C = Cd.sparseView(), K = Kd.sparseView();
  }
  integrators::SecondOrderSystem system() const { return {&M, &C, &K}; }
  // The event-driven exact solution with the pair (lib/studies/exact_pounding_solver.hpp).
  ExactPoundingResult exact(double duration = 5.0) const {
    ExactPoundingOptions o;
    o.duration = duration;
    return ExactPoundingSolver::decayingSine(Md, Cd, Kd, iota, {{bN, gap, kc}}).Solve(o);
  }
};

}  // namespace abut::testing
