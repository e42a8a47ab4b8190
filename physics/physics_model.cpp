#include "physics/physics_model.h"

namespace brownout::physics {

PhysicsModel build_physics_model(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers,
                                 const SimulationOptions& options) {
  PhysicsModel m;
  m.dust = build_dust_model(aircraft, mass_kg, std::move(covers), options);
  const SimulationOptions& o = m.dust.options;
  m.wake = build_wake_model(std::move(aircraft), mass_kg, o.air, o.wake, o.wind, o.external);
  return m;
}

}  // namespace brownout::physics
