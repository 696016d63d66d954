#pragma once
// The contract every materials::NormalLaw (materials/normal_law.hpp) passes, as a
// typed, parameterised GoogleTest suite that a user's own law can instantiate:
//
//   struct MyLawCase {
//     static std::unique_ptr<abut::materials::NormalLaw> make() { return std::make_unique<MyLaw>(...); }
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, NormalLawContract, ::testing::Types<MyLawCase>);
//
// (in namespace abut::contracts). What normal_law.hpp promises and the contact
// problem relies on:
//  * no tension and no force while open: p(d) = 0 for d <= 0, p >= 0 for d > 0;
//  * force(d) IS the piecewise form (1): kinks from d_0 = 0, strictly increasing,
//    one slope change each, p(d) = sum k_i max(0, d - d_i) (recomputed here);
//  * non-finite penetrations are rejected (InputError);
//  * clone() keeps parameters and state, and the copy is independent;
//  * hasDamping() is a property of the law (the same in every state) and true if
//    dampingCoefficient() > 0 in any reachable state (the coupling asks it at set-up);
//  * trial / commit / revert: piecewise(), force() and broken() describe the
//    committed state only; Commit() accepts the trial, Revert() drops it;
//  * an open pair (d <= 0) never changes the state (ContactCoupling does not visit
//    open pairs of large undamped interfaces), except that a law with damping
//    (hasDamping()) may, on its first open commit, return dampingCoefficient() to its
//    value at rest (the fresh law's): a penetration-dependent dashpot forgets the
//    penetration (damped interfaces are solved whole, every pair visited every step);
//    further open steps change nothing;
//  * allowsTension() is a property of the law (the same in every state, also in a
//    clone), and a law that allows tension is a linear spring (one kink at d = 0 with a
//    slope > 0) in every unbroken state: the contact problem eliminates its force as
//    S_0 d + c_n zdot_N (contact/contact_problem.hpp).
// The law is driven through the penetrations probes(law): its kinks, points
// between and around them, and up to twice the last kink (at least 1 mm), so
// that memory such as fracture is reached. Each check is a predicate
// (::testing::AssertionResult), so a test can show that a broken law fails it
// (tests/materials/normal_law_contract_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "lib/core/errors.hpp"
#include "materials/normal_law.hpp"

