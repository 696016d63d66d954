#include "elements/frame_element.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <memory>

#include "lib/core/errors.hpp"

namespace abut::elements {

namespace {
// In-plane DOFs (ux, uy, rz of both nodes) among the 12 of a 3D member.
constexpr std::array<int, 6> kPlanarDofs = {0, 1, 5, 6, 7, 11};

// Adds the 4x4 bending-type block b on local DOFs idx (symmetric placement).
void AddBlock(Matrix& k, const std::array<int, 4>& idx, const Eigen::Matrix4d& b) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) k(idx[r], idx[c]) += b(r, c);
}
void AddBar(Matrix& k, int a, int b, double s) {
  k(a, a) += s;
  k(b, b) += s;
  k(a, b) -= s;
  k(b, a) -= s;
}
// Mirror of an x-y bending block for the x-z plane: theta_y = -dw/dx flips the
// sign of every translation-rotation coupling.
Eigen::Matrix4d mirror(const Eigen::Matrix4d& b) {
  Eigen::Matrix4d s = Eigen::Vector4d(1, -1, 1, -1).asDiagonal();
  return s * b * s;
}
constexpr std::array<int, 4> kXY = {1, 5, 7, 11};  // v1 tz1 v2 tz2
constexpr std::array<int, 4> kXZ = {2, 4, 8, 10};  // w1 ty1 w2 ty2
}  // namespace

FrameElement::FrameElement(NodeId i, NodeId j, const materials::ElasticSection& section, const Vec3& vy,
                           Options options)
    : Element({i, j}, options.planar ? 3 : 6, "FrameElement"),
      section_(section),
      transformation_(options.planar ? Vec3::UnitY() : vy),
      options_(options) {
  section_.Validate("FrameElement.section");
  if (!(std::isfinite(options_.mass_per_length) && options_.mass_per_length >= 0.0))
    throw InputError("<api>", "FrameElement.options.mass_per_length", fmt::format("{}", options_.mass_per_length),
                     "a finite mass per length >= 0 [t/m]");
  if (i == j) throw InputError("<api>", "FrameElement.nodes", fmt::format("{}, {}", i.value, j.value), "two distinct nodes");
}

std::unique_ptr<FrameElement> FrameElement::planar(NodeId i, NodeId j, const materials::ElasticSection& section,
                                                   Options options) {
  options.planar = true;
  return std::make_unique<FrameElement>(i, j, section, Vec3::UnitY(), options);
}

std::unique_ptr<FrameElement> FrameElement::planar(NodeId i, NodeId j, const materials::ElasticSection& section) {
  return planar(i, j, section, Options{});
}

std::unique_ptr<Element> FrameElement::FromParameters(Parameters& p, ElementContext& context) {
  const auto [i, j] = twoNodes(p, context);
  const materials::ElasticSection& section = context.section(p.string("section"), p.field("section"));
  Options o;
  o.planar = p.boolean("planar", false);
  o.mass_per_length = p.number("mass_per_length", 0.0);
  p.Check(o.mass_per_length >= 0.0, "mass_per_length", "a mass per unit length >= 0 [t/m]");
  o.mass = p.choice("mass", {"consistent", "lumped"}, "consistent") == "consistent" ? FrameMass::kConsistent
                                                                                  : FrameMass::kLumped;
  o.geometric = p.choice("geometric", {"string", "consistent"}, "string") == "string"
                    ? FrameGeometricStiffness::kString
                    : FrameGeometricStiffness::kConsistent;
  const int ndof = o.planar ? 3 : 6;
  p.Check(i.ndof == ndof && j.ndof == ndof, "nodes",
          o.planar ? "two 3-DOF nodes (a planar frame)" : "two 6-DOF nodes (a 3D frame; \"planar\": true for 3-DOF)");
  const Vec3 xi = i.coordinates, xj = j.coordinates;
  p.Check((xj - xi).norm() > 0.0, "nodes", "two nodes at different points (a member of length > 0)");
  std::unique_ptr<FrameElement> e;
  if (o.planar) {
    p.Check(!p.has("vy"), "vy", "no \"vy\" for a planar member (its local y is Z x e_x)");
    e = planar(i.id, j.id, section, o);
  } else {
    Vec3 vy = FrameTransformation::defaultVy(xi, xj);
    if (p.has("vy")) {
      const std::vector<double> v = p.numbers("vy", 3);
      vy = Vec3(v[0], v[1], v[2]);
    }
    const double parallel = (xj - xi).normalized().cross(vy).norm();
    p.Check(parallel >= 1e-8 * vy.norm() && vy.norm() != 0.0, "vy",
            "a non-zero local-y orientation vector not parallel to the member");
    e = std::make_unique<FrameElement>(i.id, j.id, section, vy, o);
  }
  context.SetAxialForce(p.number("axial_force", 0.0));
  return e;
}

Matrix FrameElement::localStiffness(double L) const {
  const auto& s = section_;
  Matrix k = Matrix::Zero(12, 12);
  AddBar(k, 0, 6, s.E * s.A / L);
  AddBar(k, 3, 9, s.G * s.J / L);
  auto bending = [L](double EI) {
    const double L2 = L * L;
    Eigen::Matrix4d b;
    b << 12, 6 * L, -12, 6 * L,  //
        6 * L, 4 * L2, -6 * L, 2 * L2,  //
        -12, -6 * L, 12, -6 * L,  //
        6 * L, 2 * L2, -6 * L, 4 * L2;
    return Eigen::Matrix4d(b * (EI / (L2 * L)));
  };
  AddBlock(k, kXY, bending(s.E * s.Iz));
  AddBlock(k, kXZ, mirror(bending(s.E * s.Iy)));
  return k;
}

