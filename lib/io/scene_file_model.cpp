// The model part of a scene file: sections, structures, nodes, the elements
// (created by kind through elements/element_registry.hpp), rigid slabs, damping
// (docs/scene-format.md, sections 3-5).
#include "lib/io/scene_file_model.hpp"

#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "elements/element_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/json_parameters.hpp"
#include "materials/elastic_section.hpp"

namespace abut::inline io::scene_file {

using nlohmann::json;

namespace {

const json kEmptyArray = json::array();

// ------------------------------------------------------------------ sections

materials::ElasticSection ReadSection(ObjectReader& r) {
  const std::string type = r.choice("type", {"rectangular", "elastic"});
  auto positive = [&r](const char* key, const char* what) {
    const double x = r.number(key);
    r.Check(x > 0.0, key, fmt::format("{} > 0", what));
    return x;
  };
  materials::ElasticSection s;
  if (type == "rectangular") {
    const double dy = positive("dy", "the side along local y [m]");
    const double dz = positive("dz", "the side along local z [m]");
    const double E = positive("E", "Young's modulus [kN/m^2]");
    const double G = positive("G", "the shear modulus [kN/m^2]");
    s = materials::rectangularSection(dy, dz, E, G);
  } else {
    s.E = positive("E", "Young's modulus [kN/m^2]");
    s.G = positive("G", "the shear modulus [kN/m^2]");
    s.A = positive("A", "the area [m^2]");
    s.Iy = positive("Iy", "the second moment about local y [m^4]");
    s.Iz = positive("Iz", "the second moment about local z [m^4]");
    s.J = positive("J", "the torsion constant [m^4]");
  }
  r.Finish();
  return s;
}

std::map<std::string, materials::ElasticSection> ReadSections(ObjectReader& root) {
  std::map<std::string, materials::ElasticSection> sections;
  const json* all = root.optional("sections");
  if (all == nullptr) return sections;
  if (!all->is_object()) root.Fail("sections", "an object {\"name\": {section}, ...}");
  for (const auto& [name, value] : all->items()) {
    ObjectReader r(value, root.source(), childPointer(root.pointer("sections"), name));
    sections.emplace(name, ReadSection(r));
  }
  return sections;
}

// ------------------------------------------------------------------ nodes

struct NodeInfo {
  NodeId id;
  StructureId structure;
  int ndof;
};

// Reads one structure; its element entries are created through the element
// registry, for which it resolves the node and section ids.
class StructureReader final : public elements::ElementContext {
 public:
  StructureReader(Scene& scene, ModelNames& names, const std::map<std::string, materials::ElasticSection>& sections)
      : scene_(scene), domain_(scene.domain), names_(names), sections_(sections) {}

  void Read(ObjectReader& s) {
    source_ = s.source();
    const std::string name = s.string("name");
    if (names_.structures.count(name) > 0) s.Fail("name", "a structure name not used by another structure");
    structure_ = domain_.AddStructure(name);
    names_.structures.emplace(name, structure_);
    if (s.has("reference_point")) domain_.SetReferencePoint(structure_, s.point("reference_point"));

    const json& nodes = s.array("nodes");
    if (nodes.empty()) s.Fail("nodes", "at least one node");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      ObjectReader n(nodes[i], source_, childPointer(s.pointer("nodes"), i));
      ReadNode(n);
    }
    const auto& kinds = elements::elementRegistry();
    for (const auto& kind : kinds.entries()) {
      // A kind's array is a structure key: it must not take one of the structure's own.
      for (const char* taken : {"name", "reference_point", "nodes", "slabs", "damping"})
        if (kind.name == taken)
          throw InputError("<api>", "element kind name", kind.name, "a name that is not a structure field");
      ForEach(s, kind.name, [&](ObjectReader& r) { ReadElement(kind.name, r); });
    }
    ForEach(s, "slabs", [this](ObjectReader& r) { ReadSlab(r); });
    if (s.has("damping")) {
      ObjectReader d = s.object("damping");
      scene_.structure_damping[name] = ReadDamping(d);
    }
    s.Finish(fmt::format(
        "no such field here: a structure has name, reference_point, nodes, slabs, damping and the arrays of the "
        "registered element kinds {} (docs/scene-format.md)",
        kinds.list()));
  }

  // ElementContext: this structure's nodes and the top-level sections.
  elements::ElementNode node(const std::string& id, const std::string& field) const override {
    const NodeInfo& n = nodeOf(json(id), field);
    return {n.id, n.ndof, domain_.node(n.id).coordinates};
  }
  const materials::ElasticSection& section(const std::string& name, const std::string& field) const override {
    const auto it = sections_.find(name);
    if (it == sections_.end())
      FailAt(source_, field, json(name), "the name of a section defined in the top-level \"sections\"");
    return it->second;
  }
  void SetAxialForce(double axial_force) override { axial_force_ = axial_force; }

