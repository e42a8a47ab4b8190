#pragma once
// A flight path through keyframes (t, position, optional velocity and
// attitude): C1 in position by cubic Hermite interpolation (monotone
// tangents unless a keyframe gives its velocity), velocities and
// accelerations derived, which feed the thrust.
//
// Attitude a keyframe leaves out is flown as a trimmed helicopter flies it:
// the heading follows the ground track (held while the aircraft is nearly
// still), and the disk tilts the thrust to make the acceleration,
//   pitch = trim - atan(a_forward / (g + a_z)),  roll = atan(a_right / (g + a_z)),
// with the acceleration smoothed over about a second (a pilot does not
// step the cyclic; the Hermite acceleration jumps at keyframes).

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "physics/aircraft_state.h"

namespace brownout::physics {

struct Keyframe {
  Keyframe() = default;
  Keyframe(double time, const Eigen::Vector3d& where) : t(time), position(where) {}
  double t = 0;                                        // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body origin, world, m
  std::optional<Eigen::Vector3d> velocity;             // m/s; none: monotone tangent
  std::optional<double> heading;                       // rad; none: along the ground track
  std::optional<double> pitch;                         // rad; none: from the acceleration
  std::optional<double> roll;                          // rad; none: from the acceleration
};

struct AttitudeOptions {
  double trim_pitch = 0;                 // nose-up pitch in hover (the shaft's forward tilt), rad
  std::optional<double> initial_heading; // held until the track gives one; none: the first track's
  double smoothing_s = 0.4;              // Gaussian sigma of the acceleration and heading smoothing, s
};

class Trajectory {
 public:
  // Keyframes strictly increasing in t, at least two (checked by the caller).
  explicit Trajectory(std::vector<Keyframe> keys, AttitudeOptions attitude = {});
  // Clamped to the first and last keyframes (with their velocities).
  AircraftState state_at(double t) const;
  double start() const { return keys_.front().t; }
  double end() const { return keys_.back().t; }
  const std::vector<Keyframe>& keyframes() const { return keys_; }
  // The same flight moved by `offset` (world, m): timing and attitude unchanged.
  Trajectory shifted(const Eigen::Vector3d& offset) const {
    Trajectory moved = *this;
    for (Keyframe& k : moved.keys_) k.position += offset;
    return moved;
  }

 private:
  struct Kinematics {
    Eigen::Vector3d position, velocity, acceleration;
  };
  Kinematics kinematics(double t) const;  // the Hermite path, clamped
  void build_attitude_table(const AttitudeOptions& o);
  std::optional<double> keyed(double t, std::optional<double> Keyframe::*component, bool angle) const;

  std::vector<Keyframe> keys_;
  std::vector<Eigen::Vector3d> tangents_;  // dx/dt at each keyframe, m/s
  // Derived attitude sampled every table_dt_ from start(): heading, pitch,
  // roll. 0.02 s, coarser for flights over an hour (at most 200,000 samples).
  double table_dt_ = 0.02;
  std::vector<Eigen::Vector3d> table_;
};

}  // namespace brownout::physics
