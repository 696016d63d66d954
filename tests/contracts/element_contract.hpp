#pragma once
// The contract every elements::Element (elements/element.hpp) passes, as a
// typed, parameterised GoogleTest suite that a user's own element can instantiate:
//
//   struct MyElementCase {
//     static abut::contracts::ElementCase make() {
//       return {std::make_unique<MyElement>(abut::NodeId(0), abut::NodeId(1), ...), {{{0, 0, 0}, {0, 0, 3}}}};
//     }
//     // Optional: which rigid-body modes (rigidBodyModes() columns) are stress-free;
//     // default all (a free element). E.g. a storey shear spring only translates freely.
//     static constexpr unsigned kStressFreeModes = 0b000111;
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, ElementContract, ::testing::Types<MyElementCase>);
//
// (in namespace abut::contracts). What assembly, P-Delta and the base reactions
// rely on (element.hpp):
//  * K, M, G(N) are numDofs() x numDofs() and symmetric;
//  * rigid-body motions are stress-free: K x = 0, (K + G(N)) x = 0 for a rigid
//    translation, and no axial force, for each stress-free mode x;
//  * M is positive semi-definite;
//  * G is linear in the axial force: G(0) = 0, G(2N) = 2 G(N), G(N1 + N2) = G(N1) + G(N2);
//  * endForces(u, N) = (K + G(N)) u; axialForce(u) is linear in u;
//  * queries are pure (the same answer every time, nothing cached between geometries);
//  * a geometry with the wrong number of points or non-finite coordinates, and
//    displacements of the wrong size, are rejected (InputError).
// Each check is a predicate (::testing::AssertionResult), so a test can show
// that a broken element fails it (tests/elements/element_contract_test.cpp).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "elements/element.hpp"
#include "lib/core/errors.hpp"

