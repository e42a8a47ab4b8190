#pragma once
// Aircraft and camera attitude from heading, pitch and roll (docs/model.md,
// Frames and units): heading clockwise from north, pitch nose up +, roll
// right side down +. World frame x east, y north, z up.

#include <cmath>

#include <Eigen/Dense>

#include "physics/deterministic_math.h"

namespace brownout::physics {

// The body axes in the world frame: forward, right and up. (The body frame
// proper is x forward, y right, z down: body z = -up.)
struct BodyAxes {
  Eigen::Vector3d forward;
  Eigen::Vector3d right;
  Eigen::Vector3d up;
};

inline BodyAxes body_axes(double heading_rad, double pitch_rad, double roll_rad) {
  // Level axes for the heading, then pitch about right, then roll about forward.
  const Eigen::Vector3d f0(dmath::sin(heading_rad), dmath::cos(heading_rad), 0.0);
  const Eigen::Vector3d r0(dmath::cos(heading_rad), -dmath::sin(heading_rad), 0.0);
  const Eigen::Vector3d u0(0.0, 0.0, 1.0);
  const double cp = dmath::cos(pitch_rad), sp = dmath::sin(pitch_rad);
  const Eigen::Vector3d f1 = f0 * cp + u0 * sp;
  const Eigen::Vector3d u1 = u0 * cp - f0 * sp;
  const double cr = dmath::cos(roll_rad), sr = dmath::sin(roll_rad);
  return {f1, r0 * cr - u1 * sr, u1 * cr + r0 * sr};
}

// Matrix whose columns are the body x (forward), y (right), z (down) axes in
// the world frame: v_world = world_from_body * v_body.
inline Eigen::Matrix3d world_from_body(double heading_rad, double pitch_rad, double roll_rad) {
  const BodyAxes a = body_axes(heading_rad, pitch_rad, roll_rad);
  Eigen::Matrix3d m;
  m.col(0) = a.forward;
  m.col(1) = a.right;
  m.col(2) = -a.up;
  return m;
}

}  // namespace brownout::physics
