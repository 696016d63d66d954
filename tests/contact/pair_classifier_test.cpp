// The pair classifier: each PairStatus (open, contact on each segment, broken
// committed or in the trial, stick, slip on each face in 2D and 3D, no tangential
// state without friction or force) and the trial state it records in the laws.
#include "contact/pair_classifier.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contact {
namespace pair_classifier_test {

using materials::CoulombFriction;
using materials::LinearElasticLaw;
using materials::PiecewiseLinearLaw;

constexpr double kStatusTol = 1e-6;  // status tolerance [m]

std::unique_ptr<materials::TangentialLaw> coulomb(double f, int tangents) {
  CoulombFriction::Options o;
  o.f = f;
  o.k_t = 1e6;
  o.tangents = tangents;
  return std::make_unique<CoulombFriction>(o);
}

// One pair between two 2-DOF bodies (x, y each); n_t = 0, 1 or 2 tangent rows.
Interface onePair(std::unique_ptr<materials::NormalLaw> normal, std::unique_ptr<materials::TangentialLaw> tangential,
                  int tangents) {
  Interface itf("AB", 4);
  Vector bn(4);
  bn << 1, 0, -1, 0;
  Matrix bt = Matrix::Zero(4, tangents);
  for (int t = 0; t < tangents; ++t) bt(t == 0 ? 1 : 0, t) = 1.0, bt(t == 0 ? 3 : 2, t) = -1.0;
  if (tangents == 0)
    itf.AddPair("p", bn, 0.0, std::move(normal));
  else
    itf.AddPair("p", bn, bt, 0.0, std::move(normal), std::move(tangential));
  return itf;
}

Vector slip1(double s) { return Vector::Constant(1, s); }
Vector slip2(double a, double b) {
  Vector s(2);
  s << a, b;
  return s;
}

TEST(PairClassifier, FrictionalNeedsATangentialLawWithPositiveF) {
  EXPECT_FALSE(frictional(onePair(std::make_unique<LinearElasticLaw>(1e6), nullptr, 0).pair(PairId(0))));
  EXPECT_FALSE(frictional(onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.0, 1), 1).pair(PairId(0))));
  EXPECT_TRUE(frictional(onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 1), 1).pair(PairId(0))));
}

TEST(PairClassifier, OpenAtZeroOrNegativePenetration) {
  Interface itf = onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 1), 1);
  const ContactPair& pair = itf.pair(PairId(0));
  for (double d : {0.0, -1e-3}) {
    const PairStatus st = classifyPair(pair, d, 0.0, slip1(1.0), kStatusTol);
    EXPECT_EQ(st, PairStatus{}) << d;  // open, segment -1, no tangential state
    EXPECT_EQ(st.normal, NormalState::kOpen);
  }
}

TEST(PairClassifier, ContactOnEachSegmentOfTheLaw) {
  // Crushing law (0, 0), (0.01, 100), (0.03, 0) held: kinks 0, 0.01, 0.03.
  Interface itf = onePair(std::make_unique<PiecewiseLinearLaw>(PiecewiseLinearLaw::crushing(100, 0.01, 0.03)),
                          nullptr, 0);
  const ContactPair& pair = itf.pair(PairId(0));
  const std::vector<std::pair<double, int>> cases = {{1e-9, 0}, {0.005, 0}, {0.01, 0}, {0.02, 1}, {0.03, 1},
                                                     {0.04, 2}};
  for (const auto& [d, segment] : cases) {
    const PairStatus st = classifyPair(pair, d, 50.0, Vector(), kStatusTol);
    EXPECT_EQ(st.normal, NormalState::kContact) << d;
    EXPECT_EQ(st.segment, segment) << d;
    EXPECT_EQ(st.tangential, TangentialState::kNone) << d;  // frictionless
    EXPECT_EQ(st.slip_face, -1) << d;
  }
}

