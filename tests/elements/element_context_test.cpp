// The element context (elements/element_context.hpp): twoNodes resolves an
// element's "nodes" through the context, naming the item that is wrong.
#include "elements/element_context.hpp"

#include <gtest/gtest.h>

#include <map>

#include "lib/core/errors.hpp"
#include "lib/core/parameter_set.hpp"

namespace abut::elements {
namespace element_context_test {

class TwoNodeContext final : public ElementContext {
 public:
  ElementNode node(const std::string& id, const std::string& field) const override {
    if (id == "i") return {NodeId(4), 6, Vec3(0, 0, 0)};
    if (id == "j") return {NodeId(9), 3, Vec3(0, 0, 3)};
    throw InputError("test", field, id, "a node id");
  }
  const materials::ElasticSection& section(const std::string& name, const std::string& field) const override {
    throw InputError("test", field, name, "a section name");
  }
  void SetAxialForce(double) override {}
};

TEST(ElementContext, TwoNodesResolvesBothEndsAndNamesTheBadOne) {
  const TwoNodeContext context;
  ParameterSet p("test", "/e/", "element");
  p.Set("nodes", std::vector<std::string>{"i", "j"});
  const auto ends = twoNodes(p, context);
  EXPECT_EQ(ends[0].id, NodeId(4));
  EXPECT_EQ(ends[1].id, NodeId(9));
  EXPECT_EQ(ends[1].ndof, 3);
  EXPECT_EQ(ends[1].coordinates.z(), 3.0);

  ParameterSet bad("test", "/e/", "element");
  bad.Set("nodes", std::vector<std::string>{"i", "k"});
  try {
    (void)twoNodes(bad, context);
    ADD_FAILURE() << "an unknown node was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/e/nodes/1");
    EXPECT_EQ(e.value(), "k");
  }
  ParameterSet same("test", "/e/", "element");
  same.Set("nodes", std::vector<std::string>{"i", "i"});
  EXPECT_THROW((void)twoNodes(same, context), InputError);
  ParameterSet three("test", "/e/", "element");
  three.Set("nodes", std::vector<std::string>{"i", "j", "i"});
  EXPECT_THROW((void)twoNodes(three, context), InputError);
}

}  // namespace element_context_test
}  // namespace abut::elements