 private:
  template <class F>
  void ForEach(ObjectReader& s, const std::string& key, F&& f) {
    const json& items = s.array(key, kEmptyArray);
    for (std::size_t i = 0; i < items.size(); ++i) {
      ObjectReader r(items[i], source_, childPointer(s.pointer(key), i));
      f(r);
    }
  }

  void ReadNode(ObjectReader& n) {
    const std::string id = n.string("id");
    names_.Claim(id, source_, n.pointer("id"));
    const Vec3 xyz = n.point("xyz");
    const int ndof = n.integer("ndof", 6);
    n.Check(ndof == 3 || ndof == 6, "ndof", "3 (2D frame in the x-y plane: ux, uy, rz) or 6 (3D)");
    const NodeId node = domain_.AddNode(structure_, xyz, ndof);
    node_info_.emplace(id, NodeInfo{node, structure_, ndof});
    names_.nodes.emplace(id, node);

    if (const json* fix = n.optional("fix")) {
      const std::string expected =
          ndof == 6 ? "\"all\" or an array of DOF names from \"ux\", \"uy\", \"uz\", \"rx\", \"ry\", \"rz\""
                    : "\"all\" or an array of DOF names from \"ux\", \"uy\", \"rz\" (a 3-DOF node)";
      if (fix->is_string() && fix->get<std::string>() == "all") {
        domain_.FixAll(node);
      } else if (fix->is_array()) {
        for (std::size_t k = 0; k < fix->size(); ++k) {
          const std::string p = childPointer(n.pointer("fix"), k);
          const json& item = (*fix)[k];
          bool found = false;
          for (int i = 0; i < ndof && item.is_string(); ++i) {
            const Dof d = dofAt(ndof, i);
            if (dofName(d) == item.get<std::string>()) {
              domain_.Fix(node, {d});
              found = true;
            }
          }
          if (!found) FailAt(source_, p, item, expected);
        }
      } else {
        n.Fail("fix", expected);
      }
    }
    if (n.has("mass")) {
      const std::vector<double> m = n.numbers("mass", ndof);
      for (double x : m) n.Check(x >= 0.0, "mass", "masses >= 0 ([t] on translations, [t m^2] on rotations)");
      domain_.SetNodalMass(node, Eigen::Map<const Vector>(m.data(), ndof));
    }
    n.Finish();
  }

  // A node of this structure named at value (pointer for messages).
  const NodeInfo& nodeOf(const json& value, const std::string& pointer) const {
    const std::string id = stringAt(value, source_, pointer);
    const auto it = node_info_.find(id);
    if (it == node_info_.end() || it->second.structure != structure_)
      FailAt(source_, pointer, value, "the id of a node of this structure (defined in its \"nodes\")");
    return it->second;
  }

  // One entry of the array of element kind `kind`; its "id" names the element.
  void ReadElement(const std::string& kind, const ObjectReader& r) {
    JsonParameters p(r.value(), source_, r.pointer() + "/", "element '" + kind + "'");
    const std::string id = p.has("id") ? p.string("id") : std::string();
    axial_force_ = 0.0;
    std::unique_ptr<elements::Element> e = elements::elementRegistry().Create(kind, p, *this);
    if (!id.empty()) {
      names_.Claim(id, source_, p.field("id"));
      e->SetName(id);
    }
    const ElementId element =
        GuardInput(source_, r.pointer(), r.value(), [&] { return domain_.AddElement(std::move(e)); });
    if (axial_force_ != 0.0) domain_.SetAxialForce(element, axial_force_);
  }

  void ReadSlab(ObjectReader& r) {
    const std::string id = r.string("id");
    names_.Claim(id, source_, r.pointer("id"));
    const json& slaves_json = r.array("slaves");
    if (slaves_json.empty()) r.Fail("slaves", "at least one slave node id");
    std::vector<NodeId> slaves;
    Vec3 centroid = Vec3::Zero();
    for (std::size_t k = 0; k < slaves_json.size(); ++k) {
      const NodeInfo& n = nodeOf(slaves_json[k], childPointer(r.pointer("slaves"), k));
      slaves.push_back(n.id);
      centroid += domain_.node(n.id).coordinates;
    }
    centroid /= static_cast<double>(slaves.size());
    Vec3 master;
    const json& m = r.required("master", "the master point [x, y, z] or \"centroid\"");
    if (m.is_string() && m.get<std::string>() == "centroid")
      master = centroid;
    else if (m.is_array())
      master = r.point("master");
    else
      r.Fail("master", "the master point [x, y, z] or \"centroid\" (of the slave nodes)");
    const double mass = r.number("mass", 0.0);
    r.Check(mass >= 0.0, "mass", "a slab mass >= 0 [t]");
    const double J = r.number("polar_inertia", 0.0);
    r.Check(J >= 0.0, "polar_inertia", "a polar moment of inertia >= 0 [t m^2] about the master point");
    const SlabId slab = GuardInput(source_, r.pointer(), r.value(),
                                   [&] { return domain_.AddRigidSlab(structure_, master, slaves, mass, J); });
    names_.slabs.emplace(id, slab);
    r.Finish();
  }

