#pragma once
// The contract every analysis::StepContact (lib/analysis/step_contact.hpp)
// passes, as a typed, parameterised GoogleTest suite that a user's own interface
// model can instantiate. A case builds a rig: the model, a compliance W it is
// well posed with, and free kinematics at which every pair is open and at which
// some pair is in contact:
//
//   struct MyContactCase {
//     static abut::contracts::StepContactRig make();
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, StepContactContract, ::testing::Types<MyContactCase>);
//
// (in namespace abut::contracts). What the transient analysis relies on:
//  * before the first step the committed state is all open: every event function
//    negative, the status that of an open interface;
//  * no force while every pair is open: r = 0 exactly, no event function positive,
//    the open status; no initial force at open kinematics;
//  * Solve() is a function of the committed state, z_hat and W: solved again
//    without a commit (event location re-solves a step) it gives the same status
//    and, to round-off (1e-12 of the largest entry), the same forces and event
//    functions (ContactCoupling's LCP warm start is the last trial's active set,
//    so a re-solve may differ in the last bits);
//  * Revert() drops the last Solve() (the committed state and the next Solve()
//    are as if it never happened); Commit() makes it the committed state;
//  * the event functions' signs are the status: along a path of kinematics the
//    status changes exactly where the pattern {phi_i > 0} changes.
// Each check is a predicate (::testing::AssertionResult), so a test can show that
// a broken model fails it (tests/lib/analysis/step_contact_contract_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "lib/analysis/step_contact.hpp"

