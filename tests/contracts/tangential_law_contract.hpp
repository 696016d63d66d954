#pragma once
// The contract every materials::TangentialLaw (materials/tangential_law.hpp)
// passes, as a typed, parameterised GoogleTest suite that a user's own friction
// law can instantiate:
//
//   struct MyFrictionCase {
//     static std::unique_ptr<abut::materials::TangentialLaw> make() { return std::make_unique<MyLaw>(...); }
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, TangentialLawContract, ::testing::Types<MyFrictionCase>);
//
// (in namespace abut::contracts). What the contact problem relies on:
//  * n_t = 1 or 2; the slips have n_t entries and start at zero;
//  * f >= 0 finite, 0 < h <= 1, 1/k_T >= 0 finite, rigidStick() iff 1/k_T = 0;
//  * the friction set is a bounded polygon inside the Coulomb disc: the e_k are
//    unit vectors that positively span the tangent plane, and every point with
//    e_k^T q <= h (all k) has |q| <= 1 (so |q_T| <= f p: friction never exceeds
//    Coulomb's bound);
//  * trial / commit / revert of the slip; bad slips (size, non-finite) rejected;
//  * clone() keeps parameters and slip (committed and trial), and is independent.
// Each check is a predicate (::testing::AssertionResult), so a test can show
// that a broken law fails it (tests/materials/tangential_law_contract_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "lib/core/errors.hpp"
#include "materials/tangential_law.hpp"

