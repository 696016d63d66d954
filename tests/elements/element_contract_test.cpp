// The Element contract (tests/contracts/element_contract.hpp) for every built-in
// element (3D and planar frame members with each mass and geometric-stiffness
// form, zero-length springs, lumped masses), and proof that each check can fail:
// deliberately broken elements. (RigidSlab is a constraint, not an Element: the
// Domain eliminates its slaved DOFs; tests/elements/rigid_slab_test.cpp.)
#include "tests/contracts/element_contract.hpp"

#include <gtest/gtest-spi.h>

#include "elements/frame_element.hpp"
#include "elements/lumped_mass.hpp"
#include "elements/zero_length_spring.hpp"
#include "materials/elastic_section.hpp"

namespace abut::contracts {
namespace element_contract_test {

using elements::Element;
using elements::ElementGeometry;
using elements::FrameElement;

const materials::ElasticSection kSection = materials::rectangularSection(0.3, 0.5, 3.0e7, 1.25e7);

// A skew member (no axis parallel to a global one), so that the transformation is exercised.
template <elements::FrameMass Mass, elements::FrameGeometricStiffness Geometric>
struct Frame3d {
  static ElementCase make() {
    FrameElement::Options o{.mass_per_length = 0.9, .mass = Mass, .geometric = Geometric};
    return {std::make_unique<FrameElement>(NodeId(0), NodeId(1), kSection, Vec3(0.2, 1.0, -0.3), o),
            {{Vec3(1.0, -2.0, 0.5), Vec3(3.5, 1.0, 4.0)}}};
  }
};
// A vertical column (local y given along global x).
struct Column3d {
  static ElementCase make() {
    return {std::make_unique<FrameElement>(NodeId(0), NodeId(1), kSection, Vec3::UnitX()),
            {{Vec3(2.0, 3.0, 0.0), Vec3(2.0, 3.0, 4.0)}}};
  }
};
template <elements::FrameMass Mass, elements::FrameGeometricStiffness Geometric>
struct FramePlanar {
  static ElementCase make() {
    return {FrameElement::planar(NodeId(0), NodeId(1), kSection,
                                 {.mass_per_length = 0.9, .mass = Mass, .geometric = Geometric}),
            {{Vec3(-1.0, 0.5, 0.0), Vec3(2.0, 4.5, 0.0)}}};
  }
};
template <int Dofs>
struct Spring {
  static ElementCase make() {
    Vector k = Vector::LinSpaced(Dofs, 1e4, 6e4);
    const Vec3 at(1.0, 2.0, 3.0);
    return {std::make_unique<elements::ZeroLengthSpring>(NodeId(0), NodeId(1), k), {{at, at}}};
  }
};
// Springs between nodes that do not coincide carry no moment from the offset
// (zero_length_spring.hpp): only the translations are stress-free.
struct SpringWithOffset {
  static constexpr unsigned kStressFreeModes = 0b000111;
  static ElementCase make() {
    return {std::make_unique<elements::ZeroLengthSpring>(NodeId(0), NodeId(1), Vector::Constant(6, 2e4)),
            {{Vec3(0, 0, 0), Vec3(0, 0, 3)}}};
  }
};
template <int Dofs>
struct Mass {
  static ElementCase make() {
    return {std::make_unique<elements::LumpedMass>(NodeId(0), Vector::LinSpaced(Dofs, 10.0, 60.0)), {{Vec3(1, 1, 1)}}};
  }
};

using elements::FrameGeometricStiffness;
using elements::FrameMass;
using BuiltInElements =
    ::testing::Types<Frame3d<FrameMass::kConsistent, FrameGeometricStiffness::kString>,
                     Frame3d<FrameMass::kLumped, FrameGeometricStiffness::kConsistent>, Column3d,
                     FramePlanar<FrameMass::kConsistent, FrameGeometricStiffness::kConsistent>,
                     FramePlanar<FrameMass::kLumped, FrameGeometricStiffness::kString>, Spring<6>, Spring<3>,
                     SpringWithOffset, Mass<6>, Mass<3>>;
INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, ElementContract, BuiltInElements);

// --- Broken elements: each fails the promise it breaks. ----------------------

// Two 3-DOF nodes; k couples ux of both. Faults chosen by the flags.
class BrokenElement final : public Element {
 public:
  enum class Fault { kNone, kAsymmetric, kGrounded, kNegativeMass, kQuadraticG, kImpure, kOwnAxialForce };
  explicit BrokenElement(Fault f) : Element({NodeId(0), NodeId(1)}, 3, "Broken"), fault_(f) {}

