#include "lib/model/domain.hpp"

#include <fmt/format.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::inline model {

StructureId Domain::AddStructure(std::string name) {
  if (name.empty()) throw InputError("<api>", "Domain.AddStructure.name", "", "a non-empty name");
  for (const Structure& s : structures_)
    if (s.name == name) throw InputError("<api>", "Domain.AddStructure.name", name, "a name not used before");
  StructureId id(numStructures());
  structures_.push_back(Structure{id, std::move(name), std::nullopt});
  return id;
}

void Domain::CheckStructure(StructureId id, const char* what) const {
  if (id.value < 0 || id.value >= numStructures())
    throw InputError("<api>", what, std::to_string(id.value), fmt::format("a StructureId in [0, {})", numStructures()));
}

NodeId Domain::AddNode(StructureId structure, const Vec3& coordinates, int ndof) {
  CheckStructure(structure, "Domain.AddNode.structure");
  if (ndof != 3 && ndof != 6) throw InputError("<api>", "Domain.AddNode.ndof", std::to_string(ndof), "3 or 6");
  if (!coordinates.allFinite()) throw InputError("<api>", "Domain.AddNode.coordinates", "non-finite", "finite coordinates [m]");
  Node n;
  n.id = NodeId(numNodes());
  n.structure = structure;
  n.coordinates = coordinates;
  n.ndof = ndof;
  n.mass = Vector::Zero(ndof);
  nodes_.push_back(n);
  node_slab_.emplace_back();
  node_elements_.emplace_back();
  return n.id;
}

Node& Domain::mutableNode(NodeId id, const char* what) {
  if (id.value < 0 || id.value >= numNodes())
    throw InputError("<api>", what, std::to_string(id.value), fmt::format("a NodeId in [0, {})", numNodes()));
  return nodes_[static_cast<std::size_t>(id.value)];
}

const Node& Domain::node(NodeId id) const {
  if (id.value < 0 || id.value >= numNodes())
    throw InputError("<api>", "Domain.node", std::to_string(id.value), fmt::format("a NodeId in [0, {})", numNodes()));
  return nodes_[static_cast<std::size_t>(id.value)];
}

void Domain::Fix(NodeId id, std::initializer_list<Dof> dofs) {
  Node& n = mutableNode(id, "Domain.Fix.node");
  for (Dof d : dofs) {
    const int i = dofIndex(n.ndof, d);
    if (i < 0)
      throw InputError("<api>", "Domain.Fix.dof", std::string(dofName(d)),
                       fmt::format("a DOF of node {} (ndof {})", id.value, n.ndof));
    if (node_slab_[static_cast<std::size_t>(id.value)] && (d == Dof::kUx || d == Dof::kUy || d == Dof::kRz))
      throw InputError("<api>", "Domain.Fix.dof", std::string(dofName(d)),
                       fmt::format("a DOF not slaved to a rigid slab (node {} is on slab {})", id.value,
                                   node_slab_[static_cast<std::size_t>(id.value)]->value));
    n.fixed[static_cast<std::size_t>(i)] = true;
  }
}

void Domain::FixAll(NodeId id) {
  Node& n = mutableNode(id, "Domain.FixAll.node");
  if (node_slab_[static_cast<std::size_t>(id.value)])
    throw InputError("<api>", "Domain.FixAll.node", std::to_string(id.value), "a node not on a rigid slab");
  for (int i = 0; i < n.ndof; ++i) n.fixed[static_cast<std::size_t>(i)] = true;
}

void Domain::SetNodalMass(NodeId id, const Vector& mass) {
  Node& n = mutableNode(id, "Domain.SetNodalMass.node");
  if (mass.size() != n.ndof)
    throw InputError("<api>", "Domain.SetNodalMass.mass", fmt::format("size {}", mass.size()),
                     fmt::format("size {} (one per DOF)", n.ndof));
  for (int i = 0; i < mass.size(); ++i)
    if (!(std::isfinite(mass(i)) && mass(i) >= 0.0))
      throw InputError("<api>", fmt::format("Domain.SetNodalMass.mass[{}]", i), fmt::format("{}", mass(i)),
                       "a finite mass >= 0");
  n.mass = mass;
}

ElementId Domain::AddElement(std::unique_ptr<elements::Element> element) {
  if (!element) throw InputError("<api>", "Domain.AddElement.element", "null", "an element");
  const auto& en = element->nodes();
  StructureId s;
  for (std::size_t k = 0; k < en.size(); ++k) {
    const Node& n = node(en[k]);
    if (n.ndof != element->dofsPerNode())
      throw InputError("<api>", fmt::format("{}.nodes[{}]", element->name(), k),
                       fmt::format("node {} with {} DOFs", n.id.value, n.ndof),
                       fmt::format("a node with {} DOFs", element->dofsPerNode()));
    if (k == 0) s = n.structure;
    if (n.structure != s)
      throw InputError("<api>", fmt::format("{}.nodes", element->name()),
                       fmt::format("nodes of structures '{}' and '{}'", structure(s).name, structure(n.structure).name),
                       "nodes of one structure (structures interact only through interfaces)");
  }
  ElementId id(numElements());
  for (const NodeId& n : en) node_elements_[static_cast<std::size_t>(n.value)].push_back(id);
  elements_.push_back(std::move(element));
  element_structure_.push_back(s);
  axial_forces_.push_back(0.0);
  return id;
}

