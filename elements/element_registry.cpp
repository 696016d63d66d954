#include "elements/element_registry.hpp"

#include "elements/frame_element.hpp"
#include "elements/lumped_mass.hpp"
#include "elements/zero_length_spring.hpp"

namespace abut::elements {

namespace {

ElementRegistry makeRegistry() {
  ElementRegistry r("element kind");
  // Registration order is the order a structure's elements are added in.
  r.Add("frames", "3D or planar elastic frame members between two nodes", FrameElement::FromParameters);
  r.Add("springs", "zero-length springs, one stiffness per DOF, between two nodes", ZeroLengthSpring::FromParameters);
  r.Add("masses", "lumped masses at a node, one per DOF", LumpedMass::FromParameters);
  return r;
}

}  // namespace

ElementRegistry& elementRegistry() {
  static ElementRegistry registry = makeRegistry();
  return registry;
}

}  // namespace abut::elements
