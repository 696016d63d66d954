#include "elements/frame_transformation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::elements {

FrameTransformation::FrameTransformation(const Vec3& vy) : vy_(vy) {
  if (!vy.allFinite() || vy.norm() == 0.0)
    throw InputError("<api>", "FrameTransformation.vy", fmt::format("({}, {}, {})", vy.x(), vy.y(), vy.z()),
                     "a finite non-zero orientation vector");
}

double FrameTransformation::length(const Vec3& xi, const Vec3& xj) {
  const double L = (xj - xi).norm();
  if (!(L > 0.0) || !std::isfinite(L))
    throw InputError("<api>", "FrameTransformation.length", fmt::format("{}", L),
                     "two distinct node positions (member length > 0)");
  return L;
}

Vec3 FrameTransformation::defaultVy(const Vec3& xi, const Vec3& xj) {
  const Vec3 ex = (xj - xi) / length(xi, xj);
  const Vec3 vy = Vec3::UnitZ().cross(ex);
  // Vertical within 1e-8 rad: the Z x e_x construction degenerates.
  if (vy.norm() < 1e-8) return Vec3::UnitX();
  return vy.normalized();
}

Mat3 FrameTransformation::rotation(const Vec3& xi, const Vec3& xj) const {
  const Vec3 ex = (xj - xi) / length(xi, xj);
  Vec3 ey = vy_ - vy_.dot(ex) * ex;
  if (ey.norm() < 1e-8 * vy_.norm())
    throw InputError("<api>", "FrameTransformation.vy", fmt::format("({}, {}, {})", vy_.x(), vy_.y(), vy_.z()),
                     fmt::format("a vector not parallel to the member axis ({:.6g}, {:.6g}, {:.6g})", ex.x(),
                                 ex.y(), ex.z()));
  ey.normalize();
  const Vec3 ez = ex.cross(ey);
  Mat3 R;
  R.row(0) = ex.transpose();
  R.row(1) = ey.transpose();
  R.row(2) = ez.transpose();
  return R;
}

Matrix FrameTransformation::transformation12(const Vec3& xi, const Vec3& xj) const {
  const Mat3 R = rotation(xi, xj);
  Matrix T = Matrix::Zero(12, 12);
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R;
  return T;
}

Matrix FrameTransformation::toGlobal(const Matrix& a_local, const Vec3& xi, const Vec3& xj) const {
  const Matrix T = transformation12(xi, xj);
  return T.transpose() * a_local * T;
}

}  // namespace abut::elements
