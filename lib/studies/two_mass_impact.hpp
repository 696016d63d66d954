#pragma once
// Two free masses meeting through a normal law: the impact test of a law's
// coefficient of restitution, contact time and peak force.
//
//   m1 moves at v0 > 0 towards m2 at rest; the gap is 0 at t = 0, so contact starts
//   at once. DOFs u1, u2 along the line of impact, no stiffness, no damping but the
//   law's own; one pair with approach u1 - u2 (b_N = (1, -1)); Newmark average
//   acceleration (no numerical dissipation: an undamped law gives e = 1 up to
//   the step error) with event location (lib/analysis/transient_analysis.hpp).
//
// Measured (measureImpact, one step dt): the contact lasts while the pair's normal force
// is positive: from t = 0 to the force's zero crossing, extrapolated linearly from the
// last two loaded samples (for a law allowing tension, materials/normal_law.hpp, whose
// dashpot pulls at the end: while the penetration d > 0, to its zero crossing, which
// event location puts at a step end); after it the masses fly apart at constant
// velocities v1', v2':
//   restitution  e = (v2' - v1') / v0
//   energy lost  m1 v0^2 / 2 - (m1 v1'^2 + m2 v2'^2) / 2          [kJ]
//   momentum     (m1 v1' + m2 v2') / (m1 v0) - 1                   (a check: ~ round-off)
//   peak force, max penetration: over the samples                  [kN, m]
//
// RunImpact chooses the step: dt0 = t_c,estimate / 200, t_c,estimate = pi sqrt(m_r / S_0)
// (S_0 the law's initial slope, m_r = m1 m2 / (m1 + m2)), runs at dt0, dt0/2, ... until
// two successive runs differ by less than `tolerance` relative in the restitution, the
// contact time and the peak force (e alone would stop an undamped law at once: e = 1 at
// any step); the result is that of the finest run, with estimated_error = |e(dt) - e(2 dt)|.
// Convergence is second order for a law whose force is continuous at the impact; a
// dashpot's force jumps to c v0 at t = 0, which the trapezoidal rule integrates from the
// acceleration before it: an O(dt) impulse error, so first order (the difference of the
// last two runs is then the error of the finest, not three times it).
#include <memory>
#include <vector>

#include "materials/normal_law.hpp"

namespace abut::inline studies {

struct ImpactMeasurement {
  double restitution = 0.0;
  double contact_time = 0.0;     // [s]
  double peak_force = 0.0;       // [kN]
  double max_penetration = 0.0;  // [m]
  double energy_lost = 0.0;      // [kJ]
  double momentum_error = 0.0;   // relative
  double v1_after = 0.0, v2_after = 0.0;  // [m/s]
  double dt = 0.0;               // [s]
};

struct ImpactOptions {
  double tolerance = 1e-4;  // relative change of e between the last two runs
  int max_halvings = 14;
  double initial_dt = 0.0;  // [s]; 0: t_c,estimate / 200
};

struct ImpactResult : ImpactMeasurement {
  double estimated_error = 0.0;  // |e(dt) - e(2 dt)|
  std::vector<double> dts;       // the steps run, coarsest first
  bool converged = false;
};

// The reduced mass m1 m2 / (m1 + m2) [t].
[[nodiscard]] inline double reducedMass(double m1, double m2) { return m1 * m2 / (m1 + m2); }
// pi sqrt(m_r / S_0) [s], S_0 the slope of the law's first segment (InputError if it is not > 0).
[[nodiscard]] double contactTimeEstimate(const materials::NormalLaw& law, double m1, double m2);

// One run at step dt (the law is cloned). InputError for m1, m2, v0 or dt not > 0 (finite);
// NumericalError when the masses are still in contact after 64 t_c,estimate.
ImpactMeasurement MeasureImpact(const materials::NormalLaw& law, double m1, double m2, double v0, double dt);
// Runs to the tolerance (above). Not converged within max_halvings: converged = false
// (the finest run is returned; the caller decides).
ImpactResult RunImpact(const materials::NormalLaw& law, double m1, double m2, double v0,
                       const ImpactOptions& options = {});

}  // namespace abut::studies
