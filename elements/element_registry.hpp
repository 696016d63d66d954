#pragma once
// The element kinds by name (lib/core/registry.hpp), for scene files: each kind
// is the key of a structure's array of such elements (docs/scene-format.md,
// section 4), its factory reads one entry's Parameters and resolves the nodes and
// sections it names through an ElementContext (elements/element_context.hpp):
//   "frames"   FrameElement (elements/frame_element.hpp)
//   "springs"  ZeroLengthSpring (elements/zero_length_spring.hpp)
//   "masses"   LumpedMass (elements/lumped_mass.hpp)
// An entry's "id" is read by the scene file, not by the factory. Adding a kind:
// its class (an Element with a static FromParameters(Parameters&, ElementContext&))
// and one line in element_registry.cpp, or elementRegistry().Add(name, description,
// factory) from a model script before the scene file is read.
#include "elements/element.hpp"
#include "elements/element_context.hpp"
#include "lib/core/registry.hpp"

namespace abut::elements {

using ElementRegistry = Registry<Element, ElementContext>;

// The process-wide registry, with the built-in kinds registered.
ElementRegistry& elementRegistry();

}  // namespace abut::elements
