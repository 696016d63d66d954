// StepContact (lib/analysis/step_contact.hpp): what the transient analysis may assume of
// any interface model, shown on a minimal model written here the way a user
// plugs one in: the defaults (no rate needed, no initial forces, event functions
// optional), and that the analysis tells a fixed-step run it needs no event
// functions while step control does.
#include "lib/analysis/step_contact.hpp"

#include <gtest/gtest.h>

#include "integrators/integrator_registry.hpp"
#include "lib/analysis/recorder.hpp"
#include "lib/analysis/transient_analysis.hpp"

namespace abut {
namespace step_contact_test {

// A one-column "interface" that never pushes (r = 0), recording what it is told.
class IdleContact final : public StepContact {
 public:
  const StepContactResult& Solve(const Vector& z_hat, const SparseMatrix&, double) override {
    ++solves;
    result_.r = Vector::Zero(z_hat.size());
    result_.status = {contact::PairStatus{}};
    result_.event_functions = -Vector::Ones(1);
    return result_;
  }
  void Commit() override { committed_ = result_; }
  void Revert() override {}
  const contact::InterfaceStatus& committedStatus() const override { return committed_.status; }
  const Vector& committedEventFunctions() const override { return committed_.event_functions; }
  int columns() const override { return 1; }
  void SetEventFunctionsWanted(bool wanted) override { wants_events = wanted ? 1 : 0; }

  int solves = 0;
  int wants_events = -1;  // not told yet

 private:
  StepContactResult result_, committed_{Vector::Zero(1), {contact::PairStatus{}}, -Vector::Ones(1), 0, 0, {}};
};

struct NoRecorder final : Recorder {
  void Record(const StepSample&) override {}
};

TEST(StepContact, DefaultsNeedNoRateAndCarryNoInitialForce) {
  IdleContact c;
  EXPECT_FALSE(c.needsRate());
  EXPECT_EQ(c.InitialForces(Vector::Constant(1, 0.3)), Vector::Zero(1));
  c.SetRate(1.0, Vector::Zero(1));  // a no-op for a model without damping
}

TEST(StepContact, TheAnalysisSaysWhetherEventFunctionsAreNeeded) {
  // One DOF, m = 1 t, k = 100 kN/m, b = 1: the model is asked every step.
  const SparseMatrix M = Matrix::Identity(1, 1).sparseView(), K = (100.0 * Matrix::Identity(1, 1)).sparseView();
  const SparseMatrix B = Matrix::Identity(1, 1).sparseView();
  const integrators::SecondOrderSystem sys{&M, nullptr, &K};
  for (const auto control : {StepControl::kAccept, StepControl::kLocate}) {
    IdleContact c;
    auto integ = integrators::makeIntegrator("newmark");
    TransientAnalysis analysis(sys, {{0, 1, "A"}}, {{[](double t) { return t < 0.1 ? 1.0 : 0.0; }, Vector::Ones(1)}},
                               B, &c, *integ, {.dt = 0.01, .duration = 0.2, .step_control = control});
    EXPECT_EQ(c.wants_events, control == StepControl::kLocate ? 1 : 0);
    NoRecorder rec;
    const TransientStatistics st = analysis.Run(rec);
    EXPECT_EQ(st.steps, 20);
    EXPECT_GE(c.solves, 20);
  }
}

}  // namespace step_contact_test
}  // namespace abut
