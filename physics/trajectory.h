#pragma once
// A flight path through keyframes (t, position, heading): C1 in position by
// cubic Hermite interpolation with monotone tangents (zero at the ends),
// velocities and accelerations derived, which feed the thrust.

#include <vector>

#include <Eigen/Dense>

#include "physics/aircraft_state.h"

namespace brownout::physics {

struct Keyframe {
  double t = 0;                                      // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body origin, world, m
  double heading = 0;                                // rad
  double pitch = 0;                                  // rad
  double roll = 0;                                   // rad
};

class Trajectory {
 public:
  // Keyframes strictly increasing in t, at least two (checked by the caller).
  explicit Trajectory(std::vector<Keyframe> keys);
  AircraftState state_at(double t) const;  // clamped to the first and last keyframes
  double start() const { return keys_.front().t; }
  double end() const { return keys_.back().t; }
  const std::vector<Keyframe>& keyframes() const { return keys_; }

 private:
  std::vector<Keyframe> keys_;
  std::vector<Eigen::Vector3d> tangents_;  // dx/dt at each keyframe, m/s
};

}  // namespace brownout::physics
