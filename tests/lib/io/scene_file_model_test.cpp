// The model part of scene files (lib/io/scene_file_model.hpp), on its own: damping
// models (each kind, the Rayleigh targets met exactly, the errors naming the
// pointer), a two-structure model read into a Domain with its names, and node
// references.
#include "lib/io/scene_file_model.hpp"

#include <gtest/gtest.h>

#include <variant>

#include "elements/element_registry.hpp"
#include "elements/zero_length_spring.hpp"
#include "lib/core/errors.hpp"

namespace abut::scene_file {
namespace scene_file_model_test {

DampingModel damping(const std::string& text) {
  const nlohmann::json j = parseJsonText(text, "t.json");
  ObjectReader r(j, "t.json", "/damping");
  return ReadDamping(r);
}

// The InputError message of reading `text` ("" if none).
std::string dampingError(const std::string& text) {
  try {
    (void)damping(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFileModel, DampingKinds) {
  const auto modal = std::get<ModalDamping>(damping(R"({"type": "modal", "ratios": 0.03})"));
  EXPECT_EQ(modal.ratios, std::vector<double>{0.03});
  const auto per_mode = std::get<ModalDamping>(damping(R"({"type": "modal", "ratios": [0.02, 0.05]})"));
  EXPECT_EQ(per_mode.ratios, (std::vector<double>{0.02, 0.05}));
  const auto ab = std::get<RayleighDamping>(damping(R"({"type": "rayleigh", "alpha": 0.5, "beta": 0.002})"));
  EXPECT_EQ(ab.alpha, 0.5);
  EXPECT_EQ(ab.beta, 0.002);
  // Targets: zeta(omega) = alpha / (2 omega) + beta omega / 2 meets both.
  const auto t = std::get<RayleighDamping>(damping(
      R"({"type": "rayleigh", "targets": [{"omega": 6.0, "zeta": 0.05}, {"omega": 40.0, "zeta": 0.05}]})"));
  EXPECT_NEAR(t.ratioAt(6.0), 0.05, 1e-15);
  EXPECT_NEAR(t.ratioAt(40.0), 0.05, 1e-15);
  EXPECT_LT(t.ratioAt(15.0), 0.05);  // below the targets in between
  const auto none = std::get<RayleighDamping>(damping(R"({"type": "none"})"));
  EXPECT_EQ(none.alpha, 0.0);
  EXPECT_EQ(none.beta, 0.0);
}

TEST(SceneFileModel, DampingErrorsNameTheField) {
  EXPECT_NE(dampingError(R"({"type": "modal", "ratios": 1.0})").find("/damping/ratios"), std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "modal", "ratios": []})").find("/damping/ratios"), std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "viscous"})").find("/damping/type"), std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "rayleigh", "alpha": -1})").find("/damping/alpha"), std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "rayleigh", "alpha": 1, "targets": []})").find("/damping/targets"),
            std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "rayleigh", "targets": [{"omega": 6, "zeta": 0.05}]})").find("/damping/targets"),
            std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "rayleigh", "targets": [{"omega": 0, "zeta": 0.05}, {"omega": 9, "zeta": 0.05}]})")
                .find("/damping/targets/0/omega"),
            std::string::npos);
  EXPECT_NE(dampingError(R"({"type": "none", "ratio": 0.05})").find("/damping/ratio"), std::string::npos);  // typo
  EXPECT_EQ(dampingError(R"({"type": "none"})"), "");
}

const char* kTwoStructures = R"({"structures": [
  {"name": "A", "nodes": [{"id": "A-base", "xyz": [0, 0, 0], "ndof": 3, "fix": "all"},
                          {"id": "A-roof", "xyz": [0, 0, 0], "ndof": 3, "fix": ["uy", "rz"], "mass": [100, 0, 0]}],
   "springs": [{"id": "A-storey", "nodes": ["A-base", "A-roof"], "k": [40000, 0, 0]}],
   "damping": {"type": "rayleigh", "alpha": 2.0}},
  {"name": "B", "nodes": [{"id": "B-base", "xyz": [1, 0, 0], "ndof": 3, "fix": "all"},
                          {"id": "B-roof", "xyz": [1, 0, 0], "ndof": 3, "fix": ["uy", "rz"], "mass": [300, 0, 0]}],
   "springs": [{"id": "B-storey", "nodes": ["B-base", "B-roof"], "k": [60000, 0, 0]}]}]})";

