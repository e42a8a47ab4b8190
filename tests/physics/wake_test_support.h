#pragma once
// Helpers for wake tests: presets from assets/aircraft, a level hover at a
// given hub height, and time averages of what a test measures.

#include <cmath>
#include <functional>

#include "physics/free_wake.h"
#include "physics/wake_probes.h"
#include "tools/scene/aircraft_file.h"

namespace brownout::testing {

inline physics::AircraftSpec preset(const std::string& name) {
  return tools::load_aircraft_preset(name, BROWNOUT_TEST_SOURCE_DIR "/assets", {"test", 0}, "aircraft");
}

inline constexpr double kLbToKg = 0.45359237;
// The UH-60M at its 22,000 lb maximum gross weight (assets/aircraft/uh60m.yaml).
inline constexpr double kMassUh60 = 22000 * kLbToKg;

// Level hover with the mean hub `hub_over_R` rotor radii above flat ground
// at z = 0, heading north. The nose is raised by the shaft's forward tilt,
// so the disk is level, as a hovering helicopter trims.
inline physics::AircraftState hover_state(const physics::AircraftSpec& a, double hub_over_R) {
  physics::AircraftState s;
  double hub_z = 0, tilt = 0;
  for (const auto& r : a.rotors) {
    hub_z += -r.hub_body.z() / a.rotors.size();
    tilt += r.shaft_tilt_forward / a.rotors.size();
  }
  s.pitch = tilt;
  s.position = {0, 0, hub_over_R * a.rotors[0].radius - hub_z};
  return s;
}

// Runs `seconds` of hover; calls `sample` every `every` steps once `from`
// seconds have passed.
inline void run_hover(physics::FreeWake& wake, const physics::AircraftState& s, double seconds,
                      double from, int every, const std::function<void()>& sample) {
  const int steps = int(std::ceil(seconds / wake.time_step()));
  for (int i = 0; i < steps; ++i) {
    wake.step(s, s.position.z());
    if (wake.time() >= from && i % every == 0 && sample) sample();
  }
}

}  // namespace brownout::testing