TEST(PairClassifier, BrokenInTheTrialAndAfterCommit) {
  PiecewiseLinearLaw::Options o;
  o.fracture_memory = true;
  Interface itf = onePair(std::make_unique<PiecewiseLinearLaw>(PiecewiseLinearLaw::crushing(100, 0.01, 0.03, o)),
                          coulomb(0.4, 1), 1);
  ContactPair& pair = itf.pair(PairId(0));
  SetPairTrialState(pair, 0.02, slip1(0.0));
  EXPECT_EQ(classifyPair(pair, 0.02, 50.0, slip1(0.0), kStatusTol).normal, NormalState::kContact);
  SetPairTrialState(pair, 0.04, slip1(0.0));  // past d_break = 0.03
  EXPECT_TRUE(pair.normalLaw().trialBroken());
  PairStatus broken;
  broken.normal = NormalState::kBroken;
  EXPECT_EQ(classifyPair(pair, 0.04, 0.0, slip1(1.0), kStatusTol), broken);  // no segment, no slip
  pair.normalLaw().Commit();
  // Committed: broken whatever the penetration, and the law's state is no longer set.
  SetPairTrialState(pair, -1.0, slip1(0.0));
  EXPECT_TRUE(pair.normalLaw().trialBroken());
  EXPECT_EQ(classifyPair(pair, -1.0, 0.0, slip1(0.0), kStatusTol), broken);
  EXPECT_EQ(classifyPair(pair, 0.005, 50.0, slip1(0.0), kStatusTol), broken);
}

TEST(PairClassifier, TrialStateGoesToBothLaws) {
  Interface itf = onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 1), 1);
  ContactPair& pair = itf.pair(PairId(0));
  SetPairTrialState(pair, 1e-3, slip1(2e-3));
  EXPECT_EQ(pair.tangentialLaw()->trialSlip(), slip1(2e-3));
  EXPECT_EQ(pair.tangentialLaw()->slip(), slip1(0.0));  // committed slip unchanged
}

TEST(PairClassifier, StickAndSlipAgainstTheCommittedSlip2D) {
  Interface itf = onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 1), 1);
  ContactPair& pair = itf.pair(PairId(0));
  pair.tangentialLaw()->SetTrialSlip(slip1(1e-3));
  pair.tangentialLaw()->Commit();  // s_n = 1 mm
  auto status = [&](double s, double p) { return classifyPair(pair, 1e-3, p, slip1(s), kStatusTol); };
  EXPECT_EQ(status(1e-3, 10.0).tangential, TangentialState::kStick);
  EXPECT_EQ(status(1e-3 + 0.5 * kStatusTol, 10.0).tangential, TangentialState::kStick);
  EXPECT_EQ(status(1e-3 + 2 * kStatusTol, 10.0).tangential, TangentialState::kSlip);
  EXPECT_EQ(status(1e-3 + 2 * kStatusTol, 10.0).slip_face, 0);  // slip+
  EXPECT_EQ(status(1e-3 - 2 * kStatusTol, 10.0).slip_face, 1);  // slip-
  EXPECT_EQ(status(0.0, 10.0).slip_face, 1);              // back towards 0: slip-
  EXPECT_EQ(status(1e-3 + 2 * kStatusTol, 10.0).segment, 0);
  EXPECT_EQ(status(1e-3, 10.0).slip_face, -1);
  // No normal force: no tangential state, however far it slid.
  const PairStatus free = status(5e-3, 0.0);
  EXPECT_EQ(free.normal, NormalState::kContact);
  EXPECT_EQ(free.tangential, TangentialState::kNone);
  EXPECT_EQ(free.slip_face, -1);
}

TEST(PairClassifier, SlipFaceIsTheMostAlignedPolygonNormal3D) {
  // 8 faces, e_k at 2 pi k / 8: +y is face 2, (-1, -1) is face 5 (225 degrees).
  Interface itf = onePair(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 2), 2);
  const ContactPair& pair = itf.pair(PairId(0));
  const std::vector<std::pair<Vector, int>> cases = {{slip2(1e-3, 0), 0},     {slip2(0, 1e-3), 2},
                                                     {slip2(-1e-3, -1e-3), 5}, {slip2(1e-3, -0.9e-3), 7},
                                                     {slip2(-1e-3, 1e-4), 4}};
  for (const auto& [s, face] : cases) {
    const PairStatus st = classifyPair(pair, 1e-3, 10.0, s, kStatusTol);
    EXPECT_EQ(st.tangential, TangentialState::kSlip) << s.transpose();
    EXPECT_EQ(st.slip_face, face) << s.transpose();
  }
  EXPECT_EQ(classifyPair(pair, 1e-3, 10.0, slip2(0.5 * kStatusTol, -0.5 * kStatusTol), kStatusTol).tangential, TangentialState::kStick);
}

}  // namespace pair_classifier_test
}  // namespace abut::contact
