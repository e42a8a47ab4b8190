#pragma once
// Rotor and aircraft descriptions: immutable values built once from a preset
// or an inline scene definition, and the thrust and circulation they carry
// (docs/model.md, Rotor and wake).

#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "physics/atmosphere.h"

namespace brownout::physics {

struct RotorSpec {
  std::string name = "main";           // label in messages and outputs
  double radius = 8.18;                // R, m
  int blades = 4;                      // Nb
  double rpm = 258.0;                  // rotor speed, rev/min
  int direction = 1;                   // +1 counter-clockwise seen from above, -1 clockwise
  Eigen::Vector3d hub_body = Eigen::Vector3d(0, 0, -3.8);  // hub in the body frame (x fwd, y right, z down), m
  double shaft_tilt_forward = 0.0;     // shaft tilted forward (nose down) from body -z, rad
  double shaft_tilt_right = 0.0;       // shaft tilted to the right from body -z, rad
  double chord = 0.527;                // blade chord, m (sets the vortex core)
  double thrust_share = 1.0;           // fraction of the aircraft's thrust; shares sum to 1

  double omega() const { return rpm * 2.0 * std::numbers::pi / 60.0; }  // rad/s
  double tip_speed() const { return omega() * radius; }                 // m/s
  double disk_area() const { return std::numbers::pi * radius * radius; }  // m^2
};

struct AircraftSpec {
  std::string name = "UH-60M";
  double max_gross_weight_kg = 9979.0;  // kg
  std::vector<RotorSpec> rotors;
  Eigen::Vector3d pilot_eye_body = Eigen::Vector3d(3.5, 0.6, -2.3);  // pilot's eye, body frame, m
};

// The unit axis up through the disk, body frame (x forward, y right, z
// down): the shaft tilted forward and right from body -z. The wake sheds
// about it and the renderer draws the disc about it.
Eigen::Vector3d shaft_axis_body(const RotorSpec& rotor);

// Blade `blade`'s azimuth at time t, rad (not wrapped): zero along the
// body's forward axis projected on the disk, positive counter-clockwise
// seen from above it; the free wake sheds its tip vortices there and the
// renderer draws the blades there.
double blade_azimuth(const RotorSpec& rotor, int blade, double t);

// C_T = T / (rho pi R^2 (Omega R)^2).
double thrust_coefficient(const RotorSpec& rotor, double thrust_n, const Atmosphere& air);

// Bound circulation for uniform loading: Gamma = 2 pi C_T Omega R^2 / Nb,
// from T = Nb rho Omega Gamma R^2 / 2.
double bound_circulation(const RotorSpec& rotor, double thrust_n, const Atmosphere& air);

// Momentum-theory hover inflow v_i = sqrt(T / (2 rho A)).
double momentum_inflow(const RotorSpec& rotor, double thrust_n, const Atmosphere& air);

// Thrust of each rotor: its share of m (g + a_z), a_z the vertical
// acceleration along the trajectory (m/s^2).
std::vector<double> rotor_thrusts(const AircraftSpec& aircraft, double mass_kg,
                                  double vertical_acceleration);

}  // namespace brownout::physics
