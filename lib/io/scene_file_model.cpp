// The model part of a scene file: sections, structures, nodes, frames, springs,
// masses, rigid slabs, damping (docs/scene-format.md, sections 3-5).
#include "lib/io/scene_file_model.hpp"

#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "elements/frame_element.hpp"
#include "elements/frame_transformation.hpp"
#include "elements/lumped_mass.hpp"
#include "elements/zero_length_spring.hpp"
#include "lib/core/errors.hpp"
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
    r.check(x > 0.0, key, fmt::format("{} > 0", what));
    return x;
  };
  materials::ElasticSection s;
  if (type == "rectangular") {
    const double dy = positive("dy", "the side along local y [m]");
    const double dz = positive("dz", "the side along local z [m]");
    const double E = positive("E", "Young's modulus [kN/m^2]");
    const double G = positive("G", "the shear modulus [kN/m^2]");
    s = materials::RectangularSection(dy, dz, E, G);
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
  if (!all->is_object()) root.fail("sections", "an object {\"name\": {section}, ...}");
  for (const auto& [name, value] : all->items()) {
    ObjectReader r(value, root.source(), Pointer(root.pointer("sections"), name));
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

class StructureReader {
 public:
  StructureReader(Scene& scene, ModelNames& names, const std::map<std::string, materials::ElasticSection>& sections)
      : scene_(scene), domain_(scene.domain), names_(names), sections_(sections) {}

  void Read(ObjectReader& s) {
    source_ = s.source();
    const std::string name = s.string("name");
    if (names_.structures.count(name) > 0) s.fail("name", "a structure name not used by another structure");
    structure_ = domain_.AddStructure(name);
    names_.structures.emplace(name, structure_);
    if (s.has("reference_point")) domain_.SetReferencePoint(structure_, s.point("reference_point"));

    const json& nodes = s.array("nodes");
    if (nodes.empty()) s.fail("nodes", "at least one node");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      ObjectReader n(nodes[i], source_, Pointer(s.pointer("nodes"), i));
      ReadNode(n);
    }
    ForEach(s, "frames", [this](ObjectReader& r) { ReadFrame(r); });
    ForEach(s, "springs", [this](ObjectReader& r) { ReadSpring(r); });
    ForEach(s, "masses", [this](ObjectReader& r) { ReadMass(r); });
    ForEach(s, "slabs", [this](ObjectReader& r) { ReadSlab(r); });
    if (s.has("damping")) {
      ObjectReader d = s.object("damping");
      scene_.structure_damping[name] = ReadDamping(d);
    }
    s.Finish();
  }

 private:
  template <class F>
  void ForEach(ObjectReader& s, const std::string& key, F&& f) {
    const json& items = s.array(key, kEmptyArray);
    for (std::size_t i = 0; i < items.size(); ++i) {
      ObjectReader r(items[i], source_, Pointer(s.pointer(key), i));
      f(r);
    }
  }

  void ReadNode(ObjectReader& n) {
    const std::string id = n.string("id");
    names_.Claim(id, source_, n.pointer("id"));
    const Vec3 xyz = n.point("xyz");
    const int ndof = n.integer("ndof", 6);
    n.check(ndof == 3 || ndof == 6, "ndof", "3 (2D frame in the x-y plane: ux, uy, rz) or 6 (3D)");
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
          const std::string p = Pointer(n.pointer("fix"), k);
          const json& item = (*fix)[k];
          bool found = false;
          for (int i = 0; i < ndof && item.is_string(); ++i) {
            const Dof d = DofAt(ndof, i);
            if (DofName(d) == item.get<std::string>()) {
              domain_.Fix(node, {d});
              found = true;
            }
          }
          if (!found) FailAt(source_, p, item, expected);
        }
      } else {
        n.fail("fix", expected);
      }
    }
    if (n.has("mass")) {
      const std::vector<double> m = n.numbers("mass", ndof);
      for (double x : m) n.check(x >= 0.0, "mass", "masses >= 0 ([t] on translations, [t m^2] on rotations)");
      domain_.SetNodalMass(node, Eigen::Map<const Vector>(m.data(), ndof));
    }
    n.Finish();
  }

  // A node of this structure named at value (pointer for messages).
  const NodeInfo& NodeOf(const json& value, const std::string& pointer) const {
    const std::string id = StringAt(value, source_, pointer);
    const auto it = node_info_.find(id);
    if (it == node_info_.end() || it->second.structure != structure_)
      FailAt(source_, pointer, value, "the id of a node of this structure (defined in its \"nodes\")");
    return it->second;
  }

  // "nodes": [i, j] of this structure, distinct.
  std::pair<NodeInfo, NodeInfo> TwoNodes(ObjectReader& r) {
    const json& nodes = r.required("nodes", "two node ids [\"i\", \"j\"]");
    if (!nodes.is_array() || nodes.size() != 2) r.fail("nodes", "two node ids [\"i\", \"j\"]");
    const NodeInfo a = NodeOf(nodes[0], Pointer(r.pointer("nodes"), 0));
    const NodeInfo b = NodeOf(nodes[1], Pointer(r.pointer("nodes"), 1));
    r.check(a.id != b.id, "nodes", "two different nodes");
    return {a, b};
  }

  void NameElement(ObjectReader& r, elements::Element& e) {
    if (!r.has("id")) return;
    const std::string id = r.string("id");
    names_.Claim(id, source_, r.pointer("id"));
    e.SetName(id);
  }

  void ReadFrame(ObjectReader& r) {
    const auto [i, j] = TwoNodes(r);
    const std::string section_name = r.string("section");
    const auto sec = sections_.find(section_name);
    if (sec == sections_.end()) r.fail("section", "the name of a section defined in the top-level \"sections\"");
    elements::FrameElement::Options o;
    o.planar = r.boolean("planar", false);
    o.mass_per_length = r.number("mass_per_length", 0.0);
    r.check(o.mass_per_length >= 0.0, "mass_per_length", "a mass per unit length >= 0 [t/m]");
    o.mass = r.choice("mass", {"consistent", "lumped"}, "consistent") == "consistent" ? elements::FrameMass::kConsistent
                                                                                    : elements::FrameMass::kLumped;
    o.geometric = r.choice("geometric", {"string", "consistent"}, "string") == "string"
                      ? elements::FrameGeometricStiffness::kString
                      : elements::FrameGeometricStiffness::kConsistent;
    const int ndof = o.planar ? 3 : 6;
    r.check(i.ndof == ndof && j.ndof == ndof, "nodes",
            o.planar ? "two 3-DOF nodes (a planar frame)" : "two 6-DOF nodes (a 3D frame; \"planar\": true for 3-DOF)");
    const Vec3 xi = domain_.node(i.id).coordinates, xj = domain_.node(j.id).coordinates;
    r.check((xj - xi).norm() > 0.0, "nodes", "two nodes at different points (a member of length > 0)");
    std::unique_ptr<elements::FrameElement> e;
    if (o.planar) {
      if (r.has("vy")) r.fail("vy", "no \"vy\" for a planar member (its local y is Z x e_x)");
      e = elements::FrameElement::Planar(i.id, j.id, sec->second, o);
    } else {
      const Vec3 vy = r.has("vy") ? r.vec3("vy") : elements::FrameTransformation::DefaultVy(xi, xj);
      const double parallel = (xj - xi).normalized().cross(vy).norm();
      if (!(parallel >= 1e-8 * vy.norm()) || vy.norm() == 0.0)
        r.fail("vy", "a non-zero local-y orientation vector not parallel to the member");
      e = std::make_unique<elements::FrameElement>(i.id, j.id, sec->second, vy, o);
    }
    NameElement(r, *e);
    const double axial = r.number("axial_force", 0.0);
    const ElementId id = GuardInput(source_, r.pointer(), r.value(), [&] { return domain_.AddElement(std::move(e)); });
    if (axial != 0.0) domain_.SetAxialForce(id, axial);
    r.Finish();
  }

  void ReadSpring(ObjectReader& r) {
    const auto [i, j] = TwoNodes(r);
    r.check(i.ndof == j.ndof, "nodes", "two nodes with the same number of DOFs");
    const std::vector<double> k = r.numbers("k", i.ndof);
    for (double x : k) r.check(x >= 0.0, "k", "stiffnesses >= 0 ([kN/m] on translations, [kNm/rad] on rotations)");
    auto e = std::make_unique<elements::ZeroLengthSpring>(i.id, j.id, Eigen::Map<const Vector>(k.data(), i.ndof));
    NameElement(r, *e);
    GuardInput(source_, r.pointer(), r.value(), [&] { return domain_.AddElement(std::move(e)); });
    r.Finish();
  }

  void ReadMass(ObjectReader& r) {
    const NodeInfo n = NodeOf(r.required("node", "a node id"), r.pointer("node"));
    const std::vector<double> m = r.numbers("m", n.ndof);
    for (double x : m) r.check(x >= 0.0, "m", "masses >= 0 ([t] on translations, [t m^2] on rotations)");
    auto e = std::make_unique<elements::LumpedMass>(n.id, Eigen::Map<const Vector>(m.data(), n.ndof));
    NameElement(r, *e);
    GuardInput(source_, r.pointer(), r.value(), [&] { return domain_.AddElement(std::move(e)); });
    r.Finish();
  }

  void ReadSlab(ObjectReader& r) {
    const std::string id = r.string("id");
    names_.Claim(id, source_, r.pointer("id"));
    const json& slaves_json = r.array("slaves");
    if (slaves_json.empty()) r.fail("slaves", "at least one slave node id");
    std::vector<NodeId> slaves;
    Vec3 centroid = Vec3::Zero();
    for (std::size_t k = 0; k < slaves_json.size(); ++k) {
      const NodeInfo& n = NodeOf(slaves_json[k], Pointer(r.pointer("slaves"), k));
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
      r.fail("master", "the master point [x, y, z] or \"centroid\" (of the slave nodes)");
    const double mass = r.number("mass", 0.0);
    r.check(mass >= 0.0, "mass", "a slab mass >= 0 [t]");
    const double J = r.number("polar_inertia", 0.0);
    r.check(J >= 0.0, "polar_inertia", "a polar moment of inertia >= 0 [t m^2] about the master point");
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
};

}  // namespace

