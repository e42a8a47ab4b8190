#pragma once
// What leaves the physics after a step: the clusters as the renderer, the
// CSV and the metrics read them, the mass ledger, the pose and the ground
// plane. A value, made from a model and a state: the renderer never sees
// the state, and a snapshot outlives both.

#include <vector>

#include "physics/aircraft_state.h"
#include "physics/cluster.h"
#include "physics/mass_budget.h"
#include "physics/physics_model.h"
#include "physics/physics_state.h"

namespace brownout::physics {

struct Snapshot {
  double time = 0;        // s
  AircraftState aircraft;  // the pose at `time`
  double ground_z = 0;    // the ground plane's height, m
  // Every airborne cluster, in the state's order, each with its source
  // cover's albedo.
  std::vector<Cluster> clusters;
  std::vector<MassBudget> budget_by_cover;  // index into the model's covers
  MassBudget budget;                        // all covers
};

// The clusters alone (what a frame draws).
std::vector<Cluster> snapshot_clusters(const PhysicsModel& model, const PhysicsState& state);
Snapshot take_snapshot(const PhysicsModel& model, const PhysicsState& state);

}  // namespace brownout::physics
