// The TransientIntegrator contract (tests/contracts/transient_integrator_contract.hpp)
// for every scheme of the factory, with its traits
// (tests/integrators/builtin_integrator_cases.hpp), and proof that the
// trait-dependent checks can fail: backward Euler (first order, dissipative,
// unconditionally stable) claiming the traits of average acceleration, and a
// scheme whose SetHistory() forgets part of the state.
#include <gtest/gtest-spi.h>

#include <set>

#include "tests/integrators/builtin_integrator_cases.hpp"

namespace abut::contracts {
namespace transient_integrator_test {

using integrators::EffectiveCoefficients;
using integrators::TransientIntegrator;
using namespace abut::integrators::testing;

INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, TransientIntegratorContract, BuiltInSchemes);

// A scheme added to the factory without a case (and traits) fails here.
TEST(TransientIntegratorContractCoverage, EverySchemeByNameIsInstantiated) {
  std::set<std::string> covered;
  for (const SchemeTraits& t : builtInSchemes()) covered.insert(t.name);
  for (const std::string& name : integrators::integratorNames()) EXPECT_TRUE(covered.count(name)) << name;
}

// Backward Euler on M u'' + C u' + K u = f: v_{n+1} = (u_{n+1} - u_n)/dt,
// a_{n+1} = (v_{n+1} - v_n)/dt, so K_hat = M/dt^2 + C/dt + K. First order and
// strongly dissipative. `forget_velocity`: SetHistory() drops v_n.
class BackwardEuler final : public TransientIntegrator {
 public:
  explicit BackwardEuler(bool forget_velocity = false) : forget_(forget_velocity) {}
  std::string name() const override { return "backward-euler"; }

 private:
  void DoStart(const Vector&) override {}
  EffectiveCoefficients doCoefficients(double dt) const override { return {1.0 / (dt * dt), 1.0 / dt}; }
  void DoFormEffectiveLoad(double dt, const Vector& f, Vector& rhs) const override {
    const Vector& u = state_.u;
    const Vector& v = state_.v;
    rhs = f + *system().M * Vector((u + dt * v) / (dt * dt));
    AddDampingTimes(1.0 / dt, u, rhs);
  }
  void DoCommit(double dt, const Vector& u, const Vector&) override {
    const Vector v = (u - state_.u) / dt;
    state_.a = (v - state_.v) / dt;
    state_.v = v;
    state_.u = u;
  }
  void DoFormVelocityAt(double dt, const Vector& u, Vector& v) const override { v = (u - state_.u) / dt; }
  int doHistorySize() const override { return 2; }
  Matrix doHistory() const override {
    Matrix h(state_.u.size(), 2);
    h << state_.u, state_.v;
    return h;
  }
  void DoSetHistory(const Matrix& h, double) override {
    state_.u = h.col(0);
    state_.v = forget_ ? Vector(Vector::Zero(h.rows())) : Vector(h.col(1));
  }
  bool forget_;
};

const auto kEuler = [] { return std::unique_ptr<TransientIntegrator>(std::make_unique<BackwardEuler>()); };

// (Its order is not checked here: at dt/T = 1/40 .. 1/160 the first-order
// amplitude error omega^2 dt t / 2 is not yet small, so the observed order is ~0.7.)
TEST(TransientIntegratorContractCanFail, BackwardEulerPassesWithItsOwnTraits) {
  EXPECT_TRUE(integrator::spectralRadiusAsStated(kEuler, true, kUnconditionallyStable));
  EXPECT_TRUE(integrator::restartContinuesTheTrajectory(kEuler, 0));
  EXPECT_TRUE(integrator::longRunsAsStated(kEuler, true, kUnconditionallyStable, 2000));
}

TEST(TransientIntegratorContractCanFail, BackwardEulerFailsTheTraitsOfAverageAcceleration) {
  EXPECT_FALSE(integrator::convergesAtOrder(kEuler, 2));
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(integrator::convergesAtOrder(kEuler, 2)), "stated 2");
  EXPECT_FALSE(integrator::spectralRadiusAsStated(kEuler, false, kUnconditionallyStable));
  EXPECT_FALSE(integrator::longRunsAsStated(kEuler, false, kUnconditionallyStable, 2000));
  // Claimed conditionally stable: it does not blow up past the "limit".
  EXPECT_FALSE(integrator::spectralRadiusAsStated(kEuler, true, 0.5));
  EXPECT_FALSE(integrator::longRunsAsStated(kEuler, true, 0.5, 2000));
}

TEST(TransientIntegratorContractCanFail, ARestartThatForgetsTheVelocity) {
  const auto forgetful = [] { return std::unique_ptr<TransientIntegrator>(std::make_unique<BackwardEuler>(true)); };
  EXPECT_FALSE(integrator::restartContinuesTheTrajectory(forgetful, 0));
}

}  // namespace transient_integrator_test
}  // namespace abut::contracts
