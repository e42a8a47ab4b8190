#pragma once
// The physics' const model: everything that stays fixed over a flight,
// built once from the aircraft, its mass, the ground cover and the options
// (like MuJoCo's mjModel). The wake's part (WakeModel) and the dust's
// (DustModel); the changing part is PhysicsState, advanced by step
// (physics_step.h). One model serves any number of states, from any number
// of threads: nothing writes it after build_physics_model.

#include "physics/dust_model.h"
#include "physics/free_wake.h"
#include "physics/ground_cover_map.h"
#include "physics/rotor.h"
#include "physics/simulation_options.h"

namespace brownout::physics {

struct PhysicsModel {
  WakeModel wake;
  DustModel dust;  // its options are the simulation's

  // A state's ground cells point at dust.covers: a model outlives its states
  // and is not moved once they exist.
  PhysicsModel() = default;
  PhysicsModel(const PhysicsModel&) = delete;
  PhysicsModel& operator=(const PhysicsModel&) = delete;
  PhysicsModel(PhysicsModel&&) = default;
};

// Checks the inputs (std::invalid_argument naming the value and the cover)
// and builds both parts.
PhysicsModel build_physics_model(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers,
                                 const SimulationOptions& options);

}  // namespace brownout::physics
