// FrameElement: element-level closed forms (Euler-Bernoulli, one element per
// member is exact for end loads).
#include "elements/frame_element.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "lib/core/errors.hpp"
#include "materials/elastic_section.hpp"

namespace abut::elements {
namespace frame_element_test {

using materials::ElasticSection;
using materials::rectangularSection;

constexpr double kE = 3.0e7;
constexpr double kG = kE / 2.4;
constexpr double kH = 4.0;
// Stiffness entries are sums of a few products: relative round-off of a few
// ulps; 1e-13 leaves a margin of ~500 eps.
constexpr double kRel = 1e-13;

ElementGeometry columnGeometry(double h = kH) { return ElementGeometry{{Vec3(0, 0, 0), Vec3(0, 0, h)}}; }

FrameElement makeColumn(const ElasticSection& s, const Vec3& vy, FrameElement::Options o = {}) {
  return FrameElement(NodeId(0), NodeId(1), s, vy, o);
}

// Tip flexibility of node j with node i fixed: (K_jj)^-1.
Matrix tipFlexibility(const Matrix& K) { return K.bottomRightCorner(6, 6).inverse(); }

TEST(FrameElement, CantileverTipFlexibilityIsLCubedOver3EI) {
  const ElasticSection s = rectangularSection(0.6, 0.4, kE, kG);
  const Matrix f = tipFlexibility(makeColumn(s, Vec3::UnitX()).stiffness(columnGeometry()));
  // local y = +X: sway along X bends about local z (Iz).
  EXPECT_NEAR(f(0, 0), kH * kH * kH / (3 * kE * s.Iz), kRel * f(0, 0));
  EXPECT_NEAR(f(1, 1), kH * kH * kH / (3 * kE * s.Iy), kRel * f(1, 1));
  EXPECT_NEAR(f(2, 2), kH / (kE * s.A), kRel * f(2, 2));
  EXPECT_NEAR(f(5, 5), kH / (kG * s.J), kRel * f(5, 5));
}

TEST(FrameElement, FixedFixedSwayAxialAndTorsionalStiffness) {
  const ElasticSection s = rectangularSection(0.6, 0.4, kE, kG);
  const Matrix K = makeColumn(s, Vec3::UnitX()).stiffness(columnGeometry());
  // Top rotations fixed: the sway stiffness is the diagonal entry itself.
  const double kx = 12 * kE * s.Iz / (kH * kH * kH), ky = 12 * kE * s.Iy / (kH * kH * kH);
  EXPECT_NEAR(K(6, 6), kx, kRel * kx);
  EXPECT_NEAR(K(7, 7), ky, kRel * ky);
  EXPECT_NEAR(K(8, 8), kE * s.A / kH, kRel * kE * s.A / kH);
  EXPECT_NEAR(K(11, 11), kG * s.J / kH, kRel * kG * s.J / kH);
  EXPECT_NEAR(K(0, 6), -kx, kRel * kx);
}

TEST(FrameElement, StrongAxisSwapsWithOrientation) {
  // The scene's 40/60 column: 60 cm side along local y. 'Oriented X' (vy = X)
  // is stiff along X (I = 0.0072), 'oriented Y' (vy = Y) stiff along Y.
  const ElasticSection s = rectangularSection(0.6, 0.4, kE, kG);
  const Matrix Kx = makeColumn(s, Vec3::UnitX()).stiffness(columnGeometry());
  const Matrix Ky = makeColumn(s, Vec3::UnitY()).stiffness(columnGeometry());
  const double strong = 12 * kE * 0.0072 / 64.0, weak = 12 * kE * 0.0032 / 64.0;
  EXPECT_NEAR(Kx(6, 6), strong, kRel * strong);
  EXPECT_NEAR(Kx(7, 7), weak, kRel * weak);
  EXPECT_NEAR(Ky(6, 6), weak, kRel * weak);
  EXPECT_NEAR(Ky(7, 7), strong, kRel * strong);
}

TEST(FrameElement, RigidBodyMotionsAreStressFree) {
  const ElasticSection s = rectangularSection(0.3, 0.8, kE, kG);
  const ElementGeometry g{{Vec3(1, 2, 3), Vec3(4, -1, 7)}};
  const FrameElement e(NodeId(0), NodeId(1), s, Vec3(0.3, 1.0, -0.2));
  const Matrix K = e.stiffness(g);
  EXPECT_LT((K - K.transpose()).norm(), kRel * K.norm());
  for (int k = 0; k < 3; ++k) {
    Vector t = Vector::Zero(12), r = Vector::Zero(12);
    t(k) = t(6 + k) = 1.0;
    const Vec3 a = Vec3::Unit(k);
    r.segment<3>(0) = a.cross(g.coordinates[0]);
    r.segment<3>(3) = a;
    r.segment<3>(6) = a.cross(g.coordinates[1]);
    r.segment<3>(9) = a;
    // ||K r|| <= c eps ||K|| ||r|| with c of order 10 for a 12 x 12 product.
    EXPECT_LT((K * t).norm(), kRel * K.norm() * t.norm());
    EXPECT_LT((K * r).norm(), kRel * K.norm() * r.norm());
  }
}

TEST(FrameElement, MassReproducesRigidBodyInertia) {
  const ElasticSection s = rectangularSection(0.3, 0.8, kE, kG);
  const double mbar = 0.6, L = 5.0;
  const ElementGeometry g{{Vec3(0, 0, 4), Vec3(L, 0, 4)}};
  for (FrameMass type : {FrameMass::kConsistent, FrameMass::kLumped}) {
    FrameElement::Options o;
    o.mass_per_length = mbar;
    o.mass = type;
    const Matrix M = FrameElement(NodeId(0), NodeId(1), s, Vec3::UnitY(), o).mass(g);
    for (int k = 0; k < 3; ++k) {
      Vector t = Vector::Zero(12);
      t(k) = t(6 + k) = 1.0;
      EXPECT_NEAR(t.dot(M * t), mbar * L, kRel * mbar * L);
    }
    if (type != FrameMass::kConsistent) continue;
    // Rigid rotation about the member axis: m_bar L (Iy + Iz) / A.
    Vector rx = Vector::Zero(12);
    rx(3) = rx(9) = 1.0;
    const double polar = mbar * L * (s.Iy + s.Iz) / s.A;
    EXPECT_NEAR(rx.dot(M * rx), polar, kRel * polar);
    // Rigid rotation about the vertical through node i (in the span of the
    // cubic shape functions): m_bar L^3 / 3.
    Vector rz = Vector::Zero(12);
    rz(5) = rz(11) = 1.0;
    rz(7) = L;
    EXPECT_NEAR(rz.dot(M * rz), mbar * L * L * L / 3.0, kRel * mbar * L * L * L);
  }
}

TEST(FrameElement, GeometricStiffnessStringAndConsistent) {
  const ElasticSection s = rectangularSection(0.3, 0.3, kE, kG);
  const double P = 190.0;  // compression
  const Matrix Gs = makeColumn(s, Vec3::UnitX()).geometricStiffness(columnGeometry(), -P);
  // String form: -P/h on the top's ux, uy; nothing on rotations or uz.
  EXPECT_NEAR(Gs(6, 6), -P / kH, kRel * P / kH);
  EXPECT_NEAR(Gs(7, 7), -P / kH, kRel * P / kH);
  EXPECT_NEAR(Gs(0, 6), P / kH, kRel * P / kH);
  EXPECT_EQ(Gs.block(3, 3, 3, 3).norm(), 0.0);
  EXPECT_EQ(Gs(8, 8), 0.0);
  FrameElement::Options o;
  o.geometric = FrameGeometricStiffness::kConsistent;
  const Matrix Gc = makeColumn(s, Vec3::UnitX(), o).geometricStiffness(columnGeometry(), -P);
  EXPECT_NEAR(Gc(6, 6), -6.0 * P / (5.0 * kH), kRel * P / kH);
  EXPECT_NEAR(Gc(10, 10), -2.0 * P * kH / 15.0, kRel * P * kH);
  // Both forms vanish for a rigid translation.
  Vector t = Vector::Zero(12);
  t(0) = t(6) = 1.0;
  EXPECT_LT((Gs * t).norm(), kRel * Gs.norm());
  EXPECT_LT((Gc * t).norm(), kRel * Gc.norm());
}

TEST(FrameElement, LocalEndForcesOfCantilever) {
  const ElasticSection s = rectangularSection(0.3, 0.3, kE, kG);
  const FrameElement e = makeColumn(s, Vec3::UnitX());
  const Matrix K = e.stiffness(columnGeometry());
  // Tip load F along X at node j, base fixed.
  const double F = 10.0;
  Vector f = Vector::Zero(6);
  f(0) = F;
  Vector u = Vector::Zero(12);
  u.tail(6) = K.bottomRightCorner(6, 6).ldlt().solve(f);
  const Vector fl = e.localEndForces(columnGeometry(), u);
  // Local y = +X: base shear -F along local y, base moment about local z = -F h
  // (end forces act on the element), tip shear F, tip moment 0.
  EXPECT_NEAR(fl(1), -F, 1e-12 * F);
  EXPECT_NEAR(fl(5), -F * kH, 1e-12 * F * kH);
  EXPECT_NEAR(fl(7), F, 1e-12 * F);
  EXPECT_NEAR(fl(11), 0.0, 1e-12 * F * kH);
  // Axial force from an elongation d: N = EA d / L (tension positive).
  Vector ua = Vector::Zero(12);
  ua(8) = 1e-4;
  EXPECT_NEAR(e.axialForce(columnGeometry(), ua), kE * s.A * 1e-4 / kH, kRel * kE * s.A * 1e-4 / kH);
}

TEST(FrameElement, PlanarIsTheInPlaneSubsetOf3D) {
  const ElasticSection s = rectangularSection(0.3, 0.5, kE, kG);
  const ElementGeometry g{{Vec3(0, 0, 0), Vec3(3, 4, 0)}};
  FrameElement::Options o;
  o.mass_per_length = 0.4;
  o.geometric = FrameGeometricStiffness::kConsistent;
  const auto planar = FrameElement::planar(NodeId(0), NodeId(1), s, o);
  EXPECT_EQ(planar->dofsPerNode(), 3);
  const FrameElement three(NodeId(0), NodeId(1), s, Vec3::UnitZ().cross(Vec3(3, 4, 0).normalized()), o);
  const int idx[6] = {0, 1, 5, 6, 7, 11};
  const Matrix K2 = planar->stiffness(g), K3 = three.stiffness(g);
  const Matrix M2 = planar->mass(g), M3 = three.mass(g);
  const Matrix G2 = planar->geometricStiffness(g, -100.0), G3 = three.geometricStiffness(g, -100.0);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(K2(r, c), K3(idx[r], idx[c]), kRel * K3.norm());
      EXPECT_NEAR(M2(r, c), M3(idx[r], idx[c]), kRel * M3.norm());
      EXPECT_NEAR(G2(r, c), G3(idx[r], idx[c]), kRel * G3.norm());
    }
  // Closed form: K(ux_i, ux_i) = EA/L c^2 + 12 EIz/L^3 s^2, L = 5, c = 0.6, s = 0.8.
  const double kxx = kE * s.A / 5 * 0.36 + 12 * kE * s.Iz / 125 * 0.64;
  EXPECT_NEAR(K2(0, 0), kxx, kRel * kxx);
  // Out of the x-y plane is rejected.
  EXPECT_THROW((void)planar->stiffness(ElementGeometry{{Vec3(0, 0, 0), Vec3(3, 4, 1)}}), InputError);
}

TEST(FrameElement, RejectsBadInput) {
  const ElasticSection s = rectangularSection(0.3, 0.3, kE, kG);
  EXPECT_THROW(FrameElement(NodeId(0), NodeId(0), s, Vec3::UnitX()), InputError);
  FrameElement::Options o;
  o.mass_per_length = -1;
  EXPECT_THROW(FrameElement(NodeId(0), NodeId(1), s, Vec3::UnitX(), o), InputError);
  ElasticSection bad = s;
  bad.A = 0;
  EXPECT_THROW(FrameElement(NodeId(0), NodeId(1), bad, Vec3::UnitX()), InputError);
  const FrameElement e = makeColumn(s, Vec3::UnitX());
  EXPECT_THROW((void)e.stiffness(ElementGeometry{{Vec3::Zero()}}), InputError);
  EXPECT_THROW((void)e.endForces(columnGeometry(), Vector::Zero(6)), InputError);
}

}  // namespace frame_element_test
}  // namespace abut::elements