namespace abut::contracts {
namespace normal_law {

using materials::NormalLaw;
using materials::PiecewiseLinearForm;

// Positive penetrations that visit every segment of the committed form of `law`:
// each kink, the midpoints between kinks, just past each kink, and beyond the
// last one up to twice it (at least 1 mm: a one-kink law has no length scale).
inline std::vector<double> probes(const NormalLaw& law) {
  const std::vector<double>& k = law.piecewise().kinks;
  const double far = std::max(1e-3, 2.0 * (k.empty() ? 0.0 : k.back()));
  std::vector<double> d;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const double next = i + 1 < k.size() ? k[i + 1] : far;
    for (double f : {1e-6, 0.25, 0.5, 0.999}) d.push_back(k[i] + f * (next - k[i]));
    if (k[i] > 0.0) d.push_back(k[i]);
  }
  d.push_back(far);
  d.push_back(10.0 * far);
  std::sort(d.begin(), d.end());
  return d;
}

inline std::vector<double> openPenetrations() { return {0.0, -0.0, -1e-12, -1e-6, -1e-3, -0.1, -1.0, -1e6}; }

// What can be observed of a law's state, compared bit for bit.
struct Snapshot {
  std::vector<double> kinks, slope_changes, forces;
  bool broken = false, trial_broken = false;
  double damping = 0.0;
  bool operator==(const Snapshot&) const = default;
};

inline Snapshot snapshot(const NormalLaw& law, const std::vector<double>& at) {
  Snapshot s{law.piecewise().kinks, law.piecewise().slope_changes, {}, law.broken(), law.trialBroken(),
             law.dampingCoefficient()};
  for (double d : at) s.forces.push_back(law.force(d));
  return s;
}

inline ::testing::AssertionResult differs(const char* what, const Snapshot& a, const Snapshot& b) {
  auto out = ::testing::AssertionFailure() << what << ": ";
  if (a.kinks != b.kinks || a.slope_changes != b.slope_changes) out << "the piecewise form changed; ";
  if (a.broken != b.broken) out << "broken() " << a.broken << " -> " << b.broken << "; ";
  if (a.trial_broken != b.trial_broken) out << "trialBroken() " << a.trial_broken << " -> " << b.trial_broken << "; ";
  if (a.damping != b.damping) out << "damping " << a.damping << " -> " << b.damping << "; ";
  if (a.forces != b.forces) out << "force(d) changed; ";
  return out;
}

// Committed states a law can be in: fresh, and after the probes committed in turn
// (deepest last, e.g. broken), kept at up to 8 points of that path (the cost of
// the checks grows with states x probes x kinks).
template <class Make>
std::vector<std::unique_ptr<NormalLaw>> reachableStates(Make make) {
  std::vector<std::unique_ptr<NormalLaw>> laws;
  laws.push_back(make());
  auto walker = make();
  const std::vector<double> path = probes(*walker);
  const std::size_t every = std::max<std::size_t>(1, path.size() / 7);
  for (std::size_t i = 0; i < path.size(); ++i) {
    walker->SetTrialPenetration(path[i]);
    walker->Commit();
    if ((i + 1) % every == 0 || i + 1 == path.size()) laws.push_back(walker->clone());
  }
  return laws;
}

// The rounding of the sum (1) at d: m + 1 ulps of sum_i |k_i max(0, d - d_i)|.
inline double roundingOfTheForm(const PiecewiseLinearForm& f, double d) {
  double scale = 0.0;
  for (std::size_t i = 0; i < f.kinks.size(); ++i) scale += std::abs(f.slope_changes[i] * std::max(0.0, d - f.kinks[i]));
  return 4.0 * (1.0 + static_cast<double>(f.kinks.size())) * std::numeric_limits<double>::epsilon() * scale;
}

// p(d) = 0 for d <= 0 (also for the raw form), and p(d) >= 0 for d > 0.
inline ::testing::AssertionResult noTensionAndNoForceWhenOpen(const NormalLaw& law) {
  for (double d : openPenetrations()) {
    if (law.force(d) != 0.0) return ::testing::AssertionFailure() << "p(" << d << ") = " << law.force(d) << " != 0";
    if (law.piecewise().force(d) != 0.0)
      return ::testing::AssertionFailure() << "piecewise().force(" << d << ") != 0";
  }
  // p >= 0 up to the rounding of the sum (1): past a law's last point the slope
  // changes cancel, leaving ~1e-13 kN of either sign on the paper's crushing law.
  for (double d : probes(law))
    if (!(law.force(d) >= -roundingOfTheForm(law.piecewise(), d)))
      return ::testing::AssertionFailure() << "tension: p(" << d << ") = " << law.force(d);
  return ::testing::AssertionSuccess();
}

// The form is well made (d_0 = 0 < d_1 < ..., one finite slope change each) and
// force(d) equals sum k_i max(0, d - d_i), up to the rounding of the sum.
inline ::testing::AssertionResult forceIsItsPiecewiseForm(const NormalLaw& law) {
  const PiecewiseLinearForm& f = law.piecewise();
  if (f.kinks.size() != f.slope_changes.size())
    return ::testing::AssertionFailure() << f.kinks.size() << " kinks, " << f.slope_changes.size() << " slope changes";
  for (std::size_t i = 0; i < f.kinks.size(); ++i) {
    if (!std::isfinite(f.kinks[i]) || !std::isfinite(f.slope_changes[i]))
      return ::testing::AssertionFailure() << "kink " << i << " not finite";
    if (i == 0 && f.kinks[0] != 0.0) return ::testing::AssertionFailure() << "first kink d_0 = " << f.kinks[0] << " != 0";
    if (i > 0 && !(f.kinks[i] > f.kinks[i - 1]))
      return ::testing::AssertionFailure() << "kinks not increasing at " << i << ": " << f.kinks[i];
  }
  for (double d : probes(law)) {
    double p = 0.0;
    for (std::size_t i = 0; i < f.kinks.size(); ++i) p += f.slope_changes[i] * std::max(0.0, d - f.kinks[i]);
    if (std::abs(law.force(d) - p) > roundingOfTheForm(f, d))
      return ::testing::AssertionFailure() << "p(" << d << ") = " << law.force(d) << ", the form gives " << p;
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult rejectsNonFinitePenetrations(NormalLaw& law) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    try {
      (void)law.force(bad);
      return ::testing::AssertionFailure() << "force(" << bad << ") did not throw";
    } catch (const InputError&) {
    }
    try {
      law.SetTrialPenetration(bad);
      return ::testing::AssertionFailure() << "SetTrialPenetration(" << bad << ") did not throw";
    } catch (const InputError&) {
    }
  }
  return ::testing::AssertionSuccess();
}

// From every reachable state: the clone has the same name, form, force, broken
// state and damping (also with a pending trial), and evolves independently.
template <class Make>
::testing::AssertionResult cloneKeepsState(Make make) {
  for (auto& law : reachableStates(make)) {
    const std::vector<double> at = probes(*make());
    const double deep = at.back();
    law->SetTrialPenetration(deep);  // a pending trial is state too
    const auto copy = law->clone();
    if (copy->name() != law->name()) return ::testing::AssertionFailure() << "clone named " << copy->name();
    const Snapshot before = snapshot(*law, at);
    if (snapshot(*copy, at) != before) return differs("the clone", before, snapshot(*copy, at));
    copy->Commit();
    copy->SetTrialPenetration(0.5 * deep);
    copy->Commit();
    if (snapshot(*law, at) != before) return differs("the original after the clone moved", before, snapshot(*law, at));
  }
  return ::testing::AssertionSuccess();
}

// SetTrialPenetration() leaves the committed state alone; Revert() drops the
// trial (Commit() after it changes nothing); Commit() accepts it, and a second
// Commit() changes nothing more.
template <class Make>
::testing::AssertionResult trialCommitRevert(Make make) {
  for (auto& law : reachableStates(make)) {
    const std::vector<double> at = probes(*make());
    for (double d : at) {
      const Snapshot committed = snapshot(*law, at);
      law->SetTrialPenetration(d);
      Snapshot after_trial = snapshot(*law, at);
      after_trial.trial_broken = committed.trial_broken;  // the only thing a trial may change
      if (after_trial != committed) return differs("SetTrialPenetration changed the committed state", committed, after_trial);
      const bool would_break = law->trialBroken();
      law->Revert();
      if (law->trialBroken() != law->broken()) return ::testing::AssertionFailure() << "Revert() kept the trial";
      law->Commit();
      if (snapshot(*law, at) != committed) return differs("Commit() after Revert()", committed, snapshot(*law, at));
      auto accepted = law->clone();
      accepted->SetTrialPenetration(d);
      accepted->Commit();
      if (accepted->broken() != would_break)
        return ::testing::AssertionFailure() << "Commit() at d = " << d << " gave broken() = " << accepted->broken()
                                             << ", trialBroken() said " << would_break;
      const Snapshot once = snapshot(*accepted, at);
      accepted->Commit();
      if (snapshot(*accepted, at) != once) return differs("a second Commit()", once, snapshot(*accepted, at));
    }
  }
  return ::testing::AssertionSuccess();
}

// From every reachable state, a step that ends open (d <= 0) and is only tried changes
// nothing observable; committed, it changes nothing but, for a law with damping, the
// damping coefficient back to its value at rest; further open steps change nothing.
template <class Make>
::testing::AssertionResult openPairKeepsItsState(Make make) {
  const double rest_damping = make()->dampingCoefficient();
  for (auto& law : reachableStates(make)) {
    const std::vector<double> at = probes(*make());
    Snapshot expected = snapshot(*law, at);
    bool first = true;
    for (double d : openPenetrations()) {
      law->SetTrialPenetration(d);
      if (snapshot(*law, at) != expected) return differs("a trial at d <= 0", expected, snapshot(*law, at));
      law->Commit();
      if (first && law->hasDamping()) expected.damping = rest_damping;
      first = false;
      if (snapshot(*law, at) != expected) return differs("a commit at d <= 0", expected, snapshot(*law, at));
    }
  }
  return ::testing::AssertionSuccess();
}

// hasDamping() is the same in every reachable state (also with a trial pending) and
// true when any of them has dampingCoefficient() > 0.
template <class Make>
::testing::AssertionResult dampingIsDeclared(Make make) {
  const bool declared = make()->hasDamping();
  for (auto& law : reachableStates(make)) {
    for (double d : probes(*law)) {
      auto tried = law->clone();
      tried->SetTrialPenetration(d);
      for (const NormalLaw* l : {law.get(), tried.get()}) {
        if (l->hasDamping() != declared)
          return ::testing::AssertionFailure() << "hasDamping() changed with the state: " << declared << " -> "
                                               << l->hasDamping();
        if (l->dampingCoefficient() > 0.0 && !declared)
          return ::testing::AssertionFailure() << "dampingCoefficient() = " << l->dampingCoefficient()
                                               << " > 0 in a state reached, but hasDamping() is false";
      }
      tried->Commit();
      if (tried->dampingCoefficient() > 0.0 && !declared)
        return ::testing::AssertionFailure() << "dampingCoefficient() = " << tried->dampingCoefficient()
                                             << " > 0 after a commit at d = " << d << ", but hasDamping() is false";
    }
  }
  return ::testing::AssertionSuccess();
}

// allowsTension() is the same in every reachable state (also with a trial pending and
// in a clone); when true, every such state's form is one kink at 0 with a slope > 0
// (or empty: broken).
template <class Make>
::testing::AssertionResult tensionIsDeclared(Make make) {
  const bool declared = make()->allowsTension();
  for (auto& law : reachableStates(make)) {
    for (double d : probes(*law)) {
      auto tried = law->clone();
      tried->SetTrialPenetration(d);
      for (const NormalLaw* l : {law.get(), tried.get()}) {
        if (l->allowsTension() != declared)
          return ::testing::AssertionFailure() << "allowsTension() changed with the state: " << declared << " -> "
                                               << l->allowsTension();
        const PiecewiseLinearForm& f = l->piecewise();
        // (an empty form: broken, it never enters the contact problem)
        if (declared && !f.kinks.empty() && (f.kinks.size() != 1 || f.kinks[0] != 0.0 || !(f.slope_changes[0] > 0.0)))
          return ::testing::AssertionFailure() << "allowsTension() with a form of " << f.kinks.size()
                                               << " kinks (a linear spring, one kink at 0 with a slope > 0, expected)";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace normal_law

template <class Case>
class NormalLawContract : public ::testing::Test {
 protected:
  static std::unique_ptr<materials::NormalLaw> make() { return Case::make(); }
};

TYPED_TEST_SUITE_P(NormalLawContract);

TYPED_TEST_P(NormalLawContract, NoTensionAndNoForceWhenOpen) {
  for (auto& law : normal_law::reachableStates(&TypeParam::make))
    EXPECT_TRUE(normal_law::noTensionAndNoForceWhenOpen(*law));
}

TYPED_TEST_P(NormalLawContract, ForceIsItsPiecewiseForm) {
  for (auto& law : normal_law::reachableStates(&TypeParam::make)) EXPECT_TRUE(normal_law::forceIsItsPiecewiseForm(*law));
}

TYPED_TEST_P(NormalLawContract, RejectsNonFinitePenetrations) {
  EXPECT_TRUE(normal_law::rejectsNonFinitePenetrations(*TypeParam::make()));
}

TYPED_TEST_P(NormalLawContract, CloneKeepsState) { EXPECT_TRUE(normal_law::cloneKeepsState(&TypeParam::make)); }

TYPED_TEST_P(NormalLawContract, TrialCommitRevert) { EXPECT_TRUE(normal_law::trialCommitRevert(&TypeParam::make)); }

TYPED_TEST_P(NormalLawContract, OpenPairKeepsItsState) {
  EXPECT_TRUE(normal_law::openPairKeepsItsState(&TypeParam::make));
}

TYPED_TEST_P(NormalLawContract, DampingIsDeclared) { EXPECT_TRUE(normal_law::dampingIsDeclared(&TypeParam::make)); }

TYPED_TEST_P(NormalLawContract, TensionIsDeclared) { EXPECT_TRUE(normal_law::tensionIsDeclared(&TypeParam::make)); }

REGISTER_TYPED_TEST_SUITE_P(NormalLawContract, NoTensionAndNoForceWhenOpen, ForceIsItsPiecewiseForm,
                            RejectsNonFinitePenetrations, CloneKeepsState, TrialCommitRevert, OpenPairKeepsItsState,
                            DampingIsDeclared, TensionIsDeclared);

}  // namespace abut::contracts