  Scene& scene_;
  Domain& domain_;
  ModelNames& names_;
  const std::map<std::string, materials::ElasticSection>& sections_;
  std::string source_;
  StructureId structure_;
  std::map<std::string, NodeInfo> node_info_;
  double axial_force_ = 0.0;  // of the element being read (ElementContext::SetAxialForce)
};

}  // namespace

void FailIdTaken(const std::string& id, const std::string& source, const std::string& pointer,
                 const std::string& taken_at) {
  FailAt(source, pointer, id,
         fmt::format("an id not used elsewhere (ids of nodes, slabs, elements and pairs are unique in the scene; "
                     "this one is taken at {})",
                     taken_at));
}

void ModelNames::Claim(const std::string& id, const std::string& source, const std::string& pointer) {
  const auto [it, added] = ids.emplace(id, pointer);
  if (!added) FailIdTaken(id, source, pointer, it->second);
}

ModelNames ReadModel(ObjectReader& root, Scene& scene) {
  ModelNames names;
  const auto sections = ReadSections(root);
  const json& structures = root.array("structures");
  if (structures.empty()) root.Fail("structures", "at least one structure");
  StructureReader reader(scene, names, sections);
  for (std::size_t i = 0; i < structures.size(); ++i) {
    ObjectReader s(structures[i], root.source(), childPointer(root.pointer("structures"), i));
    reader.Read(s);
  }
  return names;
}

DampingModel ReadDamping(ObjectReader& r) {
  const std::string type = r.choice("type", {"modal", "rayleigh", "none"});
  DampingModel model;
  if (type == "modal") {
    ModalDamping modal;
    const json& ratios = r.required("ratios", "a damping ratio in [0, 1) or an array of them (one per mode)");
    if (ratios.is_number())
      modal.ratios = {r.number("ratios")};
    else
      modal.ratios = r.numbers("ratios");
    r.Check(!modal.ratios.empty(), "ratios", "at least one damping ratio");
    for (double z : modal.ratios) r.Check(z >= 0.0 && z < 1.0, "ratios", "damping ratios in [0, 1)");
    model = modal;
  } else if (type == "rayleigh") {
    if (r.has("targets")) {
      if (r.has("alpha") || r.has("beta")) r.Fail("targets", "either \"targets\" or \"alpha\"/\"beta\", not both");
      const json& t = r.array("targets");
      if (t.size() != 2) r.Fail("targets", "two targets [{\"omega\": rad/s, \"zeta\": ratio}, {...}]");
      double w[2], z[2];
      for (std::size_t k = 0; k < 2; ++k) {
        ObjectReader q(t[k], r.source(), childPointer(r.pointer("targets"), k));
        w[k] = q.number("omega");
        q.Check(w[k] > 0.0, "omega", "a circular frequency > 0 [rad/s]");
        z[k] = q.number("zeta");
        q.Check(z[k] >= 0.0 && z[k] < 1.0, "zeta", "a damping ratio in [0, 1)");
        q.Finish();
      }
      model = GuardInput(r.source(), r.pointer("targets"), r.value().at("targets"),
                         [&] { return RayleighDamping::fromRatios(w[0], z[0], w[1], z[1]); });
    } else {
      RayleighDamping d;
      d.alpha = r.number("alpha", 0.0);
      r.Check(d.alpha >= 0.0, "alpha", "a mass-proportional coefficient >= 0 [1/s]");
      d.beta = r.number("beta", 0.0);
      r.Check(d.beta >= 0.0, "beta", "a stiffness-proportional coefficient >= 0 [s]");
      model = d;
    }
  } else {
    model = RayleighDamping{0.0, 0.0};
  }
  r.Finish();
  return model;
}

NodeId nodeAt(const json& value, const ModelNames& names, const std::string& source, const std::string& pointer) {
  const std::string id = stringAt(value, source, pointer);
  const auto it = names.nodes.find(id);
  if (it == names.nodes.end()) FailAt(source, pointer, value, "the id of a node defined in \"structures\"");
  return it->second;
}

}  // namespace abut::io::scene_file
