// The transient analysis with an interface: two pounding oscillators against the
// event-driven exact solution (lib/studies/exact_pounding_solver.hpp), with and without event
// location.
#include "lib/analysis/contact_coupling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace contact_coupling_test {

using testing::paperGroundAcc;
// tests/support/two_oscillators.hpp, variant D (5 % mass-proportional damping) by default.
using PoundingScene = testing::TwoOscillators;

struct RunResult {
  double peak_uA, peak_uB, peak_force, peak_force_time;
  TransientStatistics stats;
};

RunResult run(const PoundingScene& s, const std::string& integrator, double dt, StepControl control,
              PeakEstimate peaks = PeakEstimate::kInterpolated) {
  contact::Interface iface("AB", 2);
  iface.AddPair("p", s.bN, s.gap, std::make_unique<materials::LinearElasticLaw>(s.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys{&s.M, &s.C, &s.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, Vector::Ones(2)}}, B, &coupling,
                             *integ, {.dt = dt, .duration = 5.0, .step_control = control});
  Vector ea(2), eb(2);
  ea << 1, 0;
  eb << 0, 1;
  EnvelopeRecorder env({ResponseQuantity::linear("uA", "m", ea), ResponseQuantity::linear("uB", "m", eb),
                        ResponseQuantity::interfaceForce("N", 0)},
                       peaks);
  const auto stats = analysis.Run(env);
  return {env["uA"].peak, env["uB"].peak, env["N"].peak, env["N"].time, stats};
}

TEST(ContactCoupling, PoundingConvergesToTheExactSolutionAtSecondOrder) {
  const PoundingScene s;
  const auto exact = s.exact();
  for (auto peaks : {PeakEstimate::kSampled, PeakEstimate::kInterpolated})
    for (auto control : {StepControl::kAccept, StepControl::kLocate}) {
      std::vector<double> err;
      for (double dt : {1e-3, 5e-4, 2.5e-4, 1.25e-4}) {
        const RunResult r = run(s, "newmark", dt, control, peaks);
        err.push_back(std::abs(r.peak_force - exact.peak_force[0]) / exact.peak_force[0]);
      }
      // Sampled at the step ends, the peak force's error is mostly the sampling's,
      // O(dt^2) in both modes (measured over three halvings: 1.99 fixed, 2.27
      // located; single halvings 1.5 - 2.8 as the grid phase of the peak changes).
      // Interpolated (O(dt^3)), what is left is the integration's error: second
      // order with located events, but only first order (measured 1.3, from 6x
      // smaller errors at 1 ms) when the impacts fall inside the steps.
      const bool located = control == StepControl::kLocate;
      const double order = std::log2(err.front() / err.back()) / 3.0;
      const double least = peaks == PeakEstimate::kSampled || located ? 1.8 : 1.0;
      EXPECT_GT(order, least) << "control " << int(control) << " peaks " << int(peaks);
      EXPECT_LT(err.back(), peaks == PeakEstimate::kSampled ? 3e-5 : 1.5e-5) << "control " << int(control);
      if (peaks == PeakEstimate::kInterpolated) EXPECT_LT(err.front(), located ? 2e-4 : 3e-4);
    }
}

// Records the first time the interface force is positive.
struct FirstImpact final : Recorder {
  double t = -1.0;
  void Record(const StepSample& s) override {
    if (t < 0 && s.r && s.r->size() > 0 && (*s.r)(0) > 0.0) t = s.t;
  }
};

double firstImpact(const PoundingScene& s, double dt, StepControl control) {
  contact::Interface iface("AB", 2);
  iface.AddPair("p", s.bN, s.gap, std::make_unique<materials::LinearElasticLaw>(s.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator("houbolt");
  const integrators::SecondOrderSystem sys{&s.M, &s.C, &s.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{paperGroundAcc, Vector::Ones(2)}}, B, &coupling,
                             *integ, {.dt = dt, .duration = 0.5, .step_control = control});
  FirstImpact first;
  (void)analysis.Run(first);
  return first.t;
}

TEST(ContactCoupling, EventLocationFindsTheImpactInstant) {
  const PoundingScene s;
  const double exact = s.exact().events.front().t;
  // Fixed steps see the impact at the first grid point after it.
  const double dt = 2e-3;
  const double fixed = firstImpact(s, dt, StepControl::kAccept);
  EXPECT_GT(fixed, exact);
  EXPECT_LE(fixed, exact + dt + 1e-12);
  // Located, the remaining error is the phase error of the integrator's free
  // motion before the impact, O(dt^2): it drops ~4x per halving (measured
  // 1.6e-4 s at dt = 2 ms with Houbolt, whose period elongation is large).
  const double e1 = std::abs(firstImpact(s, dt, StepControl::kLocate) - exact);
  const double e2 = std::abs(firstImpact(s, dt / 2, StepControl::kLocate) - exact);
  const double e3 = std::abs(firstImpact(s, dt / 4, StepControl::kLocate) - exact);
  EXPECT_LT(e1, 2e-4);
  EXPECT_GT(std::log2(e1 / e3) / 2.0, 1.8);
  EXPECT_LT(e2, e1);
}

TEST(ContactCoupling, PeaksOfBothBuildingsMatchExact) {
  const PoundingScene s;
  const auto exact = s.exact();
  const RunResult r = run(s, "houbolt", 2.5e-4, StepControl::kLocate);
  EXPECT_NEAR(r.peak_uA, exact.peak_abs_u(0), 1e-3 * exact.peak_abs_u(0));
  EXPECT_NEAR(r.peak_uB, exact.peak_abs_u(1), 1e-3 * exact.peak_abs_u(1));
  EXPECT_NEAR(r.peak_force_time, exact.peak_force_time[0], 1e-3);
}

}  // namespace contact_coupling_test
}  // namespace abut

