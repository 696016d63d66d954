// FrameTransformation: local axes from the orientation vector v_y.
#include "elements/frame_transformation.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::elements {
namespace frame_transformation_test {

// Rotations are built from unit vectors with a few flops: entries exact to a
// few ulps of 1.
constexpr double kTol = 1e-15;

TEST(FrameTransformation, ColumnWithVyAlongX) {
  const FrameTransformation t(Vec3::UnitX());
  const Mat3 R = t.rotation({0, 0, 0}, {0, 0, 4});
  EXPECT_TRUE(R.row(0).isApprox(Vec3::UnitZ().transpose(), kTol));
  EXPECT_TRUE(R.row(1).isApprox(Vec3::UnitX().transpose(), kTol));
  EXPECT_TRUE(R.row(2).isApprox(Vec3::UnitY().transpose(), kTol));  // z = x cross y = Z cross X = Y
}

TEST(FrameTransformation, BeamAlongMinusXKeepsLocalZUp) {
  const Vec3 xi(0, 0, 4), xj(-5, 0, 4);
  const FrameTransformation t(FrameTransformation::defaultVy(xi, xj));
  const Mat3 R = t.rotation(xi, xj);
  EXPECT_TRUE(R.row(0).isApprox(-Vec3::UnitX().transpose(), kTol));
  EXPECT_TRUE(R.row(1).isApprox(-Vec3::UnitY().transpose(), kTol));
  EXPECT_TRUE(R.row(2).isApprox(Vec3::UnitZ().transpose(), kTol));
}

TEST(FrameTransformation, OrthonormalRightHandedForSkewMember) {
  const Vec3 xi(1, 2, 3), xj(4, -1, 7);
  const FrameTransformation t(Vec3(0.3, 1.0, -0.2));
  const Mat3 R = t.rotation(xi, xj);
  EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 10 * kTol);
  EXPECT_NEAR(R.determinant(), 1.0, 10 * kTol);
  // v_y lies in the local x-y plane: no local z component.
  EXPECT_NEAR(R.row(2).dot(Vec3(0.3, 1.0, -0.2)), 0.0, 10 * kTol);
  const Matrix T = t.transformation12(xi, xj);
  EXPECT_LT((T * T.transpose() - Matrix::Identity(12, 12)).norm(), 100 * kTol);
}

TEST(FrameTransformation, DefaultVyOfVerticalMemberIsX) {
  EXPECT_TRUE(FrameTransformation::defaultVy({1, 1, 0}, {1, 1, 3}).isApprox(Vec3::UnitX()));
  EXPECT_TRUE(FrameTransformation::defaultVy({0, 0, 0}, {0, 2, 0}).isApprox(-Vec3::UnitX()));  // Z x Y = -X
}

TEST(FrameTransformation, RejectsDegenerateInput) {
  EXPECT_THROW(FrameTransformation(Vec3::Zero()), InputError);
  const FrameTransformation t(Vec3::UnitZ());
  EXPECT_THROW((void)t.rotation({0, 0, 0}, {0, 0, 4}), InputError);  // v_y parallel to the member
  EXPECT_THROW((void)t.rotation({1, 1, 1}, {1, 1, 1}), InputError);  // zero length
}

}  // namespace frame_transformation_test
}  // namespace abut::elements
