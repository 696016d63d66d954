#pragma once
// A user's own element class, outside the library: a storey shear spring between
// two 3D nodes (see the class comment).
#include "elements/element.hpp"

namespace my {

// Storey shear spring: lateral stiffnesses kx, ky and torsional stiffness kt
// between a base node and a top node (6 DOFs each, global axes). The stiffness is
// k [1 -1; -1 1] on each of (ux), (uy), (rz) of the two nodes.
class StoreyShearSpring final : public abut::elements::Element {
 public:
  StoreyShearSpring(abut::NodeId base, abut::NodeId top, double kx, double ky, double kt)
      : Element({base, top}, 6, "StoreyShearSpring"), k_{kx, ky, kt} {}

 private:
  abut::Matrix doStiffness(const abut::elements::ElementGeometry&) const override {
    abut::Matrix K = abut::Matrix::Zero(12, 12);
    const int dofs[3] = {0, 1, 5};  // ux, uy, rz
    for (int i = 0; i < 3; ++i) {
      const int a = dofs[i], b = 6 + dofs[i];
      K(a, a) += k_[i], K(b, b) += k_[i], K(a, b) -= k_[i], K(b, a) -= k_[i];
    }
    return K;
  }
  double k_[3];
};

}  // namespace my
