#pragma once
// Element: the abstract interface of everything that contributes stiffness,
// mass or geometric stiffness between nodes.
//
// An element connects nodes() (ids into the Domain) and uses dofsPerNode() DOFs at
// each of them, in the node's own order:
//   6 DOFs (3D node):           ux, uy, uz, rx, ry, rz
//   3 DOFs (2D frame, x-y plane): ux, uy, rz
// Its matrices are in GLOBAL axes, ordered node by node (node 0's DOFs first),
// size numDofs() = nodes().size() * dofsPerNode().
//
// The element does not store coordinates: the Domain passes an ElementGeometry
// (the coordinates of nodes(), same order) to every query, so that an element
// never duplicates or caches node data. Queries are const and pure.
//
// Sign conventions:
//   endForces(u) = (K + G(N)) u are the forces the nodes exert ON the element
//   (the element's resisting forces), global axes. At a support the reaction
//   (force of the support on the structure) is the sum of the end forces of the
//   elements meeting there, minus the applied nodal load.
//   Axial force N: tension positive. A column carrying compression P has N = -P;
//   its geometric stiffness is then destabilising.
//
// Units: kN, m, s, tonne, rad.
//
// Extending: derive from Element, implement doStiffness() (and doMass(),
// doGeometricStiffness(), doAxialForce() where they are not zero), mark the class
// final, add it with Domain::AddElement(std::make_unique<MyElement>(...)).
// The public functions are non-virtual: they check the geometry and the sizes of
// what the implementation returns (NVI).
#include <string>
#include <vector>

#include "lib/core/types.hpp"

namespace abut::elements {

// Coordinates of an element's nodes, in the order of Element::nodes().
struct ElementGeometry {
  std::vector<Vec3> coordinates;
};

class Element {
 public:
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  const std::vector<NodeId>& nodes() const { return nodes_; }
  int dofsPerNode() const { return dofs_per_node_; }
  int numDofs() const { return static_cast<int>(nodes_.size()) * dofs_per_node_; }
  // A label for messages (default: the type name, e.g. "FrameElement").
  const std::string& name() const { return name_; }
  void SetName(std::string name) { name_ = std::move(name); }

  // Elastic stiffness, global axes, numDofs() x numDofs(), symmetric.
  Matrix stiffness(const ElementGeometry& geometry) const;
  // Mass, global axes (zero for a massless element).
  Matrix mass(const ElementGeometry& geometry) const;
  // Geometric stiffness for the axial force N (tension positive); zero for
  // elements that carry no axial force.
  Matrix geometricStiffness(const ElementGeometry& geometry, double axial_force) const;
  // Global end forces (K + G(N)) u for the element displacements u (global axes,
  // element DOF order).
  Vector endForces(const ElementGeometry& geometry, const Vector& u, double axial_force = 0.0) const;
  // Axial force (tension positive) produced by the displacements u; 0 for
  // elements without an axial force.
  double axialForce(const ElementGeometry& geometry, const Vector& u) const;

 protected:
  // nodes: at least one; dofs_per_node: 3 or 6.
  Element(std::vector<NodeId> nodes, int dofs_per_node, std::string name);

 private:
  virtual Matrix doStiffness(const ElementGeometry& geometry) const = 0;
  virtual Matrix doMass(const ElementGeometry& geometry) const;
  virtual Matrix doGeometricStiffness(const ElementGeometry& geometry, double axial_force) const;
  virtual double doAxialForce(const ElementGeometry& geometry, const Vector& u) const;

  void CheckGeometry(const ElementGeometry& geometry) const;
  void CheckSize(const Matrix& m, const char* what) const;

  std::vector<NodeId> nodes_;
  int dofs_per_node_;
  std::string name_;
};

}  // namespace abut::elements