void ModelNames::Claim(const std::string& id, const std::string& source, const std::string& pointer) {
  const auto [it, added] = ids.emplace(id, pointer);
  if (!added)
    FailAt(source, pointer, id,
           fmt::format("an id not used elsewhere (ids of nodes, slabs, elements and pairs are unique in the scene; "
                       "this one is taken at {})",
                       it->second));
}

ModelNames ReadModel(ObjectReader& root, Scene& scene) {
  ModelNames names;
  const auto sections = ReadSections(root);
  const json& structures = root.array("structures");
  if (structures.empty()) root.fail("structures", "at least one structure");
  StructureReader reader(scene, names, sections);
  for (std::size_t i = 0; i < structures.size(); ++i) {
    ObjectReader s(structures[i], root.source(), Pointer(root.pointer("structures"), i));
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
    r.check(!modal.ratios.empty(), "ratios", "at least one damping ratio");
    for (double z : modal.ratios) r.check(z >= 0.0 && z < 1.0, "ratios", "damping ratios in [0, 1)");
    model = modal;
  } else if (type == "rayleigh") {
    if (r.has("targets")) {
      if (r.has("alpha") || r.has("beta")) r.fail("targets", "either \"targets\" or \"alpha\"/\"beta\", not both");
      const json& t = r.array("targets");
      if (t.size() != 2) r.fail("targets", "two targets [{\"omega\": rad/s, \"zeta\": ratio}, {...}]");
      double w[2], z[2];
      for (std::size_t k = 0; k < 2; ++k) {
        ObjectReader q(t[k], r.source(), Pointer(r.pointer("targets"), k));
        w[k] = q.number("omega");
        q.check(w[k] > 0.0, "omega", "a circular frequency > 0 [rad/s]");
        z[k] = q.number("zeta");
        q.check(z[k] >= 0.0 && z[k] < 1.0, "zeta", "a damping ratio in [0, 1)");
        q.Finish();
      }
      model = GuardInput(r.source(), r.pointer("targets"), r.value().at("targets"),
                         [&] { return RayleighDamping::FromRatios(w[0], z[0], w[1], z[1]); });
    } else {
      RayleighDamping d;
      d.alpha = r.number("alpha", 0.0);
      r.check(d.alpha >= 0.0, "alpha", "a mass-proportional coefficient >= 0 [1/s]");
      d.beta = r.number("beta", 0.0);
      r.check(d.beta >= 0.0, "beta", "a stiffness-proportional coefficient >= 0 [s]");
      model = d;
    }
  } else {
    model = RayleighDamping{0.0, 0.0};
  }
  r.Finish();
  return model;
}

NodeId NodeAt(const json& value, const ModelNames& names, const std::string& source, const std::string& pointer) {
  const std::string id = StringAt(value, source, pointer);
  const auto it = names.nodes.find(id);
  if (it == names.nodes.end()) FailAt(source, pointer, value, "the id of a node defined in \"structures\"");
  return it->second;
}

}  // namespace abut::io::scene_file