namespace abut::contracts {

struct ElementCase {
  std::unique_ptr<elements::Element> element;
  elements::ElementGeometry geometry;
};

namespace element {

using elements::Element;
using elements::ElementGeometry;

// Rigid-body motions of the element's nodes as columns: in 3D (6 DOFs per node)
// translations x, y, z and rotations about x, y, z through the origin
// (u = theta x r, rotation theta); in 2D (3 DOFs: ux, uy, rz) translations x, y
// and the rotation about z.
inline Matrix rigidBodyModes(const Element& e, const ElementGeometry& g) {
  const int nd = e.dofsPerNode(), nn = static_cast<int>(e.nodes().size());
  const int modes = nd == 6 ? 6 : 3;
  Matrix X = Matrix::Zero(e.numDofs(), modes);
  for (int n = 0; n < nn; ++n) {
    const Vec3& r = g.coordinates[static_cast<std::size_t>(n)];
    const int o = n * nd;
    if (nd == 6) {
      for (int k = 0; k < 3; ++k) {
        X(o + k, k) = 1.0;
        const Vec3 u = Vec3::Unit(k).cross(r);
        X.block(o, 3 + k, 3, 1) = u;
        X(o + 3 + k, 3 + k) = 1.0;
      }
    } else {
      X(o, 0) = 1.0, X(o + 1, 1) = 1.0;
      X(o, 2) = -r.y(), X(o + 1, 2) = r.x(), X(o + 2, 2) = 1.0;
    }
  }
  return X;
}
inline bool isTranslation(const Element& e, int mode) { return mode < (e.dofsPerNode() == 6 ? 3 : 2); }

// A scale of the element's matrices for relative tolerances.
inline double scaleOf(const Matrix& A) { return std::max(A.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min()); }
// Round-off of a matrix product or assembly: a few hundred ulps of its scale.
constexpr double kRelTol = 1e-12;

// A representative axial force: large enough to matter against K (N/L ~ 1 % of
// the largest stiffness entry times a length), and one that is not a power of 2.
inline double axialForceProbe(const Matrix& K) { return -0.0137 * scaleOf(K); }

inline ::testing::AssertionResult isSymmetric(const Matrix& A, const char* what) {
  if (A.rows() != A.cols()) return ::testing::AssertionFailure() << what << " is not square";
  const double asym = (A - A.transpose()).cwiseAbs().maxCoeff();
  if (asym > kRelTol * scaleOf(A)) return ::testing::AssertionFailure() << what << " is not symmetric: |A - A^T| = " << asym;
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult matricesAreSymmetric(const ElementCase& c) {
  const Element& e = *c.element;
  if (e.numDofs() != static_cast<int>(e.nodes().size()) * e.dofsPerNode())
    return ::testing::AssertionFailure() << "numDofs() = " << e.numDofs();
  const Matrix K = e.stiffness(c.geometry);
  if (auto ok = isSymmetric(K, "K"); !ok) return ok;
  if (auto ok = isSymmetric(e.mass(c.geometry), "M"); !ok) return ok;
  if (auto ok = isSymmetric(e.geometricStiffness(c.geometry, axialForceProbe(K)), "G(N)"); !ok) return ok;
  return ::testing::AssertionSuccess();
}

// K x = 0 and axialForce(x) = 0 for the stress-free rigid modes x; G(N) x = 0 for
// the stress-free translations (a rigid translation does not turn the axial force).
inline ::testing::AssertionResult rigidBodyMotionsAreStressFree(const ElementCase& c, unsigned stress_free_modes) {
  const Element& e = *c.element;
  const Matrix K = e.stiffness(c.geometry);
  const double N = axialForceProbe(K);
  const Matrix G = e.geometricStiffness(c.geometry, N);
  const Matrix X = rigidBodyModes(e, c.geometry);
  for (int m = 0; m < X.cols(); ++m) {
    if (!(stress_free_modes & (1u << m))) continue;
    const Vector x = X.col(m);
    const double scale = scaleOf(K) * std::max(1.0, x.cwiseAbs().maxCoeff());
    const double f = (K * x).cwiseAbs().maxCoeff();
    if (f > kRelTol * scale) return ::testing::AssertionFailure() << "rigid mode " << m << ": |K x| = " << f << " (scale " << scale << ")";
    const double na = std::abs(e.axialForce(c.geometry, x));
    if (na > kRelTol * scale) return ::testing::AssertionFailure() << "rigid mode " << m << ": axial force " << na;
    if (isTranslation(e, m)) {
      const double g = (G * x).cwiseAbs().maxCoeff();
      if (g > kRelTol * std::max(scaleOf(G), scale)) return ::testing::AssertionFailure() << "rigid translation " << m << ": |G(N) x| = " << g;
    }
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult massIsPositiveSemidefinite(const ElementCase& c) {
  const Matrix M = c.element->mass(c.geometry);
  if (M.isZero(0.0)) return ::testing::AssertionSuccess();
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (M + M.transpose()));
  const double lowest = eig.eigenvalues().minCoeff();
  if (lowest < -kRelTol * scaleOf(M)) return ::testing::AssertionFailure() << "M has the eigenvalue " << lowest;
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult geometricStiffnessIsLinearInN(const ElementCase& c) {
  const Element& e = *c.element;
  const double N = axialForceProbe(e.stiffness(c.geometry)), N2 = -0.61 * N;
  const Matrix G1 = e.geometricStiffness(c.geometry, N), G2 = e.geometricStiffness(c.geometry, 2.0 * N);
  const Matrix G0 = e.geometricStiffness(c.geometry, 0.0);
  const double tol = kRelTol * std::max(scaleOf(G2), scaleOf(G1));
  if (!G0.isZero(0.0)) return ::testing::AssertionFailure() << "G(0) != 0: " << G0.cwiseAbs().maxCoeff();
  if ((G2 - 2.0 * G1).cwiseAbs().maxCoeff() > tol)
    return ::testing::AssertionFailure() << "G(2N) != 2 G(N): " << (G2 - 2.0 * G1).cwiseAbs().maxCoeff();
  const Matrix Gs = e.geometricStiffness(c.geometry, N + N2);
  if ((Gs - G1 - e.geometricStiffness(c.geometry, N2)).cwiseAbs().maxCoeff() > tol)
    return ::testing::AssertionFailure() << "G(N1 + N2) != G(N1) + G(N2)";
  return ::testing::AssertionSuccess();
}

inline Vector randomDisplacements(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  Vector x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

inline ::testing::AssertionResult endForcesAndAxialForceAreLinear(const ElementCase& c) {
  const Element& e = *c.element;
  const Matrix K = e.stiffness(c.geometry);
  const double N = axialForceProbe(K);
  const Vector u = randomDisplacements(e.numDofs(), 1), v = randomDisplacements(e.numDofs(), 2);
  const Vector expected = (K + e.geometricStiffness(c.geometry, N)) * u;
  const Vector f = e.endForces(c.geometry, u, N);
  const double scale = scaleOf(K) * u.cwiseAbs().maxCoeff() * e.numDofs();
  if ((f - expected).cwiseAbs().maxCoeff() > kRelTol * scale)
    return ::testing::AssertionFailure() << "endForces(u, N) != (K + G(N)) u by " << (f - expected).cwiseAbs().maxCoeff();
  if ((e.endForces(c.geometry, u) - K * u).cwiseAbs().maxCoeff() > kRelTol * scale)
    return ::testing::AssertionFailure() << "endForces(u) != K u";
  const double a = e.axialForce(c.geometry, u), b = e.axialForce(c.geometry, v), ab = e.axialForce(c.geometry, u + v);
  const double na = std::abs(a) + std::abs(b) + kRelTol * scale;
  if (std::abs(e.axialForce(c.geometry, 2.0 * u) - 2.0 * a) > kRelTol * na || std::abs(ab - a - b) > kRelTol * na)
    return ::testing::AssertionFailure() << "axialForce is not linear in u: N(u) = " << a << ", N(v) = " << b << ", N(u + v) = " << ab;
  return ::testing::AssertionSuccess();
}

// The same answers every time, also after queries with another geometry.
inline ::testing::AssertionResult queriesArePure(const ElementCase& c) {
  const Element& e = *c.element;
  const Matrix K = e.stiffness(c.geometry), M = e.mass(c.geometry);
  const double N = axialForceProbe(K);
  const Matrix G = e.geometricStiffness(c.geometry, N);
  ElementGeometry other = c.geometry;
  for (Vec3& x : other.coordinates) x = 1.7 * x + Vec3(0.3, -0.2, 0.1);
  (void)e.stiffness(other), (void)e.mass(other), (void)e.geometricStiffness(other, 2.0 * N);
  if (e.stiffness(c.geometry) != K) return ::testing::AssertionFailure() << "stiffness() changed between calls";
  if (e.mass(c.geometry) != M) return ::testing::AssertionFailure() << "mass() changed between calls";
  if (e.geometricStiffness(c.geometry, N) != G) return ::testing::AssertionFailure() << "geometricStiffness() changed";
  return ::testing::AssertionSuccess();
}

template <class F>
bool throwsInputError(F f) {
  try {
    f();
  } catch (const InputError&) {
    return true;
  }
  return false;
}

inline ::testing::AssertionResult rejectsBadGeometryAndSizes(const ElementCase& c) {
  const Element& e = *c.element;
  ElementGeometry more = c.geometry;
  more.coordinates.push_back(Vec3::Zero());
  ElementGeometry nan = c.geometry;
  nan.coordinates.front().x() = std::numeric_limits<double>::quiet_NaN();
  for (const ElementGeometry* g : {&more, &nan}) {
    if (!throwsInputError([&] { (void)e.stiffness(*g); })) return ::testing::AssertionFailure() << "stiffness() took a bad geometry";
    if (!throwsInputError([&] { (void)e.mass(*g); })) return ::testing::AssertionFailure() << "mass() took a bad geometry";
    if (!throwsInputError([&] { (void)e.geometricStiffness(*g, 1.0); }))
      return ::testing::AssertionFailure() << "geometricStiffness() took a bad geometry";
  }
  const Vector wrong = Vector::Zero(e.numDofs() + 1);
  if (!throwsInputError([&] { (void)e.endForces(c.geometry, wrong); })) return ::testing::AssertionFailure() << "endForces() took a wrong size";
  if (!throwsInputError([&] { (void)e.axialForce(c.geometry, wrong); })) return ::testing::AssertionFailure() << "axialForce() took a wrong size";
  return ::testing::AssertionSuccess();
}

template <class Case>
constexpr unsigned stressFreeModes() {
  if constexpr (requires { Case::kStressFreeModes; }) return Case::kStressFreeModes;
  else return ~0u;
}

}  // namespace element

template <class Case>
class ElementContract : public ::testing::Test {
 protected:
  ElementCase c = Case::make();
};

TYPED_TEST_SUITE_P(ElementContract);

TYPED_TEST_P(ElementContract, MatricesAreSymmetric) { EXPECT_TRUE(element::matricesAreSymmetric(this->c)); }
TYPED_TEST_P(ElementContract, RigidBodyMotionsAreStressFree) {
  EXPECT_TRUE(element::rigidBodyMotionsAreStressFree(this->c, element::stressFreeModes<TypeParam>()));
}
TYPED_TEST_P(ElementContract, MassIsPositiveSemidefinite) { EXPECT_TRUE(element::massIsPositiveSemidefinite(this->c)); }
TYPED_TEST_P(ElementContract, GeometricStiffnessIsLinearInTheAxialForce) {
  EXPECT_TRUE(element::geometricStiffnessIsLinearInN(this->c));
}
TYPED_TEST_P(ElementContract, EndForcesAndAxialForceAreLinear) {
  EXPECT_TRUE(element::endForcesAndAxialForceAreLinear(this->c));
}
TYPED_TEST_P(ElementContract, QueriesArePure) { EXPECT_TRUE(element::queriesArePure(this->c)); }
TYPED_TEST_P(ElementContract, RejectsBadGeometryAndSizes) { EXPECT_TRUE(element::rejectsBadGeometryAndSizes(this->c)); }

REGISTER_TYPED_TEST_SUITE_P(ElementContract, MatricesAreSymmetric, RigidBodyMotionsAreStressFree,
                            MassIsPositiveSemidefinite, GeometricStiffnessIsLinearInTheAxialForce,
                            EndForcesAndAxialForceAreLinear, QueriesArePure, RejectsBadGeometryAndSizes);

}  // namespace abut::contracts