 private:
  Matrix doStiffness(const ElementGeometry&) const override {
    Matrix K = Matrix::Zero(6, 6);
    K(0, 0) = K(3, 3) = k_;
    K(0, 3) = K(3, 0) = -k_;
    if (fault_ == Fault::kAsymmetric) K(0, 3) *= 0.9;
    if (fault_ == Fault::kGrounded) K(0, 3) = K(3, 0) = -0.9 * k_;  // a leak to the ground
    if (fault_ == Fault::kImpure) K *= 1.0 + 1e-3 * calls_++;
    return K;
  }
  Matrix doMass(const ElementGeometry&) const override {
    Matrix M = Matrix::Identity(6, 6);
    if (fault_ == Fault::kNegativeMass) M(1, 4) = M(4, 1) = 1.5;  // indefinite 2x2 block
    return M;
  }
  Matrix doGeometricStiffness(const ElementGeometry&, double N) const override {
    Matrix G = Matrix::Zero(6, 6);
    const double n = fault_ == Fault::kQuadraticG ? N * std::abs(N) * 1e-4 : N;
    G(1, 1) = G(4, 4) = n / 4.0;
    G(1, 4) = G(4, 1) = -n / 4.0;
    return G;
  }
  double doAxialForce(const ElementGeometry&, const Vector& u) const override {
    return fault_ == Fault::kOwnAxialForce ? k_ * (u[3] - u[0]) + 1.0 : k_ * (u[3] - u[0]);
  }
  double k_ = 5e4;
  Fault fault_;
  mutable int calls_ = 0;
};

template <BrokenElement::Fault F>
ElementCase broken() {
  return {std::make_unique<BrokenElement>(F), {{Vec3(0, 0, 0), Vec3(0, 0, 0)}}};
}
using Fault = BrokenElement::Fault;

TEST(ElementContractCanFail, TheReferenceBrokenElementWithoutFaultPasses) {
  const ElementCase c = broken<Fault::kNone>();
  EXPECT_TRUE(element::matricesAreSymmetric(c));
  EXPECT_TRUE(element::rigidBodyMotionsAreStressFree(c, ~0u));
  EXPECT_TRUE(element::massIsPositiveSemidefinite(c));
  EXPECT_TRUE(element::geometricStiffnessIsLinearInN(c));
  EXPECT_TRUE(element::endForcesAndAxialForceAreLinear(c));
  EXPECT_TRUE(element::queriesArePure(c));
  EXPECT_TRUE(element::rejectsBadGeometryAndSizes(c));
}

TEST(ElementContractCanFail, EachFaultIsCaught) {
  EXPECT_FALSE(element::matricesAreSymmetric(broken<Fault::kAsymmetric>()));
  EXPECT_FALSE(element::rigidBodyMotionsAreStressFree(broken<Fault::kGrounded>(), ~0u));
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(element::rigidBodyMotionsAreStressFree(broken<Fault::kGrounded>(), ~0u)),
                          "rigid mode 0");
  EXPECT_TRUE(element::rigidBodyMotionsAreStressFree(broken<Fault::kGrounded>(), 0b010));  // uy is still free
  EXPECT_FALSE(element::massIsPositiveSemidefinite(broken<Fault::kNegativeMass>()));
  EXPECT_FALSE(element::geometricStiffnessIsLinearInN(broken<Fault::kQuadraticG>()));
  EXPECT_FALSE(element::queriesArePure(broken<Fault::kImpure>()));
  EXPECT_FALSE(element::endForcesAndAxialForceAreLinear(broken<Fault::kOwnAxialForce>()));
}

}  // namespace element_contract_test
}  // namespace abut::contracts
