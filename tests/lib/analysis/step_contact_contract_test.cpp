// The StepContact contract (tests/contracts/step_contact_contract.hpp) for
// ContactCoupling in each of its modes (one dense problem; by components, with
// and without lagging open pairs), and proof that each check can fail: a
// wrapper that breaks one promise at a time.
#include "tests/contracts/step_contact_contract.hpp"

#include <gtest/gtest-spi.h>

#include "contact/interface.hpp"
#include "contact/lcp_solver_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contracts {
namespace step_contact_contract_test {

// Two bodies of 3 DOFs each (A: 0-2, B: 3-5). Pair "crush": normal 0 - 3, tangent
// 1 - 4, the paper's crushing law with fracture memory and Coulomb friction, gap
// 2 mm; pair "lin": normal 2 - 5, linear, gap 1 mm. W = B^T K_hat^-1 B with a
// diagonal K_hat. z_closed: 1.2 mm penetration and 1 mm tangential motion in
// "crush", 0.5 mm in "lin" (3 z_closed goes past the fracture and slips).
struct Owned {
  contact::Interface iface{"AB", 6};
  std::unique_ptr<contact::LcpSolver> solver = contact::makeLcpSolver("lemke");
};

template <int ComponentColumns, bool VisitOpenPairs>
struct Coupling {
  static StepContactRig make() {
    auto owned = std::make_shared<Owned>();
    Vector bn1 = Vector::Zero(6), bn2 = Vector::Zero(6);
    Matrix bt1 = Matrix::Zero(6, 1);
    bn1[0] = 1, bn1[3] = -1, bt1(1, 0) = 1, bt1(4, 0) = -1, bn2[2] = 1, bn2[5] = -1;
    owned->iface.AddPair("crush", bn1, bt1, 0.002,
                         materials::PiecewiseLinearLaw::crushing(1125.0, 0.0006, 0.003, {.fracture_memory = true}).clone(),
                         std::make_unique<materials::CoulombFriction>(
                             materials::CoulombFriction::Options{.f = 0.4, .k_t = 1.875e6}));
    owned->iface.AddPair("lin", bn2, 0.001, std::make_unique<materials::LinearElasticLaw>(2e6));
    const SparseMatrix B = owned->iface.B();
    const Vector k_hat = (Vector(6) << 4e6, 5e6, 6e6, 3e6, 7e6, 8e6).finished();
    const SparseMatrix W = (B.transpose() * k_hat.cwiseInverse().asDiagonal() * B).pruned();
    StepContactRig rig;
    rig.contact = std::make_unique<ContactCoupling>(owned->iface, *owned->solver, contact::ContactProblem::Options{},
                                                    ContactCoupling::Options{.component_columns = ComponentColumns,
                                                                             .visit_open_pairs = VisitOpenPairs});
    rig.W = W;
    rig.z_open = Vector::Zero(3);
    rig.z_closed = (Vector(3) << 0.0032, 0.001, 0.0015).finished();
    rig.owner = owned;
    return rig;
  }
};
using Dense = Coupling<64, false>;
using ByComponents = Coupling<0, false>;
using ByComponentsVisitingOpenPairs = Coupling<0, true>;

using CouplingModes = ::testing::Types<Dense, ByComponents, ByComponentsVisitingOpenPairs>;
INSTANTIATE_TYPED_TEST_SUITE_P(ContactCoupling, StepContactContract, CouplingModes);

TEST(StepContactContract, TheRigsReallyUseEachMode) {
  EXPECT_FALSE(dynamic_cast<ContactCoupling&>(*Dense::make().contact).byComponents());
  EXPECT_TRUE(dynamic_cast<ContactCoupling&>(*ByComponents::make().contact).byComponents());
}

// ContactCoupling with one promise broken.
class Faulty final : public StepContact {
 public:
  enum class Fault { kNone, kForceWhenOpen, kCommitsOnSolve, kFlippedEvents, kDrifts };
  Faulty(StepContactRig inner, Fault f) : inner_(std::move(inner)), fault_(f) {}
  const StepContactResult& Solve(const Vector& z, const SparseMatrix& W, double t) override {
    result_ = inner_.contact->Solve(z, W, t);
    if (fault_ == Fault::kForceWhenOpen) result_.r.array() += 1e-12;
    if (fault_ == Fault::kCommitsOnSolve) inner_.contact->Commit();
    if (fault_ == Fault::kFlippedEvents) result_.event_functions = -result_.event_functions.array() - 1e-9;
    if (fault_ == Fault::kDrifts) result_.r *= 1.0 + 1e-9 * ++solves_;  // beyond round-off
    return result_;
  }
  void Commit() override { inner_.contact->Commit(); }
  void Revert() override { inner_.contact->Revert(); }
  const contact::InterfaceStatus& committedStatus() const override { return inner_.contact->committedStatus(); }
  const Vector& committedEventFunctions() const override { return inner_.contact->committedEventFunctions(); }
  int columns() const override { return inner_.contact->columns(); }

 private:
  StepContactRig inner_;
  Fault fault_;
  StepContactResult result_;
  int solves_ = 0;
};

StepContactRig faulty(Faulty::Fault f) {
  StepContactRig inner = Dense::make();
  StepContactRig rig{nullptr, nullptr, inner.W, inner.z_open, inner.z_closed};
  rig.contact = std::make_unique<Faulty>(std::move(inner), f);
  return rig;
}
using Fault = Faulty::Fault;

TEST(StepContactContractCanFail, TheWrapperWithoutFaultPasses) {
  auto rig = [] { return faulty(Fault::kNone); };
  { auto r = rig(); EXPECT_TRUE(step_contact::allOpenBeforeTheFirstStep(r)); }
  { auto r = rig(); EXPECT_TRUE(step_contact::noForceWhileOpen(r)); }
  { auto r = rig(); EXPECT_TRUE(step_contact::solveIsRepeatable(r)); }
  { auto r = rig(), f = rig(); EXPECT_TRUE(step_contact::revertDropsAndCommitKeeps(r, f)); }
  { auto r = rig(); EXPECT_TRUE(step_contact::eventSignsAreTheStatus(r)); }
}

TEST(StepContactContractCanFail, EachFaultIsCaught) {
  { auto r = faulty(Fault::kForceWhenOpen); EXPECT_FALSE(step_contact::noForceWhileOpen(r)); }
  {
    auto r = faulty(Fault::kForceWhenOpen);
    EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(step_contact::noForceWhileOpen(r)), "with every pair open");
  }
  { auto r = faulty(Fault::kCommitsOnSolve), f = faulty(Fault::kNone); EXPECT_FALSE(step_contact::revertDropsAndCommitKeeps(r, f)); }
  { auto r = faulty(Fault::kFlippedEvents); EXPECT_FALSE(step_contact::noForceWhileOpen(r)); }
  { auto r = faulty(Fault::kDrifts); EXPECT_FALSE(step_contact::solveIsRepeatable(r)); }
}

}  // namespace step_contact_contract_test
}  // namespace abut::contracts
