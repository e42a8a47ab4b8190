#include "physics/attitude.h"

#include <gtest/gtest.h>

#include <numbers>

namespace brownout::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Attitude, HeadingIsClockwiseFromNorth) {
  const BodyAxes north = body_axes(0, 0, 0);
  EXPECT_NEAR((north.forward - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((north.right - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  const BodyAxes east = body_axes(90 * kDeg, 0, 0);
  EXPECT_NEAR((east.forward - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((east.right - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
}

TEST(Attitude, PitchNoseUpAndRollRightSideDown) {
  const BodyAxes up = body_axes(0, 30 * kDeg, 0);
  EXPECT_NEAR(up.forward.z(), 0.5, 1e-12);
  const BodyAxes rolled = body_axes(0, 0, 20 * kDeg);
  EXPECT_LT(rolled.right.z(), 0.0);
  EXPECT_NEAR(rolled.right.z(), -std::sin(20 * kDeg), 1e-12);
}

TEST(Attitude, AxesAreRightHandedOrthonormal) {
  const Eigen::Matrix3d m = world_from_body(37 * kDeg, -12 * kDeg, 25 * kDeg);
  EXPECT_NEAR((m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-12);  // x forward, y right, z down
}

}  // namespace
}  // namespace brownout::physics
