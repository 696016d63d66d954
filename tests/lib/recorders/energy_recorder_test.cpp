// The energy balance of the two pounding oscillators (elastic contact): the
// balance error is the integrator's, so it must shrink at second order with dt.
#include "lib/recorders/energy_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace energy_recorder_test {

struct Balance {
  double max_error, max_energy, damping, input;
};

Balance run(double dt, bool damped, const std::string& integrator) {
  const testing::TwoOscillators o(damped);
  const SparseMatrix &M = o.M, &C = o.C, &K = o.K;
  contact::Interface iface("AB", 2);
  iface.AddPair("p", o.bN, o.gap, std::make_unique<materials::LinearElasticLaw>(o.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator(integrator);
  TransientAnalysis analysis({&M, &C, &K}, {{0, 1, "A"}, {1, 1, "B"}},
                             {{testing::paperGroundAcc, o.iota}}, B, &coupling,
                             *integ, {.dt = dt, .duration = 2.0, .step_control = StepControl::kLocate});
  EnergyRecorder energy(M, C, K, {Vector::Ones(2)}, B);
  (void)analysis.Run(energy);
  return {energy.maxError(), energy.maxEnergy(), energy.current().damping, energy.current().input};
}

TEST(EnergyRecorder, ElasticPoundingBalanceErrorShrinksAtSecondOrder) {
  for (bool damped : {false, true}) {
    const Balance b1 = run(4e-4, damped, "newmark"), b2 = run(2e-4, damped, "newmark"),
                  b3 = run(1e-4, damped, "newmark");
    // Trapezoidal power integrals and the scheme are both O(dt^2).
    EXPECT_GT(std::log2(b1.max_error / b3.max_error) / 2.0, 1.7) << "damped " << damped;
    EXPECT_LT(b2.max_error, b1.max_error);
    EXPECT_LT(b3.max_error / b3.max_energy, 1e-3) << "damped " << damped;
    if (damped) {
      EXPECT_GT(b3.damping, 0.0);
    } else {
      EXPECT_EQ(b3.damping, 0.0);
    }
  }
}

TEST(EnergyRecorder, HouboltDissipationShowsAsBalanceError) {
  // Houbolt dissipates: its balance error is larger than Newmark's at the same dt
  // (period elongation and amplitude decay of the accuracy tables), and shrinks with dt.
  const Balance h1 = run(4e-4, false, "houbolt"), h2 = run(1e-4, false, "houbolt");
  const Balance n1 = run(4e-4, false, "newmark");
  EXPECT_GT(h1.max_error, n1.max_error);
  EXPECT_LT(h2.max_error, h1.max_error / 4.0);
}

}  // namespace energy_recorder_test
}  // namespace abut
