#pragma once
// Domain: the model. Owns structures, nodes, elements, rigid slabs, fixities and
// the gravity axial forces of the elements (for the geometric stiffness).
//
// A *structure* (e.g. one building) is a named group of nodes; elements and
// slabs belong to the structure of their nodes and may not join two structures
// (structures interact only through the contact layer). Per structure the
// reduced model keeps its DOFs contiguous, computes damping separately and
// recovers base reactions about its reference point (by default its mass centre).
//
// Typical use (a one-storey building with a rigid roof slab):
//
//   Domain d;
//   StructureId a = d.AddStructure("A");
//   NodeId base = d.AddNode(a, {0, 0, 0});   d.FixAll(base);
//   NodeId top  = d.AddNode(a, {0, 0, 4});
//   ElementId col = d.AddElement(std::make_unique<elements::FrameElement>(
//       base, top, materials::rectangularSection(0.3, 0.3, E, G), Vec3::UnitX()));
//   ... more columns and beams ...
//   SlabId roof = d.AddRigidSlab(a, {xc, yc, 4}, {top, ...}, m, J);
//   d.SetAxialForce(col, -P);                 // compression P (P-Delta), or
//                                             // RunGravityAnalysis (gravity_analysis.hpp)
//   ReducedModel rm = assemble(d, {});        // reduced_model.hpp: 3 DOF per storey
//
// Ids are dense positions from 0 in their containers; references returned by
// the accessors stay valid until the next Add...() of the same kind.
// Units: kN, m, s, tonne.
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "elements/element.hpp"
#include "elements/rigid_slab.hpp"
#include "lib/model/node.hpp"

namespace abut::inline model {

struct Structure {
  StructureId id;
  std::string name;
  std::optional<Vec3> reference_point;  // for Mz and the Rz influence vector; default: mass centre
};

class Domain {
 public:
  Domain() = default;
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;
  Domain(Domain&&) = default;
  Domain& operator=(Domain&&) = default;

  // --- building the model -------------------------------------------------
  // name: unique, non-empty.
  StructureId AddStructure(std::string name);
  // ndof: 6 (3D) or 3 (2D frame in the x-y plane). All DOFs free, no mass.
  NodeId AddNode(StructureId structure, const Vec3& coordinates, int ndof = 6);
  void Fix(NodeId node, std::initializer_list<Dof> dofs);
  void FixAll(NodeId node);
  // One entry per DOF of the node, >= 0 (replaces the previous nodal mass).
  void SetNodalMass(NodeId node, const Vector& mass);
  // Takes ownership. The element's nodes must exist, have element->dofsPerNode()
  // DOFs and belong to one structure.
  ElementId AddElement(std::unique_ptr<elements::Element> element);
  template <class E, class... Args>
  ElementId Emplace(Args&&... args) {
    return AddElement(std::make_unique<E>(std::forward<Args>(args)...));
  }
  // Rigid in-plane slab: creates its master node at master_point (6 DOFs with
  // uz, rx, ry fixed for 3D slaves, 3 free DOFs for 2D slaves) and slaves the
  // (ux, uy, rz) of `slaves` to it (elements/rigid_slab.hpp). The slaves must
  // belong to `structure`, share one ndof, be free in ux, uy, rz and not be on
  // another slab. mass [t] on Ux, Uy and polar_inertia [t m^2] on Rz.
  SlabId AddRigidSlab(StructureId structure, const Vec3& master_point, std::vector<NodeId> slaves, double mass,
                      double polar_inertia);
  // Gravity axial force of an element (tension positive; a column in compression
  // P gets -P). Used for the geometric stiffness G. Default 0.
  void SetAxialForce(ElementId element, double axial_force);
  void SetReferencePoint(StructureId structure, const Vec3& point);

  // --- queries ---------------------------------------------------------------
  int numStructures() const { return static_cast<int>(structures_.size()); }
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  int numElements() const { return static_cast<int>(elements_.size()); }
  int numSlabs() const { return static_cast<int>(slabs_.size()); }

  const Structure& structure(StructureId id) const;
  // Throws InputError if there is no structure of that name.
  StructureId findStructure(std::string_view name) const;
  const Node& node(NodeId id) const;
  const elements::Element& element(ElementId id) const;
  const elements::RigidSlab& slab(SlabId id) const;
  double axialForce(ElementId id) const;
  StructureId elementStructure(ElementId id) const;
  StructureId slabStructure(SlabId id) const;
  // The slab a node is slaved to, if any.
  std::optional<SlabId> slabOf(NodeId node) const;
  // Coordinates of the element's nodes.
  elements::ElementGeometry geometry(ElementId id) const;
  // Elements attached to a node.
  const std::vector<ElementId>& elementsAt(NodeId node) const;

 private:
  Node& mutableNode(NodeId id, const char* what);
  void CheckStructure(StructureId id, const char* what) const;

  std::vector<Structure> structures_;
  std::vector<Node> nodes_;
  std::vector<std::unique_ptr<elements::Element>> elements_;
  std::vector<StructureId> element_structure_;
  std::vector<double> axial_forces_;
  std::vector<elements::RigidSlab> slabs_;
  std::vector<StructureId> slab_structure_;
  std::vector<std::optional<SlabId>> node_slab_;
  std::vector<std::vector<ElementId>> node_elements_;
};

}  // namespace abut::model
