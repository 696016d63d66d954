#include "lib/studies/two_mass_impact.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "contact/interface.hpp"
#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/errors.hpp"

namespace abut::inline studies {

namespace {

void CheckPositive(const char* field, double x, const char* expected) {
  if (!(x > 0.0) || !std::isfinite(x)) throw InputError("<api>", field, fmt::format("{}", x), expected);
}

// The samples of the run: time, normal force, approach, velocities.
struct ImpactRecorder final : Recorder {
  std::vector<double> t, p, z, v1, v2;
  void Record(const StepSample& s) override {
    t.push_back(s.t);
    p.push_back((*s.r)(0));
    z.push_back((*s.z)(0));
    v1.push_back((*s.v)(0));
    v2.push_back((*s.v)(1));
  }
};

}  // namespace

double contactTimeEstimate(const materials::NormalLaw& law, double m1, double m2) {
  const auto& form = law.piecewise();
  const double s0 = form.numKinks() > 0 ? form.slope(0) : 0.0;
  if (!(s0 > 0.0))
    throw InputError("<api>", "law", law.name(), "a law whose first segment has a slope > 0 (an impact needs one)");
  return std::numbers::pi * std::sqrt(reducedMass(m1, m2) / s0);
}

ImpactMeasurement MeasureImpact(const materials::NormalLaw& law, double m1, double m2, double v0, double dt) {
  CheckPositive("m1", m1, "a mass > 0 [t]");
  CheckPositive("m2", m2, "a mass > 0 [t]");
  CheckPositive("v0", v0, "an approach speed > 0 [m/s]");
  CheckPositive("dt", dt, "a time step > 0 [s]");
  const double t_est = contactTimeEstimate(law, m1, m2);

  SparseMatrix M(2, 2), C(2, 2), K(2, 2);
  M.insert(0, 0) = m1;
  M.insert(1, 1) = m2;
  Vector b_n(2);
  b_n << 1.0, -1.0;
  Vector v_start(2);
  v_start << v0, 0.0;
  const auto solver = contact::makeLcpSolver("lemke");

  // A run long enough to see the separation; longer if it was not.
  for (double duration = 4.0 * t_est; duration <= 64.0 * t_est; duration *= 2.0) {
    contact::Interface iface("impact", 2);
    iface.AddPair("12", b_n, 0.0, law.clone());
    ContactCoupling coupling(iface, *solver);
    const SparseMatrix B = iface.B();
    auto integrator = integrators::makeIntegrator("newmark");
    const integrators::SecondOrderSystem system{&M, &C, &K};
    TransientOptions options;
    options.dt = dt;
    options.duration = duration;
    options.step_control = StepControl::kLocate;
    options.max_steps = 100'000'000;
    TransientAnalysis analysis(system, {{0, 1, "m1"}, {1, 1, "m2"}}, {}, B, &coupling, *integrator, options);
    analysis.SetInitialVelocity(v_start);
    ImpactRecorder rec;
    (void)analysis.Run(rec);

    // The last loaded sample; separated when the force is 0 after it and the masses move apart.
    std::size_t last = 0;
    for (std::size_t k = 0; k < rec.p.size(); ++k)
      if (rec.p[k] > 0.0) last = k;
    const std::size_t end = rec.p.size() - 1;
    if (last == end || rec.v2[end] - rec.v1[end] < 0.0 || rec.z[end] > 0.0) continue;  // not yet apart

    ImpactMeasurement m;
    m.dt = dt;
    m.v1_after = rec.v1[end];
    m.v2_after = rec.v2[end];
    m.restitution = (m.v2_after - m.v1_after) / v0;
    m.energy_lost = 0.5 * m1 * v0 * v0 - 0.5 * (m1 * m.v1_after * m.v1_after + m2 * m.v2_after * m.v2_after);
    m.momentum_error = (m1 * m.v1_after + m2 * m.v2_after) / (m1 * v0) - 1.0;
    m.peak_force = *std::max_element(rec.p.begin(), rec.p.end());
    m.max_penetration = *std::max_element(rec.z.begin(), rec.z.end());
    // The force's zero crossing after the last loaded sample, from the line through
    // the last two loaded samples, kept within the step that unloads.
    double t_end = rec.t[last];
    if (last > 0 && rec.p[last - 1] > rec.p[last]) {
      const double slope = (rec.p[last] - rec.p[last - 1]) / (rec.t[last] - rec.t[last - 1]);
      t_end = std::min(rec.t[last + 1], rec.t[last] - rec.p[last] / slope);
    }
    if (law.allowsTension()) {
      // The dashpot pulls at the end (p < 0): the contact lasts while d = z > 0, up to
      // its zero crossing (a step end, located), interpolated between the samples around it.
      std::size_t k = 0;
      for (std::size_t i = 0; i < rec.z.size(); ++i)
        if (rec.z[i] > 0.0) k = i;
      t_end = rec.t[k] + rec.z[k] * (rec.t[k + 1] - rec.t[k]) / (rec.z[k] - rec.z[k + 1]);
    }
    m.contact_time = t_end;
    return m;
  }
  throw NumericalError(fmt::format("the masses are still in contact after {:g} s (64 estimated contact times "
                                   "of {:g} s): the law does not let them go",
                                   64.0 * t_est, t_est));
}

ImpactResult RunImpact(const materials::NormalLaw& law, double m1, double m2, double v0, const ImpactOptions& options) {
  CheckPositive("m1", m1, "a mass > 0 [t]");
  CheckPositive("m2", m2, "a mass > 0 [t]");
  double dt = options.initial_dt > 0.0 ? options.initial_dt : contactTimeEstimate(law, m1, m2) / 200.0;
  ImpactResult result;
  ImpactMeasurement previous = MeasureImpact(law, m1, m2, v0, dt);
  result.dts.push_back(dt);
  for (int halving = 1; halving <= options.max_halvings; ++halving) {
    dt /= 2.0;
    const ImpactMeasurement finer = MeasureImpact(law, m1, m2, v0, dt);
    result.dts.push_back(dt);
    static_cast<ImpactMeasurement&>(result) = finer;
    result.estimated_error = std::abs(finer.restitution - previous.restitution);
    // e alone is not enough: an undamped law gives e = 1 at any step.
    const auto settled = [&](double a, double b) { return std::abs(a - b) < options.tolerance * std::abs(a); };
    if (settled(finer.restitution, previous.restitution) && settled(finer.contact_time, previous.contact_time) &&
        settled(finer.peak_force, previous.peak_force)) {
      result.converged = true;
      break;
    }
    previous = finer;
  }
  return result;
}

}  // namespace abut::studies