SlabId Domain::AddRigidSlab(StructureId structure_id, const Vec3& master_point, std::vector<NodeId> slaves,
                            double mass, double polar_inertia) {
  CheckStructure(structure_id, "Domain.AddRigidSlab.structure");
  if (slaves.empty()) throw InputError("<api>", "Domain.AddRigidSlab.slaves", "[]", "at least one slave node");
  const int ndof = node(slaves.front()).ndof;
  const SlabId id(numSlabs());
  for (const NodeId& sid : slaves) {
    const Node& n = node(sid);
    if (n.structure != structure_id)
      throw InputError("<api>", "Domain.AddRigidSlab.slaves", fmt::format("node {} of structure '{}'", sid.value,
                                                                            structure(n.structure).name),
                       fmt::format("nodes of structure '{}'", structure(structure_id).name));
    if (n.ndof != ndof)
      throw InputError("<api>", "Domain.AddRigidSlab.slaves", fmt::format("node {} with {} DOFs", sid.value, n.ndof),
                       fmt::format("nodes with {} DOFs like the first slave", ndof));
    if (node_slab_[static_cast<std::size_t>(sid.value)])
      throw InputError("<api>", "Domain.AddRigidSlab.slaves", fmt::format("node {}", sid.value),
                       fmt::format("a node not yet on a slab (it is on slab {})",
                                   node_slab_[static_cast<std::size_t>(sid.value)]->value));
    for (int i : elements::RigidSlab::slavedDofs(ndof))
      if (n.isFixed(i))
        throw InputError("<api>", "Domain.AddRigidSlab.slaves",
                         fmt::format("node {} with {} fixed", sid.value, dofName(dofAt(ndof, i))),
                         "slave nodes free in ux, uy, rz");
  }
  // The RigidSlab checks the rest (distinct slaves, mass >= 0) before the
  // master node exists, so that a rejected slab leaves the Domain unchanged.
  elements::RigidSlab slab(NodeId(numNodes()), master_point, slaves, mass, polar_inertia);
  const NodeId master = AddNode(structure_id, master_point, ndof);
  ABUT_ASSERT(master == slab.masterNode(), "master node id {}", master.value);
  if (ndof == 6) Fix(master, {Dof::kUz, Dof::kRx, Dof::kRy});
  for (const NodeId& sid : slaves) node_slab_[static_cast<std::size_t>(sid.value)] = id;
  slabs_.push_back(std::move(slab));
  slab_structure_.push_back(structure_id);
  return id;
}

void Domain::SetAxialForce(ElementId id, double axial_force) {
  (void)element(id);
  if (!std::isfinite(axial_force))
    throw InputError("<api>", "Domain.SetAxialForce.axial_force", fmt::format("{}", axial_force), "a finite force [kN]");
  axial_forces_[static_cast<std::size_t>(id.value)] = axial_force;
}

void Domain::SetReferencePoint(StructureId id, const Vec3& point) {
  CheckStructure(id, "Domain.SetReferencePoint.structure");
  if (!point.allFinite()) throw InputError("<api>", "Domain.SetReferencePoint.point", "non-finite", "finite coordinates");
  structures_[static_cast<std::size_t>(id.value)].reference_point = point;
}

const Structure& Domain::structure(StructureId id) const {
  CheckStructure(id, "Domain.structure");
  return structures_[static_cast<std::size_t>(id.value)];
}

StructureId Domain::findStructure(std::string_view name) const {
  for (const Structure& s : structures_)
    if (s.name == name) return s.id;
  throw InputError("<api>", "Domain.findStructure.name", std::string(name), "the name of a structure of the model");
}

const elements::Element& Domain::element(ElementId id) const {
  if (id.value < 0 || id.value >= numElements())
    throw InputError("<api>", "Domain.element", std::to_string(id.value), fmt::format("an ElementId in [0, {})", numElements()));
  return *elements_[static_cast<std::size_t>(id.value)];
}

const elements::RigidSlab& Domain::slab(SlabId id) const {
  if (id.value < 0 || id.value >= numSlabs())
    throw InputError("<api>", "Domain.slab", std::to_string(id.value), fmt::format("a SlabId in [0, {})", numSlabs()));
  return slabs_[static_cast<std::size_t>(id.value)];
}

double Domain::axialForce(ElementId id) const {
  (void)element(id);
  return axial_forces_[static_cast<std::size_t>(id.value)];
}

StructureId Domain::elementStructure(ElementId id) const {
  (void)element(id);
  return element_structure_[static_cast<std::size_t>(id.value)];
}

StructureId Domain::slabStructure(SlabId id) const {
  (void)slab(id);
  return slab_structure_[static_cast<std::size_t>(id.value)];
}

std::optional<SlabId> Domain::slabOf(NodeId id) const {
  (void)node(id);
  return node_slab_[static_cast<std::size_t>(id.value)];
}

elements::ElementGeometry Domain::geometry(ElementId id) const {
  elements::ElementGeometry g;
  for (const NodeId& n : element(id).nodes()) g.coordinates.push_back(node(n).coordinates);
  return g;
}

const std::vector<ElementId>& Domain::elementsAt(NodeId id) const {
  (void)node(id);
  return node_elements_[static_cast<std::size_t>(id.value)];
}

}  // namespace abut::model
