// The element registry: each built-in kind created by name from a ParameterSet and
// a context that resolves the node and section ids (the element, its nodes and
// options, the axial force handed back), the errors naming the field and value,
// an unknown kind listing the registered ones, and a kind registered by the caller.
#include "elements/element_registry.hpp"

#include <gtest/gtest.h>

#include <map>

#include "elements/frame_element.hpp"
#include "elements/lumped_mass.hpp"
#include "elements/zero_length_spring.hpp"
#include "lib/core/errors.hpp"

namespace abut::elements {
namespace element_registry_test {

// Nodes "a" (0, 0, 0) and "b" (0, 0, 3) with 6 DOFs, "p", "q" with 3 (planar),
// section "col".
class TestContext final : public ElementContext {
 public:
  TestContext() {
    nodes_["a"] = {NodeId(0), 6, Vec3(0, 0, 0)};
    nodes_["b"] = {NodeId(1), 6, Vec3(0, 0, 3)};
    nodes_["p"] = {NodeId(2), 3, Vec3(0, 0, 0)};
    nodes_["q"] = {NodeId(3), 3, Vec3(4, 0, 0)};
    sections_["col"] = materials::rectangularSection(0.4, 0.5, 3e7, 1.25e7);
  }
  ElementNode node(const std::string& id, const std::string& field) const override {
    const auto it = nodes_.find(id);
    if (it == nodes_.end()) throw InputError("test", field, id, "a node id");
    return it->second;
  }
  const materials::ElasticSection& section(const std::string& name, const std::string& field) const override {
    const auto it = sections_.find(name);
    if (it == sections_.end()) throw InputError("test", field, name, "a section name");
    return it->second;
  }
  void SetAxialForce(double axial_force) override { axial_force_ = axial_force; }

  double axial_force_ = 0.0;

