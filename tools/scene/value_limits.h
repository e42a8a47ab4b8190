#pragma once
// Bounds on input values that follow from what they mean, and from the
// renderer working in float: a value finite as a double can still be
// nonsense (a camera 1e308 m away, 10^12 m/s between keyframes) or overflow
// a float. Each is documented beside its key in docs/scene-format.md.

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "render/triangle_mesh.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {

// Any position, m: within 1000 km of the scene's origin (float keeps 6 cm
// steps there), the same bound as mesh vertices.
inline constexpr double kMaxCoordinate = render::kMaxMeshCoordinate;
// Any angle in degrees (headings may be unwrapped over turns): ten turns.
inline constexpr double kMaxAngleDeg = 3600.0;
// Pitch and roll of the aircraft, deg: beyond 60 degrees a helicopter is
// no longer flying a trajectory this model describes.
inline constexpr double kMaxAttitudeDeg = 60.0;
// Speed of the aircraft along its path, m/s: 150 m/s (290 kt) is above the
// fastest rotorcraft flown (X3, 131 m/s); more is a unit slip.
inline constexpr double kMaxFlightSpeed = 150.0;
// Wind at the reference height, and any external-flow velocity, m/s: 60 m/s
// is a category-4 hurricane's; no helicopter flies in it, and the wake
// solver's step (a tenth of a revolution) stops resolving the convection.
inline constexpr double kMaxWindSpeed = 60.0;
// Any velocity of an external-flow table, m/s: 100 m/s, above another
// rotor's downwash (a few tens of m/s) and any storm's gust.
inline constexpr double kMaxExternalFlowSpeed = 100.0;
// Largest aircraft mass, kg: 200 t, well above the heaviest rotorcraft
// (Mi-12, 105 t).
inline constexpr double kMaxMassKg = 2e5;
// Rotor blade radius, m: 50 m (Mi-12's rotors are 17.5 m).
inline constexpr double kMaxRotorRadius = 50.0;
// A point of the airframe (rotor hub, pilot's eye) from the body origin, m.
inline constexpr double kMaxBodyOffset = 100.0;
// Blade tips may not pass the speed of sound (dry air at 15 °C): the
// vortex model is incompressible.
inline constexpr double kSpeedOfSound = 340.3;
// Heights of manoeuvres above the ground, m: 15 km, above the rotorcraft
// altitude record (12.4 km).
inline constexpr double kMaxHeight = 15000.0;
// Accelerations of manoeuvres, m/s^2: 1 g.
inline constexpr double kMaxAcceleration = 9.81;
// Time the frames may run past the end of a trajectory, s: an hour of the
// aircraft standing still (dust settling); beyond that the frames only
// re-simulate a parked aircraft.
inline constexpr double kMaxFramesAfterFlight = 3600.0;
// Vertical speeds of the manoeuvres, m/s: 20 m/s (4000 ft/min) is beyond
// any approach or climb.
inline constexpr double kMaxVerticalSpeed = 20.0;

// Dust clusters (cluster CSV): a Gaussian spread of 1 mm to 10 km; at most
// 1e20 particles (1e20 of 10 um silt weigh 1e5 t); particles of 0.1 um (the
// smallest that still extinguish light like geometric spheres, Q = 2, is
// about 1 um; below 0.1 um they hardly scatter at all) to 1 cm (the ground
// cover's bound). With these the central optical depth
// Q a^2 N / (2 sigma^2) stays below 1e22, far inside float range.
inline constexpr double kMinClusterSigma = 1e-3, kMaxClusterSigma = 1e4;
inline constexpr double kMaxClusterCount = 1e20;
inline constexpr double kMinParticleDiameter = 1e-7, kMaxParticleDiameter = 0.01;
// A cluster's detail (render/dust_detail.h), in a ground cover file or a
// cluster CSV: the amplitude a of 1 + a n, at most 1 (beyond, the density
// goes negative where n = -1); the largest lumps 0.1 to 20 m, from grains'
// puffs to a sheet of blowing snow; a cluster's age at most a day (a
// trajectory spans at most one: more is a unit slip).
inline constexpr double kMaxDetailAmplitude = 1.0;
inline constexpr double kMinDetailScale = 0.1, kMaxDetailScale = 20.0;  // m
inline constexpr double kMaxClusterAge = 86400.0;                       // s

// Each component of `v` within ±kMaxCoordinate, else fails at `key`.
inline void require_coordinates(const YamlMap& m, const std::string& key, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(v[i]) <= kMaxCoordinate))
      m.fail(key, std::string("xyz").substr(size_t(i), 1) + " = " + format_number(v[i]) +
                      " m is beyond " + format_number(kMaxCoordinate) + " m (1000 km) from the origin");
}

inline void require_angle(const YamlMap& m, const std::string& key, double degrees) {
  m.require_range(key, degrees, -kMaxAngleDeg, kMaxAngleDeg);
}

}  // namespace brownout::tools
