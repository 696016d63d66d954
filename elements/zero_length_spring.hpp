#pragma once
// ZeroLengthSpring: uncoupled linear springs between two nodes, one per DOF, in
// global axes:
//
//     f_i = k (u_i - u_j),  f_j = -f_i,   K = [diag(k) -diag(k); -diag(k) diag(k)]
//
// (k [kN/m] on translations, [kNm/rad] on rotations, >= 0; zero = no spring).
// A spring to the ground connects the node to a fully fixed node; the support
// reaction is then recovered like any other (base_reactions.hpp). The nodes need
// not coincide (the springs are in global axes and carry no moment from the
// offset: use it only for nodes at the same point or for DOF-wise springs).
// Units: kN, m, rad.
#include <memory>

#include "elements/element.hpp"
#include "elements/element_context.hpp"

namespace abut::elements {

class ZeroLengthSpring final : public Element {
 public:
  // k: one stiffness per DOF of the nodes (size 3 or 6 = dofs per node).
  ZeroLengthSpring(NodeId i, NodeId j, const Vector& k);
  // The "springs" kind of elements/element_registry.hpp: "nodes" [i, j] (same DOF
  // count), "k" one stiffness >= 0 per DOF.
  static std::unique_ptr<Element> FromParameters(Parameters& params, ElementContext& context);

  const Vector& springStiffness() const { return k_; }

 private:
  Matrix doStiffness(const ElementGeometry& geometry) const override;

  Vector k_;
};

}  // namespace abut::elements