TEST(SceneFileModel, ReadsStructuresNodesAndTheirNames) {
  const nlohmann::json j = parseJsonText(kTwoStructures, "m.json");
  ObjectReader root(j, "m.json", "");
  Scene scene;
  const ModelNames names = ReadModel(root, scene);
  EXPECT_EQ(scene.domain.numStructures(), 2);
  ASSERT_EQ(names.structures.size(), 2u);
  ASSERT_EQ(names.nodes.size(), 4u);
  EXPECT_NE(names.nodes.at("A-roof"), names.nodes.at("B-roof"));
  EXPECT_EQ(scene.domain.node(names.nodes.at("B-roof")).coordinates, Vec3(1, 0, 0));
  // Per-structure damping only where the structure has its own.
  ASSERT_EQ(scene.structure_damping.count("A"), 1u);
  EXPECT_EQ(std::get<RayleighDamping>(scene.structure_damping.at("A")).alpha, 2.0);
  EXPECT_EQ(scene.structure_damping.count("B"), 0u);
  // Node references resolve by id; an unknown id names the pointer.
  EXPECT_EQ(nodeAt(nlohmann::json("A-base"), names, "m.json", "/x"), names.nodes.at("A-base"));
  try {
    (void)nodeAt(nlohmann::json("C-roof"), names, "m.json", "/interfaces/0/pairs/0/a");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/interfaces/0/pairs/0/a"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("C-roof"), std::string::npos) << e.what();
  }
}

// The InputError of reading the model of `doc`.
InputError modelError(const nlohmann::json& doc) {
  ObjectReader root(doc, "m.json", "");
  Scene scene;
  try {
    (void)ReadModel(root, scene);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", "", "", "");
}

TEST(SceneFileModel, UnknownElementKindListsTheRegisteredKinds) {
  nlohmann::json doc = parseJsonText(kTwoStructures, "m.json");
  doc["structures"][1]["beams"] = nlohmann::json::array();
  const InputError e = modelError(doc);
  EXPECT_EQ(e.source(), "m.json");
  EXPECT_EQ(e.field(), "/structures/1/beams");
  EXPECT_EQ(e.value(), "[]");
  EXPECT_NE(std::string(e.what()).find("element kinds frames, springs, masses"), std::string::npos) << e.what();
}

TEST(SceneFileModel, ElementEntryErrorsNameTheirField) {
  nlohmann::json doc = parseJsonText(kTwoStructures, "m.json");
  doc["structures"][0]["springs"][0]["k"] = {40000, 0};
  InputError e = modelError(doc);
  EXPECT_EQ(e.field(), "/structures/0/springs/0/k");
  EXPECT_NE(std::string(e.what()).find("an array of 3 finite numbers"), std::string::npos) << e.what();
  doc = parseJsonText(kTwoStructures, "m.json");
  doc["structures"][0]["springs"][0]["nodes"][1] = "B-roof";  // a node of the other structure
  e = modelError(doc);
  EXPECT_EQ(e.field(), "/structures/0/springs/0/nodes/1");
  EXPECT_NE(e.value().find("B-roof"), std::string::npos) << e.value();
}

// A kind registered by a model script: a spring from a node to a fixed node with one
// stiffness on every DOF.
void RegisterAnchors() {
  auto& registry = elements::elementRegistry();
  if (registry.contains("anchors")) return;  // --gtest_repeat
  registry.Add("anchors", "a node tied to a fixed node", [](Parameters& p, elements::ElementContext& c) {
    const elements::ElementNode n = c.node(p.string("node"), p.field("node"));
    const elements::ElementNode ground = c.node(p.string("ground"), p.field("ground"));
    return std::unique_ptr<elements::Element>(
        std::make_unique<elements::ZeroLengthSpring>(n.id, ground.id, Vector::Constant(n.ndof, p.number("k"))));
  });
}

TEST(SceneFileModel, UserRegisteredElementKindIsReadFromTheSceneDocument) {
  RegisterAnchors();
  nlohmann::json doc = parseJsonText(kTwoStructures, "m.json");
  doc["structures"][1]["anchors"] = {{{"id", "B-anchor"}, {"node", "B-roof"}, {"ground", "B-base"}, {"k", 500.0}}};
  ObjectReader root(doc, "m.json", "");
  Scene scene;
  const ModelNames names = ReadModel(root, scene);
  ASSERT_EQ(scene.domain.numElements(), 3);  // A's spring, B's spring, B's anchor (kinds in registration order)
  const auto& anchor = dynamic_cast<const elements::ZeroLengthSpring&>(scene.domain.element(ElementId(2)));
  EXPECT_EQ(anchor.name(), "B-anchor");
  EXPECT_EQ(anchor.nodes(), (std::vector<NodeId>{names.nodes.at("B-roof"), names.nodes.at("B-base")}));
  EXPECT_EQ(anchor.springStiffness(), Vector::Constant(3, 500.0));
  EXPECT_EQ(names.ids.count("B-anchor"), 1u);
  // Its entries are checked like the built-in ones, and its name is listed.
  doc["structures"][1]["anchors"][0]["kk"] = 1;
  EXPECT_EQ(modelError(doc).field(), "/structures/1/anchors/0/kk");
  doc["structures"][1]["anchors"][0].erase("kk");
  doc["structures"][1]["anchor"] = nlohmann::json::array();
  EXPECT_NE(std::string(modelError(doc).what()).find("masses, anchors"), std::string::npos);
}

TEST(SceneFileModel, NoStructuresIsAnError) {
  const nlohmann::json j = parseJsonText(R"({"structures": []})", "m.json");
  ObjectReader root(j, "m.json", "");
  Scene scene;
  EXPECT_THROW((void)ReadModel(root, scene), InputError);
}

}  // namespace scene_file_model_test
}  // namespace abut::scene_file