 private:
  std::map<std::string, ElementNode> nodes_;
  std::map<std::string, materials::ElasticSection> sections_;
};

ParameterSet params() { return ParameterSet("test", "/e/", "element"); }

// The InputError of creating `kind` from `p` (its field, value and message).
InputError createError(const std::string& kind, ParameterSet p) {
  TestContext c;
  try {
    (void)elementRegistry().Create(kind, p, c);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", "", "", "");
}

TEST(ElementRegistry, BuiltInKindsInRegistrationOrder) {
  EXPECT_EQ(elementRegistry().names(), (std::vector<std::string>{"frames", "springs", "masses"}));
  EXPECT_EQ(elementRegistry().list(), "frames, springs, masses");
}

TEST(ElementRegistry, CreatesASpring) {
  TestContext c;
  ParameterSet p = params();
  p.Set("nodes", std::vector<std::string>{"a", "b"}).Set("k", std::vector<double>{1, 2, 3, 4, 5, 6});
  const auto e = elementRegistry().Create("springs", p, c);
  const auto* spring = dynamic_cast<const ZeroLengthSpring*>(e.get());
  ASSERT_NE(spring, nullptr);
  EXPECT_EQ(spring->nodes(), (std::vector<NodeId>{NodeId(0), NodeId(1)}));
  EXPECT_EQ(spring->springStiffness(), (Vector(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(c.axial_force_, 0.0);
}

TEST(ElementRegistry, CreatesAMass) {
  TestContext c;
  ParameterSet p = params();
  p.Set("node", std::string("p")).Set("m", std::vector<double>{10, 10, 2});
  const auto e = elementRegistry().Create("masses", p, c);
  const auto* mass = dynamic_cast<const LumpedMass*>(e.get());
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(mass->nodes(), (std::vector<NodeId>{NodeId(2)}));
  EXPECT_EQ(mass->masses(), Vec3(10, 10, 2));
}

TEST(ElementRegistry, CreatesFramesWithTheirOptionsAndAxialForce) {
  TestContext c;
  ParameterSet p = params();
  p.Set("nodes", std::vector<std::string>{"a", "b"})
      .Set("section", std::string("col"))
      .Set("vy", std::vector<double>{1, 0, 0})
      .Set("mass_per_length", 0.9)
      .Set("mass", std::string("lumped"))
      .Set("geometric", std::string("consistent"))
      .Set("axial_force", -300.0);
  const auto e = elementRegistry().Create("frames", p, c);
  const auto* frame = dynamic_cast<const FrameElement*>(e.get());
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->nodes(), (std::vector<NodeId>{NodeId(0), NodeId(1)}));
  EXPECT_FALSE(frame->options().planar);
  EXPECT_EQ(frame->options().mass_per_length, 0.9);
  EXPECT_EQ(frame->options().mass, FrameMass::kLumped);
  EXPECT_EQ(frame->options().geometric, FrameGeometricStiffness::kConsistent);
  EXPECT_EQ(frame->section().A, 0.4 * 0.5);
  EXPECT_EQ(c.axial_force_, -300.0);

  ParameterSet planar = params();
  planar.Set("nodes", std::vector<std::string>{"p", "q"}).Set("section", std::string("col")).Set("planar", true);
  const auto f = elementRegistry().Create("frames", planar, c);
  EXPECT_TRUE(dynamic_cast<const FrameElement&>(*f).options().planar);
  EXPECT_EQ(c.axial_force_, 0.0);  // no "axial_force": none
}

TEST(ElementRegistry, ErrorsNameTheFieldAndValue) {
  ParameterSet p = params();
  p.Set("nodes", std::vector<std::string>{"a", "zz"}).Set("k", std::vector<double>{1, 2, 3, 4, 5, 6});
  InputError e = createError("springs", p);
  EXPECT_EQ(e.field(), "/e/nodes/1");
  EXPECT_EQ(e.value(), "zz");
  p.Set("nodes", std::vector<std::string>{"a", "a"});
  EXPECT_EQ(createError("springs", p).field(), "/e/nodes");  // two different nodes
  p.Set("nodes", std::vector<std::string>{"a", "b"}).Set("k", std::vector<double>{1, 2, 3});
  e = createError("springs", p);
  EXPECT_EQ(e.field(), "/e/k");
  EXPECT_NE(std::string(e.what()).find("an array of 6 finite numbers"), std::string::npos) << e.what();
  p.Set("k", std::vector<double>{1, 2, 3, 4, 5, -6});
  EXPECT_EQ(createError("springs", p).field(), "/e/k");
  p.Set("k", std::vector<double>{1, 2, 3, 4, 5, 6}).Set("stiffness", 5.0);
  e = createError("springs", p);
  EXPECT_EQ(e.field(), "/e/stiffness");
  EXPECT_NE(std::string(e.what()).find("no such parameter"), std::string::npos) << e.what();

  ParameterSet f = params();
  f.Set("nodes", std::vector<std::string>{"a", "b"}).Set("section", std::string("beam"));
  e = createError("frames", f);
  EXPECT_EQ(e.field(), "/e/section");
  EXPECT_EQ(e.value(), "beam");
  f.Set("section", std::string("col")).Set("vy", std::vector<double>{0, 0, 2});  // along the member
  EXPECT_EQ(createError("frames", f).field(), "/e/vy");
  f.Set("vy", std::vector<double>{1, 0, 0}).Set("planar", true);  // 6-DOF nodes
  EXPECT_EQ(createError("frames", f).field(), "/e/nodes");
}

TEST(ElementRegistry, UnknownKindListsTheRegisteredOnes) {
  ParameterSet p = params();
  const InputError e = createError("dampers", p);
  EXPECT_EQ(e.field(), "/e/type");
  EXPECT_EQ(e.value(), "dampers");
  EXPECT_NE(std::string(e.what()).find("frames, springs, masses"), std::string::npos) << e.what();
}

TEST(ElementRegistry, CallersRegisterTheirOwnKinds) {
  // A registry of its own: the process-wide one is shared with the scene-file tests.
  ElementRegistry r("element kind");
  r.Add("anchors", "a spring to a fixed node", [](Parameters& p, ElementContext& c) -> std::unique_ptr<Element> {
    const ElementNode n = c.node(p.string("node"), p.field("node"));
    const ElementNode ground = c.node(p.string("ground"), p.field("ground"));
    return std::make_unique<ZeroLengthSpring>(n.id, ground.id, Vector::Constant(n.ndof, p.number("k")));
  });
  TestContext c;
  ParameterSet p = params();
  p.Set("node", std::string("b")).Set("ground", std::string("a")).Set("k", 7.0);
  const auto e = r.Create("anchors", p, c);
  EXPECT_EQ(dynamic_cast<const ZeroLengthSpring&>(*e).springStiffness(), Vector::Constant(6, 7.0));
  EXPECT_EQ(r.names(), std::vector<std::string>{"anchors"});
}

}  // namespace element_registry_test
}  // namespace abut::elements