namespace abut::contracts {
namespace tangential_law {

using materials::TangentialLaw;

inline ::testing::AssertionResult parametersAreValid(const TangentialLaw& law) {
  const int nt = law.numTangents();
  if (nt != 1 && nt != 2) return ::testing::AssertionFailure() << "numTangents() = " << nt;
  if (law.slip().size() != nt || law.trialSlip().size() != nt)
    return ::testing::AssertionFailure() << "slips of size " << law.slip().size() << ", " << law.trialSlip().size();
  if (!(std::isfinite(law.coefficient()) && law.coefficient() >= 0.0))
    return ::testing::AssertionFailure() << "f = " << law.coefficient();
  if (!(law.boundFactor() > 0.0 && law.boundFactor() <= 1.0))
    return ::testing::AssertionFailure() << "h = " << law.boundFactor();
  if (!(std::isfinite(law.stickCompliance()) && law.stickCompliance() >= 0.0))
    return ::testing::AssertionFailure() << "1/k_T = " << law.stickCompliance();
  if (law.rigidStick() != (law.stickCompliance() == 0.0)) return ::testing::AssertionFailure() << "rigidStick() disagrees";
  return ::testing::AssertionSuccess();
}

// Unit columns e_k; for every direction u of the tangent plane (sampled every
// 0.5 degree in 2D) some face faces it (e_k^T u > 0: bounded set) and the set's
// extent along u, min over those faces of h / e_k^T u, is at most 1.
inline ::testing::AssertionResult frictionSetIsInsideTheCoulombDisc(const TangentialLaw& law) {
  const Matrix& E = law.directions();
  const int nt = law.numTangents();
  if (E.rows() != nt || E.cols() < 1)
    return ::testing::AssertionFailure() << "directions() is " << E.rows() << " x " << E.cols();
  for (Eigen::Index k = 0; k < E.cols(); ++k)
    if (std::abs(E.col(k).norm() - 1.0) > 1e-12) return ::testing::AssertionFailure() << "|e_" << k << "| = " << E.col(k).norm();
  const int samples = nt == 1 ? 2 : 720;
  for (int s = 0; s < samples; ++s) {
    Vector u(nt);
    if (nt == 1) u[0] = s == 0 ? 1.0 : -1.0;
    else u << std::cos(2 * std::numbers::pi * s / samples), std::sin(2 * std::numbers::pi * s / samples);
    double extent = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < E.cols(); ++k) {
      const double c = E.col(k).dot(u);
      if (c > 1e-12) extent = std::min(extent, law.boundFactor() / c);
    }
    if (!(extent <= 1.0 + 1e-12))
      return ::testing::AssertionFailure() << "along u = (" << u.transpose() << ") the friction set reaches " << extent
                                           << " f p (> f p)";
  }
  return ::testing::AssertionSuccess();
}

inline Vector someSlip(int nt, double scale) {
  Vector s(nt);
  for (int i = 0; i < nt; ++i) s[i] = scale * (1.0 + i) * (i % 2 ? -1.0 : 1.0);
  return s;
}

inline ::testing::AssertionResult trialCommitRevert(TangentialLaw& law) {
  const int nt = law.numTangents();
  if (!law.slip().isZero(0.0)) return ::testing::AssertionFailure() << "a new law has slip " << law.slip().transpose();
  const Vector a = someSlip(nt, 1e-3), b = someSlip(nt, -2.5e-3);
  law.SetTrialSlip(a);
  if (!law.slip().isZero(0.0)) return ::testing::AssertionFailure() << "SetTrialSlip changed the committed slip";
  if (law.trialSlip() != a) return ::testing::AssertionFailure() << "trialSlip() is not the trial";
  law.Commit();
  if (law.slip() != a) return ::testing::AssertionFailure() << "Commit() did not accept the trial";
  law.SetTrialSlip(b);
  law.Revert();
  if (law.slip() != a || law.trialSlip() != a) return ::testing::AssertionFailure() << "Revert() did not drop the trial";
  law.Commit();
  if (law.slip() != a) return ::testing::AssertionFailure() << "Commit() after Revert() changed the slip";
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult rejectsBadSlips(TangentialLaw& law) {
  const int nt = law.numTangents();
  for (const Vector& bad : {Vector(Vector::Zero(nt + 1)), Vector(Vector::Zero(0)),
                            Vector(Vector::Constant(nt, std::numeric_limits<double>::quiet_NaN())),
                            Vector(Vector::Constant(nt, std::numeric_limits<double>::infinity()))}) {
    try {
      law.SetTrialSlip(bad);
      return ::testing::AssertionFailure() << "SetTrialSlip(" << bad.transpose() << ") did not throw";
    } catch (const InputError&) {
    }
  }
  if (!law.trialSlip().isZero(0.0)) return ::testing::AssertionFailure() << "a rejected slip was kept";
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult cloneKeepsState(TangentialLaw& law) {
  const int nt = law.numTangents();
  law.SetTrialSlip(someSlip(nt, 1e-3));
  law.Commit();
  law.SetTrialSlip(someSlip(nt, 4e-3));  // pending
  const auto copy = law.clone();
  if (copy->name() != law.name() || copy->numTangents() != nt || copy->coefficient() != law.coefficient() ||
      copy->directions() != law.directions() || copy->boundFactor() != law.boundFactor() ||
      copy->stickCompliance() != law.stickCompliance())
    return ::testing::AssertionFailure() << "the clone has other parameters";
  if (copy->slip() != law.slip() || copy->trialSlip() != law.trialSlip())
    return ::testing::AssertionFailure() << "the clone has slip " << copy->slip().transpose() << " / trial "
                                         << copy->trialSlip().transpose() << ", the law " << law.slip().transpose()
                                         << " / " << law.trialSlip().transpose();
  copy->Commit();
  if (law.slip() != someSlip(nt, 1e-3)) return ::testing::AssertionFailure() << "the clone's commit moved the law";
  return ::testing::AssertionSuccess();
}

}  // namespace tangential_law

template <class Case>
class TangentialLawContract : public ::testing::Test {};

TYPED_TEST_SUITE_P(TangentialLawContract);

TYPED_TEST_P(TangentialLawContract, ParametersAreValid) {
  EXPECT_TRUE(tangential_law::parametersAreValid(*TypeParam::make()));
}
TYPED_TEST_P(TangentialLawContract, FrictionSetIsInsideTheCoulombDisc) {
  EXPECT_TRUE(tangential_law::frictionSetIsInsideTheCoulombDisc(*TypeParam::make()));
}
TYPED_TEST_P(TangentialLawContract, TrialCommitRevert) { EXPECT_TRUE(tangential_law::trialCommitRevert(*TypeParam::make())); }
TYPED_TEST_P(TangentialLawContract, RejectsBadSlips) { EXPECT_TRUE(tangential_law::rejectsBadSlips(*TypeParam::make())); }
TYPED_TEST_P(TangentialLawContract, CloneKeepsState) { EXPECT_TRUE(tangential_law::cloneKeepsState(*TypeParam::make())); }

REGISTER_TYPED_TEST_SUITE_P(TangentialLawContract, ParametersAreValid, FrictionSetIsInsideTheCoulombDisc,
                            TrialCommitRevert, RejectsBadSlips, CloneKeepsState);

}  // namespace abut::contracts
