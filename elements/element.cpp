#include "elements/element.hpp"

#include <fmt/format.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::elements {

Element::Element(std::vector<NodeId> nodes, int dofs_per_node, std::string name)
    : nodes_(std::move(nodes)), dofs_per_node_(dofs_per_node), name_(std::move(name)) {
  if (nodes_.empty()) throw InputError("<api>", name_ + ".nodes", "[]", "at least one node");
  if (dofs_per_node_ != 3 && dofs_per_node_ != 6)
    throw InputError("<api>", name_ + ".dofs_per_node", std::to_string(dofs_per_node_), "3 (2D frame) or 6 (3D)");
  for (const NodeId& n : nodes_)
    if (!n.valid()) throw InputError("<api>", name_ + ".nodes", std::to_string(n.value), "a valid NodeId");
}

Matrix Element::stiffness(const ElementGeometry& geometry) const {
  CheckGeometry(geometry);
  Matrix k = doStiffness(geometry);
  CheckSize(k, "stiffness");
  return k;
}

Matrix Element::mass(const ElementGeometry& geometry) const {
  CheckGeometry(geometry);
  Matrix m = doMass(geometry);
  CheckSize(m, "mass");
  return m;
}

Matrix Element::geometricStiffness(const ElementGeometry& geometry, double axial_force) const {
  CheckGeometry(geometry);
  if (!std::isfinite(axial_force))
    throw InputError("<api>", name_ + ".axial_force", fmt::format("{}", axial_force), "a finite force [kN]");
  Matrix g = doGeometricStiffness(geometry, axial_force);
  CheckSize(g, "geometric stiffness");
  return g;
}

Vector Element::endForces(const ElementGeometry& geometry, const Vector& u, double axial_force) const {
  if (u.size() != numDofs())
    throw InputError("<api>", name_ + ".u", fmt::format("size {}", u.size()), fmt::format("size {}", numDofs()));
  Matrix k = stiffness(geometry);
  if (axial_force != 0.0) k += geometricStiffness(geometry, axial_force);
  return k * u;
}

double Element::axialForce(const ElementGeometry& geometry, const Vector& u) const {
  CheckGeometry(geometry);
  if (u.size() != numDofs())
    throw InputError("<api>", name_ + ".u", fmt::format("size {}", u.size()), fmt::format("size {}", numDofs()));
  return doAxialForce(geometry, u);
}

Matrix Element::doMass(const ElementGeometry&) const { return Matrix::Zero(numDofs(), numDofs()); }

Matrix Element::doGeometricStiffness(const ElementGeometry&, double) const {
  return Matrix::Zero(numDofs(), numDofs());
}

double Element::doAxialForce(const ElementGeometry&, const Vector&) const { return 0.0; }

void Element::CheckGeometry(const ElementGeometry& geometry) const {
  if (geometry.coordinates.size() != nodes_.size())
    throw InputError("<api>", name_ + ".geometry", fmt::format("{} coordinates", geometry.coordinates.size()),
                     fmt::format("{} (one per node)", nodes_.size()));
  for (const Vec3& x : geometry.coordinates)
    if (!x.allFinite()) throw InputError("<api>", name_ + ".geometry", "non-finite coordinate", "finite coordinates");
}

void Element::CheckSize(const Matrix& m, const char* what) const {
  ABUT_ASSERT(m.rows() == numDofs() && m.cols() == numDofs(), "{} {} is {}x{}, expected {}x{}", name_, what,
              m.rows(), m.cols(), numDofs(), numDofs());
}

}  // namespace abut::elements
