#pragma once
// A step's scratch: the buffers the wake and the dust reuse from one step
// to the next, so that a step at 60 Hz does not allocate its per-cluster
// and per-marker arrays again (the tree's build and a few small per-rotor
// vectors still do). The caller owns it (Simulation holds one), one per state being
// stepped at a time; it carries nothing from step to step that changes a
// result (a fresh workspace gives the same bits), and it is not part of
// the state: a checkpoint is the PhysicsState alone.

#include "physics/dust_state.h"
#include "physics/free_wake.h"

namespace brownout::physics {

struct PhysicsWorkspace {
  WakeScratch wake;  // markers and velocities of the wake's steps; the queries' points; the tree's walk
  DustScratch dust;  // the dust's query points and air, released and evicted clusters
};

}  // namespace brownout::physics
