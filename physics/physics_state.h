#pragma once
// The physics' state: what step (physics_step.h) advances, plain data per
// subsystem (like MuJoCo's mjData). A copy of a state, made while its model
// lives, is a checkpoint: stepping the copy goes on as the original did.

#include "physics/aircraft_state.h"
#include "physics/dust_state.h"
#include "physics/free_wake.h"
#include "physics/physics_model.h"

namespace brownout::physics {

struct PhysicsState {
  // Empty: no wake and no dust until the first step, which starts the wake
  // at that step's pose.
  explicit PhysicsState(const PhysicsModel& model) : dust(model.dust) {}

  WakeState wake;          // markers, segments and their tree, the ground plane, the wake's pose and time
  DustState dust;          // ground cells, clusters, the mass ledger
  AircraftState aircraft;  // the pose at `time` (the host's, at the end of the last step)
  double time = 0;         // s since the first step began
  bool started = false;    // the wake has been started
};

}  // namespace brownout::physics
