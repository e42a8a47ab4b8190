#include "physics/rotor.h"

#include <cmath>

#include "physics/deterministic_math.h"

namespace brownout::physics {

Eigen::Vector3d shaft_axis_body(const RotorSpec& r) {
  // Up through the disk: body -z, leaning forward (+x) and right (+y).
  return Eigen::Vector3d(dmath::sin(r.shaft_tilt_forward) * dmath::cos(r.shaft_tilt_right),
                         dmath::sin(r.shaft_tilt_right),
                         -dmath::cos(r.shaft_tilt_forward) * dmath::cos(r.shaft_tilt_right));
}

double blade_azimuth(const RotorSpec& r, int blade, double t) {
  return r.direction * r.omega() * t + 2.0 * std::numbers::pi * blade / r.blades;
}

double thrust_coefficient(const RotorSpec& r, double thrust_n, const Atmosphere& air) {
  const double tip = r.tip_speed();
  return thrust_n / (air.density * r.disk_area() * tip * tip);
}

double bound_circulation(const RotorSpec& r, double thrust_n, const Atmosphere& air) {
  return 2.0 * std::numbers::pi * thrust_coefficient(r, thrust_n, air) * r.omega() * r.radius *
         r.radius / r.blades;
}

double momentum_inflow(const RotorSpec& r, double thrust_n, const Atmosphere& air) {
  return std::sqrt(thrust_n / (2.0 * air.density * r.disk_area()));
}

std::vector<double> rotor_thrusts(const AircraftSpec& aircraft, double mass_kg,
                                  double vertical_acceleration) {
  const double total = mass_kg * (kGravity + vertical_acceleration);
  std::vector<double> thrusts;
  for (const RotorSpec& r : aircraft.rotors) thrusts.push_back(total * r.thrust_share);
  return thrusts;
}

}  // namespace brownout::physics