namespace abut {
namespace contact_coupling_test {

// Component mode keeps each component's W block while the compliance id stays the
// same. The id holds for one Solve() only: a later Solve() with another W and no
// id must use that W (not the cached block), as a coupling that never saw an id.
TEST(ContactCoupling, ComplianceIdHoldsForOneSolveOnly) {
  const auto build = [](contact::Interface& iface) {
    for (int j = 0; j < 2; ++j) {
      Vector bN = Vector::Zero(3);
      bN[j] = 1.0, bN[j + 1] = -1.0;
      iface.AddPair(fmt::format("p{}", j), bN, 0.0, std::make_unique<materials::LinearElasticLaw>(1e3));
    }
  };
  Matrix W1(2, 2), W2(2, 2);
  W1 << 2e-3, -1e-3, -1e-3, 2e-3;
  W2 << 5e-3, -2e-3, -2e-3, 4e-3;
  const SparseMatrix S1 = W1.sparseView(), S2 = W2.sparseView();
  Vector z(2);
  z << 0.01, 0.02;  // both pairs penetrate freely
  const auto solver = contact::makeLcpSolver("lemke");
  contact::Interface a("a", 3), b("b", 3);
  build(a), build(b);
  ContactCoupling with_ids(a, *solver, {}, {.component_columns = 0});
  ContactCoupling without(b, *solver, {}, {.component_columns = 0});
  ASSERT_TRUE(with_ids.byComponents());
  with_ids.SetComplianceId(7);
  const Vector r1 = with_ids.Solve(z, S1, 0.001).r;
  EXPECT_EQ(r1, without.Solve(z, S1, 0.001).r);
  with_ids.Revert(), without.Revert();
  const Vector r2 = with_ids.Solve(z, S2, 0.001).r;  // no id: W2 must be used
  EXPECT_EQ(r2, without.Solve(z, S2, 0.001).r);
  EXPECT_GT((r2 - r1).norm(), 1e-3 * r1.norm());  // W2 does give other forces
}

}  // namespace contact_coupling_test
}  // namespace abut

namespace abut {
namespace contact_coupling_test {

// Component mode reverts only the pairs its trial visited. Solve, Revert, Solve
// and Commit must leave the laws as Solve and Commit alone does: the next steps
// agree (friction: the committed slips are what they carry over). To round-off
// only: the dropped trial leaves its active set for reuse, so the LCPs may be
// solved along another pivot path.
TEST(ContactCoupling, RevertInComponentModeLeavesTheCommittedState) {
  const auto build = [](contact::Interface& iface) {
    for (int j = 0; j < 3; ++j) {
      SparseVector bN(4);
      bN.insert(j) = 1.0, bN.insert(j + 1) = -1.0;
      SparseMatrix bT(4, 1);
      bT.insert(j, 0) = 0.5;
      materials::CoulombFriction::Options fo;
      fo.f = 0.3;
      fo.k_t = 1e3;
      iface.AddPair(fmt::format("p{}", j), bN, bT, 0.0, std::make_unique<materials::LinearElasticLaw>(1e3),
                    std::make_unique<materials::CoulombFriction>(fo));
    }
  };
  Matrix W = Matrix::Identity(6, 6) * 2e-3;
  W(0, 2) = W(2, 0) = -5e-4;  // pairs 0 and 1 coupled, pair 2 alone
  const SparseMatrix S = W.sparseView();
  const auto solver = contact::makeLcpSolver("lemke");
  contact::Interface a("a", 4), b("b", 4);
  build(a), build(b);
  ContactCoupling reverted(a, *solver, {}, {.component_columns = 0});
  ContactCoupling direct(b, *solver, {}, {.component_columns = 0});
  std::vector<Vector> zs;
  for (int k = 0; k < 12; ++k) {  // contact comes and goes, with sliding
    Vector z(6);
    z << 0.01 * std::sin(0.7 * k), 0.004 * k, 0.008 * std::cos(0.9 * k), -0.003 * k, -0.002 + 0.001 * k,
        0.002 * std::sin(1.3 * k);
    zs.push_back(z);
  }
  int contact_steps = 0;
  for (std::size_t k = 0; k < zs.size(); ++k) {
    (void)reverted.Solve(zs[(k + 5) % zs.size()], S, 0.0);  // a trial that is dropped
    reverted.Revert();
    const Vector ra = reverted.Solve(zs[k], S, 0.0).r;
    const Vector rb = direct.Solve(zs[k], S, 0.0).r;
    EXPECT_LE((ra - rb).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, rb.lpNorm<Eigen::Infinity>())) << k;
    contact_steps += rb.cwiseAbs().maxCoeff() > 0.0;
    reverted.Commit(), direct.Commit();
  }
  EXPECT_GT(contact_steps, 4);
}

}  // namespace contact_coupling_test
}  // namespace abut
