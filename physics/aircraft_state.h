#pragma once
// Where the aircraft is at one instant: what a host simulator feeds in.

#include <Eigen/Dense>

#include "physics/attitude.h"

namespace brownout::physics {

struct AircraftState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // body origin, world frame, m
  double heading = 0.0;                                    // rad, clockwise from north
  double pitch = 0.0;                                      // rad, nose up +
  double roll = 0.0;                                       // rad, right side down +
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s, world
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2, world

  Eigen::Matrix3d world_from_body() const {
    return physics::world_from_body(heading, pitch, roll);
  }
};

}  // namespace brownout::physics
