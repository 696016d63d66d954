#pragma once
// LumpedMass: a diagonal mass at one node, one entry per DOF of the node:
//
//     M = diag(m_1, ..., m_n)   (n = 3 or 6; [t] on translations, [t m^2] on rotations)
//
// No stiffness. Adds to any nodal mass set with Domain::SetNodalMass.
#include <memory>

#include "elements/element.hpp"
#include "elements/element_context.hpp"

namespace abut::elements {

class LumpedMass final : public Element {
 public:
  LumpedMass(NodeId node, const Vector& masses);
  // The "masses" kind of elements/element_registry.hpp: "node", "m" one mass >= 0 per DOF.
  static std::unique_ptr<Element> FromParameters(Parameters& params, ElementContext& context);

  const Vector& masses() const { return m_; }

 private:
  Matrix doStiffness(const ElementGeometry& geometry) const override;
  Matrix doMass(const ElementGeometry& geometry) const override;

  Vector m_;
};

}  // namespace abut::elements