Matrix FrameElement::localGeometricStiffness(double L, double N) const {
  Matrix g = Matrix::Zero(12, 12);
  if (options_.geometric == FrameGeometricStiffness::kString) {
    AddBar(g, 1, 7, N / L);
    AddBar(g, 2, 8, N / L);
    return g;
  }
  const double L2 = L * L;
  Eigen::Matrix4d b;
  b << 36, 3 * L, -36, 3 * L,  //
      3 * L, 4 * L2, -3 * L, -L2,  //
      -36, -3 * L, 36, -3 * L,  //
      3 * L, -L2, -3 * L, 4 * L2;
  b *= N / (30.0 * L);
  AddBlock(g, kXY, b);
  AddBlock(g, kXZ, mirror(b));
  return g;
}

Matrix FrameElement::localMass(double L) const {
  const double mb = options_.mass_per_length;
  Matrix m = Matrix::Zero(12, 12);
  if (mb == 0.0) return m;
  if (options_.mass == FrameMass::kLumped) {
    for (int d : {0, 1, 2, 6, 7, 8}) m(d, d) = mb * L / 2.0;
    return m;
  }
  auto pair = [&m](int a, int b, double s) {
    m(a, a) += 2 * s;
    m(b, b) += 2 * s;
    m(a, b) += s;
    m(b, a) += s;
  };
  pair(0, 6, mb * L / 6.0);
  const double r2 = (section_.Iy + section_.Iz) / section_.A;
  pair(3, 9, mb * L * r2 / 6.0);
  const double L2 = L * L;
  Eigen::Matrix4d b;
  b << 156, 22 * L, 54, -13 * L,  //
      22 * L, 4 * L2, 13 * L, -3 * L2,  //
      54, 13 * L, 156, -22 * L,  //
      -13 * L, -3 * L2, -22 * L, 4 * L2;
  b *= mb * L / 420.0;
  AddBlock(m, kXY, b);
  AddBlock(m, kXZ, mirror(b));
  return m;
}

FrameTransformation FrameElement::transformationFor(const ElementGeometry& geometry) const {
  if (!options_.planar) return transformation_;
  const Vec3& xi = geometry.coordinates[0];
  const Vec3& xj = geometry.coordinates[1];
  const double L = FrameTransformation::length(xi, xj);
  // A planar member must lie in a plane z = const (relative tolerance 1e-12 of L).
  if (std::abs(xj.z() - xi.z()) > 1e-12 * L)
    throw InputError("<api>", name() + ".geometry", fmt::format("z_i = {}, z_j = {}", xi.z(), xj.z()),
                     "a planar member in a plane z = const");
  return FrameTransformation(Vec3::UnitZ().cross((xj - xi) / L));
}

Matrix FrameElement::toGlobal(const Matrix& a_local, const ElementGeometry& geometry) const {
  const Vec3& xi = geometry.coordinates[0];
  const Vec3& xj = geometry.coordinates[1];
  Matrix a = transformationFor(geometry).toGlobal(a_local, xi, xj);
  if (!options_.planar) return a;
  Matrix p(6, 6);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) p(r, c) = a(kPlanarDofs[r], kPlanarDofs[c]);
  return p;
}

Vector FrameElement::expand(const Vector& u) const {
  if (!options_.planar) return u;
  Vector full = Vector::Zero(12);
  for (int r = 0; r < 6; ++r) full(kPlanarDofs[r]) = u(r);
  return full;
}

Matrix FrameElement::doStiffness(const ElementGeometry& geometry) const {
  const double L = FrameTransformation::length(geometry.coordinates[0], geometry.coordinates[1]);
  return toGlobal(localStiffness(L), geometry);
}

Matrix FrameElement::doMass(const ElementGeometry& geometry) const {
  const double L = FrameTransformation::length(geometry.coordinates[0], geometry.coordinates[1]);
  return toGlobal(localMass(L), geometry);
}

Matrix FrameElement::doGeometricStiffness(const ElementGeometry& geometry, double axial_force) const {
  const double L = FrameTransformation::length(geometry.coordinates[0], geometry.coordinates[1]);
  return toGlobal(localGeometricStiffness(L, axial_force), geometry);
}

Vector FrameElement::localEndForces(const ElementGeometry& geometry, const Vector& u, double axial_force) const {
  if (geometry.coordinates.size() != 2)
    throw InputError("<api>", name() + ".geometry", fmt::format("{} coordinates", geometry.coordinates.size()), "2");
  if (u.size() != numDofs())
    throw InputError("<api>", name() + ".u", fmt::format("size {}", u.size()), fmt::format("size {}", numDofs()));
  const Vec3& xi = geometry.coordinates[0];
  const Vec3& xj = geometry.coordinates[1];
  const double L = FrameTransformation::length(xi, xj);
  const Vector u_local = transformationFor(geometry).transformation12(xi, xj) * expand(u);
  Matrix k = localStiffness(L);
  if (axial_force != 0.0) k += localGeometricStiffness(L, axial_force);
  return k * u_local;
}

double FrameElement::doAxialForce(const ElementGeometry& geometry, const Vector& u) const {
  // Tension positive: the axial end force at node j (local x).
  return localEndForces(geometry, u)(6);
}

}  // namespace abut::elements
