#pragma once
// ElementContext: what an element factory (elements/element_registry.hpp) needs
// from the model being built besides its own Parameters: the nodes and sections
// it names by id, and a place for the one piece of element input the Domain keeps
// rather than the element (the initial axial force of P-Delta). The scene-file
// reader (lib/io/scene_file_model.cpp) implements it over a structure's nodes and
// the top-level sections; a model script can implement it over its own names.
#include <array>
#include <string>

#include "lib/core/parameters.hpp"
#include "lib/core/types.hpp"
#include "materials/elastic_section.hpp"

namespace abut::elements {

struct ElementNode {
  NodeId id;
  int ndof = 6;
  Vec3 coordinates = Vec3::Zero();  // [m]
};

class ElementContext {
 public:
  virtual ~ElementContext() = default;
  // The node named `id` (read at `field`, for messages); InputError when there is none.
  [[nodiscard]] virtual ElementNode node(const std::string& id, const std::string& field) const = 0;
  // The section named `name` (read at `field`); InputError when there is none.
  [[nodiscard]] virtual const materials::ElasticSection& section(const std::string& name,
                                                                 const std::string& field) const = 0;
  // The element's initial axial force [kN] (compression < 0), applied once it is added.
  virtual void SetAxialForce(double axial_force) = 0;
};

// "nodes": [i, j], two different nodes of the context.
std::array<ElementNode, 2> twoNodes(Parameters& params, const ElementContext& context);

}  // namespace abut::elements
