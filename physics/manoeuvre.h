#pragma once
// Standard manoeuvres as trajectory keyframes: approach to landing,
// vertical descent, hover, hover taxi, take-off. Each starts where the one
// before it ended (an approach starts the flight: it sets its own start
// from the touchdown point backwards along the glide path). Every phase has
// constant acceleration, so keyframes with exact positions and velocities at
// the phase boundaries (and every second within) make the Hermite path the
// exact kinematics.
//
// Heights are above the ground at the manoeuvre's start (the approach: at
// the touchdown point): a landing zone is flat.

#include <variant>
#include <vector>

#include <Eigen/Dense>

#include "physics/trajectory.h"

namespace brownout::physics {

// Glide path at constant speed, then constant deceleration to a hover at
// flare_height over the touchdown point (a helicopter's approach to a
// hover), a pause, and a vertical descent to touchdown.
struct Approach {
  Eigen::Vector3d touchdown = Eigen::Vector3d::Zero();  // wheels' contact point on the ground, m
  double course = 0;             // direction flown, rad clockwise from north
  double glide_slope = 0.1047;   // rad above the horizontal (6 deg)
  double initial_speed = 20.6;   // m/s along the path (40 kt)
  double initial_height = 45.7;  // m above the touchdown point (150 ft)
  double deceleration = 0;       // m/s^2 along the path; 0: one constant deceleration all the way
  double flare_height = 3.0;     // hover height the deceleration ends at, m
  double hover_time = 2.0;       // s at flare_height before the descent
  double descent_rate = 0.5;     // m/s, the final vertical descent
};

struct VerticalDescent {
  double to_height = 0;     // m above the ground (0: touchdown)
  double rate = 1.0;        // m/s
};

struct Hover {
  double duration = 5.0;  // s
};

// Along the ground at constant height: accelerate, hold speed, stop.
struct HoverTaxi {
  Eigen::Vector2d to = Eigen::Vector2d::Zero();  // end point x, y, m
  double speed = 5.1;                            // m/s (10 kt)
};

// Vertical climb to a hover, then forward acceleration along the heading
// while climbing at climb_angle, to `speed`.
struct TakeOff {
  double hover_height = 3.0;   // m
  double climb_rate = 1.0;     // m/s, vertical part
  double speed = 30.9;         // m/s at the end (60 kt)
  double acceleration = 1.0;   // m/s^2 along the climb path
  double climb_angle = 0.087;  // rad (5 deg)
};

using Manoeuvre = std::variant<Approach, VerticalDescent, Hover, HoverTaxi, TakeOff>;

// Where the flight starts when the first manoeuvre is not an approach.
struct FlightStart {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body origin, m
  double heading = 0;                                  // rad
  double ground_z = 0;                                 // ground height below it, m
};

// Keyframes (t from 0) flying the manoeuvres in order, and the heading the
// flight starts with. Throws std::invalid_argument naming the manoeuvre
// (by index) and the value when a manoeuvre cannot be flown (an approach
// not first, a deceleration too weak for the path, non-positive speeds).
struct ManoeuvreFlight {
  std::vector<Keyframe> keys;
  double initial_heading = 0;
};
ManoeuvreFlight fly_manoeuvres(const std::vector<Manoeuvre>& manoeuvres, const FlightStart& start);

}  // namespace brownout::physics