namespace abut::contracts {

struct StepContactRig {
  std::shared_ptr<void> owner;            // keeps alive what `contact` refers to (interface, solver)
  std::unique_ptr<StepContact> contact;
  SparseMatrix W;                         // columns() x columns(), symmetric positive definite
  Vector z_open;                          // free kinematics with every pair open
  Vector z_closed;                        // free kinematics with some pair in contact
};

namespace step_contact {

// The result as plain values (Solve() returns a reference to the model's storage).
struct Outcome {
  Vector r, phi;
  contact::InterfaceStatus status;
  bool operator==(const Outcome& o) const { return r == o.r && phi == o.phi && status == o.status; }
};
inline Outcome solve(StepContact& c, const Vector& z, const SparseMatrix& W, double t = 0.1) {
  const StepContactResult& res = c.Solve(z, W, t);
  return {res.r, res.event_functions, res.status};
}
// The same status and, up to round-off, the same forces and event functions:
// a re-solve may take another pivot path (the LCP solver's warm start is the last
// trial's active set), so equal only to a few ulps of the largest entry.
inline bool same(const Outcome& a, const Outcome& b) {
  auto near = [](const Vector& x, const Vector& y) {
    if (x.size() != y.size()) return false;
    if (x.size() == 0) return true;
    const double scale = std::max(x.cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff());
    return (x - y).cwiseAbs().maxCoeff() <= 1e-12 * scale;
  };
  return a.status == b.status && near(a.r, b.r) && near(a.phi, b.phi);
}
inline Outcome committed(const StepContact& c) {
  return {Vector(), c.committedEventFunctions(), c.committedStatus()};
}
inline std::vector<char> signs(const Vector& phi) {
  std::vector<char> s;
  for (Eigen::Index i = 0; i < phi.size(); ++i) s.push_back(phi[i] > 0.0);
  return s;
}

inline ::testing::AssertionResult allOpenBeforeTheFirstStep(StepContactRig& rig) {
  StepContact& c = *rig.contact;
  if (c.columns() != rig.W.rows()) return ::testing::AssertionFailure() << "columns() = " << c.columns() << ", W is " << rig.W.rows();
  const Vector& phi = c.committedEventFunctions();
  for (Eigen::Index i = 0; i < phi.size(); ++i)
    if (!(phi[i] < 0.0)) return ::testing::AssertionFailure() << "committed event function " << i << " = " << phi[i] << " before the first step";
  const contact::InterfaceStatus before = c.committedStatus();
  const Outcome open = solve(c, rig.z_open, rig.W);
  if (open.status != before) return ::testing::AssertionFailure() << "the initial status is not the all-open one";
  if (open.phi.size() != phi.size()) return ::testing::AssertionFailure() << open.phi.size() << " event functions, " << phi.size() << " committed";
  c.Revert();
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult noForceWhileOpen(StepContactRig& rig) {
  StepContact& c = *rig.contact;
  const contact::InterfaceStatus open_status = c.committedStatus();
  if (c.InitialForces(rig.z_open) != Vector::Zero(c.columns())) return ::testing::AssertionFailure() << "initial force at open kinematics";
  for (int step = 0; step < 3; ++step) {  // fresh, and after commits of open steps
    const Outcome o = solve(c, rig.z_open, rig.W, 0.1 * step);
    if (o.r.size() != c.columns() || o.r != Vector::Zero(c.columns()))
      return ::testing::AssertionFailure() << "r = " << o.r.transpose() << " with every pair open";
    for (Eigen::Index i = 0; i < o.phi.size(); ++i)
      if (o.phi[i] > 0.0) return ::testing::AssertionFailure() << "event function " << i << " = " << o.phi[i] << " > 0 while open";
    if (o.status != open_status) return ::testing::AssertionFailure() << "status changed while open";
    c.Commit();
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult solveIsRepeatable(StepContactRig& rig) {
  StepContact& c = *rig.contact;
  const Outcome a = solve(c, rig.z_closed, rig.W), b = solve(c, rig.z_closed, rig.W);
  if (!same(a, b)) return ::testing::AssertionFailure() << "a second Solve() of the same step differs: r " << a.r.transpose() << " / " << b.r.transpose();
  if (!a.r.allFinite() || a.r.isZero(0.0)) return ::testing::AssertionFailure() << "no finite contact force at z_closed: " << a.r.transpose();
  if ((a.phi.array() > 0.0).count() == 0) return ::testing::AssertionFailure() << "no positive event function in contact";
  return ::testing::AssertionSuccess();
}

// `fresh` is a second rig from the same case: what an untouched model answers.
inline ::testing::AssertionResult revertDropsAndCommitKeeps(StepContactRig& rig, StepContactRig& fresh) {
  StepContact& c = *rig.contact;
  const Outcome before = committed(c);
  const Outcome deep = solve(c, 3.0 * rig.z_closed, rig.W);  // far in (past fracture, slipping)
  c.Revert();
  if (!(committed(c) == before)) return ::testing::AssertionFailure() << "Revert() changed the committed state";
  const Outcome again = solve(c, rig.z_closed, rig.W), untouched = solve(*fresh.contact, rig.z_closed, rig.W);
  if (!same(again, untouched))
    return ::testing::AssertionFailure() << "after Revert() the next Solve() differs from an untouched model's: r "
                                         << again.r.transpose() << " / " << untouched.r.transpose();
  c.Commit();
  const Outcome now = committed(c);
  if (now.status != again.status || now.phi != again.phi) return ::testing::AssertionFailure() << "Commit() did not keep the last Solve()";
  (void)deep;
  return ::testing::AssertionSuccess();
}

// Along z(s) = s z_closed2, s in [0, 1] (z_closed2 = 3 z_closed: through kinks and
// slip), each point solved from the same committed state and reverted.
inline ::testing::AssertionResult eventSignsAreTheStatus(StepContactRig& rig) {
  StepContact& c = *rig.contact;
  std::vector<Outcome> path;
  const int n = 60;
  for (int k = 0; k <= n; ++k) {
    path.push_back(solve(c, rig.z_open + (3.0 * rig.z_closed - rig.z_open) * (static_cast<double>(k) / n), rig.W));
    c.Revert();
  }
  int changes = 0;
  for (int k = 1; k <= n; ++k) {
    const bool status_changed = path[k].status != path[k - 1].status;
    const bool signs_changed = signs(path[k].phi) != signs(path[k - 1].phi);
    changes += status_changed;
    if (status_changed != signs_changed)
      return ::testing::AssertionFailure() << "at s = " << static_cast<double>(k) / n << " the status "
                                           << (status_changed ? "changed" : "stayed") << " but the event-function signs "
                                           << (signs_changed ? "changed" : "stayed");
  }
  if (changes == 0) return ::testing::AssertionFailure() << "the path never changed the status (a weak rig)";
  return ::testing::AssertionSuccess();
}

}  // namespace step_contact

template <class Case>
class StepContactContract : public ::testing::Test {
 protected:
  StepContactRig rig = Case::make();
};

TYPED_TEST_SUITE_P(StepContactContract);

TYPED_TEST_P(StepContactContract, AllOpenBeforeTheFirstStep) { EXPECT_TRUE(step_contact::allOpenBeforeTheFirstStep(this->rig)); }
TYPED_TEST_P(StepContactContract, NoForceWhileEveryPairIsOpen) { EXPECT_TRUE(step_contact::noForceWhileOpen(this->rig)); }
TYPED_TEST_P(StepContactContract, SolveIsRepeatable) { EXPECT_TRUE(step_contact::solveIsRepeatable(this->rig)); }
TYPED_TEST_P(StepContactContract, RevertDropsAndCommitKeeps) {
  StepContactRig fresh = TypeParam::make();
  EXPECT_TRUE(step_contact::revertDropsAndCommitKeeps(this->rig, fresh));
}
TYPED_TEST_P(StepContactContract, EventFunctionSignsAreTheStatus) { EXPECT_TRUE(step_contact::eventSignsAreTheStatus(this->rig)); }

REGISTER_TYPED_TEST_SUITE_P(StepContactContract, AllOpenBeforeTheFirstStep, NoForceWhileEveryPairIsOpen,
                            SolveIsRepeatable, RevertDropsAndCommitKeeps, EventFunctionSignsAreTheStatus);

}  // namespace abut::contracts
