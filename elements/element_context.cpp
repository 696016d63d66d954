#include "elements/element_context.hpp"

namespace abut::elements {

std::array<ElementNode, 2> twoNodes(Parameters& params, const ElementContext& context) {
  const std::vector<std::string> ids = params.strings("nodes", 2, "two node ids [\"i\", \"j\"]");
  const ElementNode a = context.node(ids[0], params.field("nodes") + "/0");
  const ElementNode b = context.node(ids[1], params.field("nodes") + "/1");
  params.Check(a.id != b.id, "nodes", "two different nodes");
  return {a, b};
}

}  // namespace abut::elements
