#pragma once
// One step of the physics (docs/model.md, Data flow and the host API): the
// free wake in its own steps across the frame, then the dust lifted, moved,
// spread, deposited and recycled in the air of the wake's last state. It
// reads top to bottom, like mj_step; one pose and one ground plane.

#include "physics/aircraft_state.h"
#include "physics/physics_model.h"
#include "physics/physics_state.h"
#include "physics/physics_workspace.h"

namespace brownout::physics {

// What the host gives each step: the aircraft at the step's end, its height
// above terrain (the ground plane under it), and the step's duration.
struct StepInput {
  AircraftState aircraft;
  double height_above_terrain = 0;  // m
  double dt = 0;                    // s, > 0
};

// Wall time spent in each stage of a step, s (for benchmarks): added to.
struct StageTimes {
  double wake = 0;         // free-wake steps
  double flow = 0;         // the air at the clusters and ground cells (wall jet, tree code, wind)
  double entrainment = 0;  // lift-off and release, without the air
  double transport = 0;    // clusters: drag, diffusion, deposition, recycling, without the air
};

// Advances `state` by input.dt, in `workspace`'s buffers. Throws
// std::invalid_argument for a dt that is not > 0, a non-finite pose, or a
// state made for another model (the state is then unchanged),
// WakeDivergence if the wake diverges. Two threads may step two states of
// one model, each with its own workspace.
void step(const PhysicsModel& model, PhysicsState& state, const StepInput& input, PhysicsWorkspace& workspace,
          StageTimes* times = nullptr);
// The same with a workspace of its own, allocated for the call (the same bits).
void step(const PhysicsModel& model, PhysicsState& state, const StepInput& input, StageTimes* times = nullptr);

}  // namespace brownout::physics
