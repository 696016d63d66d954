#pragma once
// Linear coordinate transformation of a straight two-node frame member.
//
// Local axes (right-handed, orthonormal), rows of the rotation R:
//   e_x = (x_j - x_i) / L                       along the member, from node i to j
//   e_y = (v_y - (v_y . e_x) e_x) / |...|       the orientation vector v_y projected
//                                               normal to the member ("local y (vy)")
//   e_z = e_x x e_y
// so that a_local = R a_global for any vector a. For the 12 DOFs of a 3D member
// (u_i, theta_i, u_j, theta_j; 3 each) the transformation is
//   T = blockdiag(R, R, R, R),  u_local = T u_global,  K_global = T^T K_local T.
// A 2D member (x-y plane, 3 DOFs per node ux, uy, rz) uses v_y = Z x e_x, so
// e_z = +Z and the in-plane DOFs are the subset (0, 1, 5, 6, 7, 11) of the 3D ones.
//
// Default orientation (defaultVy): horizontal members v_y = Z x e_x (local y
// horizontal, local z up); vertical members v_y = +X.
//
// Reference: W. McGuire, R. Gallagher, R. Ziemian, Matrix Structural Analysis,
// 2nd ed., ch. 8 (the same e_x/e_y/e_z construction as OpenSees' geomTransf with
// v_y in place of vecxz).
#include <Eigen/Geometry>

#include "lib/core/types.hpp"

namespace abut::elements {

class FrameTransformation final {
 public:
  // vy: orientation vector, not parallel to the member (checked when used).
  explicit FrameTransformation(const Vec3& vy);

  const Vec3& vy() const { return vy_; }

  // Member length L = |x_j - x_i| (> 0 required).
  static double length(const Vec3& xi, const Vec3& xj);
  // v_y giving local y horizontal and local z up for a non-vertical member,
  // local y = +X for a vertical one.
  static Vec3 defaultVy(const Vec3& xi, const Vec3& xj);

  // R (rows e_x, e_y, e_z). Throws InputError if L = 0 or v_y is (nearly)
  // parallel to the member (|e_x x v_y| < 1e-8 |v_y|).
  Mat3 rotation(const Vec3& xi, const Vec3& xj) const;
  // T = blockdiag(R, R, R, R), 12 x 12.
  Matrix transformation12(const Vec3& xi, const Vec3& xj) const;
  // T^T a_local T, a_local 12 x 12 in local axes.
  Matrix toGlobal(const Matrix& a_local, const Vec3& xi, const Vec3& xj) const;

 private:
  Vec3 vy_;
};

}  // namespace abut::elements
