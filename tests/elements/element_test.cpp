// Element interface (NVI checks), ZeroLengthSpring, LumpedMass, and a user
// element defined outside the library.
#include "elements/element.hpp"

#include <gtest/gtest.h>

#include "elements/lumped_mass.hpp"
#include "elements/zero_length_spring.hpp"
#include "lib/core/errors.hpp"

namespace abut::elements {
namespace element_test {

// A user-defined storey shear spring (ux only) between two 3-DOF nodes.
class ShearSpring final : public Element {
 public:
  ShearSpring(NodeId i, NodeId j, double k) : Element({i, j}, 3, "ShearSpring"), k_(k) {}

 private:
  Matrix doStiffness(const ElementGeometry&) const override {
    Matrix K = Matrix::Zero(6, 6);
    K(0, 0) = K(3, 3) = k_;
    K(0, 3) = K(3, 0) = -k_;
    return K;
  }
  double k_;
};

// An implementation that returns a matrix of the wrong size: caught by the NVI.
class BrokenElement final : public Element {
 public:
  BrokenElement() : Element({NodeId(0)}, 3, "Broken") {}

 private:
  Matrix doStiffness(const ElementGeometry&) const override { return Matrix::Zero(2, 2); }
};

const ElementGeometry kTwoPoints{{Vec3::Zero(), Vec3::Zero()}};

TEST(Element, UserElementWorksThroughTheInterface) {
  const ShearSpring s(NodeId(0), NodeId(1), 5.0);
  EXPECT_EQ(s.numDofs(), 6);
  EXPECT_EQ(s.name(), "ShearSpring");
  Vector u = Vector::Zero(6);
  u(0) = 0.1;
  const Vector f = s.endForces(kTwoPoints, u);
  EXPECT_DOUBLE_EQ(f(0), 0.5);
  EXPECT_DOUBLE_EQ(f(3), -0.5);
  EXPECT_EQ(s.mass(kTwoPoints).norm(), 0.0);                 // default: massless
  EXPECT_EQ(s.geometricStiffness(kTwoPoints, -1.0).norm(), 0.0);  // default: no G
  EXPECT_EQ(s.axialForce(kTwoPoints, u), 0.0);
}

TEST(Element, InterfaceChecksInputsAndImplementations) {
  const ShearSpring s(NodeId(0), NodeId(1), 5.0);
  EXPECT_THROW((void)s.stiffness(ElementGeometry{{Vec3::Zero()}}), InputError);
  EXPECT_THROW((void)s.geometricStiffness(kTwoPoints, std::nan("")), InputError);
  EXPECT_THROW((void)s.endForces(kTwoPoints, Vector::Zero(5)), InputError);
  const BrokenElement b;
  EXPECT_THROW((void)b.stiffness(ElementGeometry{{Vec3::Zero()}}), LogicError);
  EXPECT_THROW(ShearSpring(NodeId(-1), NodeId(1), 1.0), InputError);
}

TEST(ZeroLengthSpring, DofWiseSpringsBetweenTwoNodes) {
  Vector k(6);
  k << 1, 2, 3, 4, 5, 6;
  const ZeroLengthSpring z(NodeId(0), NodeId(1), k);
  const Matrix K = z.stiffness(kTwoPoints);
  for (int d = 0; d < 6; ++d) {
    EXPECT_EQ(K(d, d), k(d));
    EXPECT_EQ(K(d, 6 + d), -k(d));
    EXPECT_EQ(K(6 + d, 6 + d), k(d));
  }
  EXPECT_EQ(K.sum(), 0.0);  // equal and opposite forces
  EXPECT_THROW(ZeroLengthSpring(NodeId(0), NodeId(1), Vector::Constant(6, -1.0)), InputError);
  EXPECT_THROW(ZeroLengthSpring(NodeId(0), NodeId(1), Vector::Ones(4)), InputError);
  EXPECT_THROW(ZeroLengthSpring(NodeId(2), NodeId(2), k), InputError);
}

TEST(LumpedMass, DiagonalMassNoStiffness) {
  Vector m(3);
  m << 2.0, 2.0, 7.5;
  const LumpedMass l(NodeId(4), m);
  const ElementGeometry g{{Vec3::Zero()}};
  EXPECT_EQ(l.mass(g), Matrix(m.asDiagonal()));
  EXPECT_EQ(l.stiffness(g).norm(), 0.0);
  EXPECT_THROW(LumpedMass(NodeId(0), Vector::Constant(3, -1.0)), InputError);
}

}  // namespace element_test
}  // namespace abut::elements
