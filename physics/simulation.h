#pragma once
// The host-simulation API (docs/model.md, Data flow and the host API): what a flight simulator
// links to put a brownout cloud in its image generator.
//
//   Simulation sim(aircraft, mass_kg, ground_cover, options);   // init, once
//   every frame (60 Hz):
//     sim.update(state, height_above_terrain, dt);
//     for (const ClusterView& c : sim.clusters()) draw a billboard;
//
// The host owns the aircraft state and feeds it in (one-way coupling). Each
// update advances the free wake (in its own steps of delta-psi / Omega),
// takes the air at the dust from the wake (tree code), lifts dust where the
// threshold passes, moves, spreads, deposits and recycles clusters, and
// keeps the mass budget exact. No OpenGL, no files.
//
// Inside, a thin wrapper: one const PhysicsModel, one PhysicsState and
// step (physics_step.h); what it hands out is a Snapshot's (snapshot.h).

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "physics/aircraft_state.h"
#include "physics/cluster.h"
#include "physics/dust_model.h"
#include "physics/dust_state.h"
#include "physics/free_wake.h"
#include "physics/ground_cover.h"
#include "physics/ground_cover_map.h"
#include "physics/mass_budget.h"
#include "physics/physics_model.h"
#include "physics/physics_state.h"
#include "physics/physics_workspace.h"
#include "physics/physics_step.h"
#include "physics/simulation_options.h"
#include "physics/snapshot.h"
#include "physics/visibility.h"

namespace brownout::physics {

// What an image generator needs per cluster (the seed's run-time protocol).
struct ClusterView {
  Eigen::Vector3d position;  // centroid, world, m
  double sigma;              // Gaussian spread, m
  double particle_radius;    // a = D / 2, m
  double count;              // particles
  double opacity;            // 1 - exp(-tau(0)): alpha through the centre
  std::uint64_t id;          // its name for life (DustCluster::id)
  double age;                // s since lift-off
  Eigen::Vector3d origin;    // where it was released, world, m
};

class Simulation {
 public:
  // init. Throws std::invalid_argument for non-physical inputs (the message
  // names the value and the cover).
  Simulation(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers, SimulationOptions options);
  // One cover everywhere.
  Simulation(AircraftSpec aircraft, double mass_kg, GroundCover cover, SimulationOptions options)
      : Simulation(std::move(aircraft), mass_kg, GroundCoverMap(std::move(cover)), std::move(options)) {}
  // The ground cells point at the cover map held here: not copied or moved.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // update: the aircraft state at the end of this frame, its height above
  // terrain, and the frame's duration dt (> 0, s).
  void update(const AircraftState& state, double height_above_terrain, double dt);

  // clusters: what to draw this frame.
  std::vector<ClusterView> clusters() const;
  // The same as the renderer's clusters (each with its source cover's albedo).
  std::vector<Cluster> render_clusters() const { return snapshot_clusters(model_, state_); }
  // Everything that leaves the physics this frame.
  Snapshot snapshot() const { return take_snapshot(model_, state_); }

  MassBudget mass_budget() const { return total_mass_budget(mass_budget_by_cover()); }
  // Per cover of the map (its index in covers().covers()).
  std::vector<MassBudget> mass_budget_by_cover() const {
    return physics::mass_budget_by_cover(model_.dust, state_.dust);
  }
  // Mass in the clusters by the cover each was lifted from, kg (sums to
  // VisibilityMetrics::airborne_mass).
  std::vector<double> airborne_mass_by_cover() const {
    return physics::airborne_mass_by_cover(model_.dust, state_.dust);
  }
  // The cover a cluster was lifted from (index into covers().covers()).
  int source_cover(const DustCluster& d) const { return model_.dust.source_cover(d); }
  const StageTimes& stage_times() const { return times_; }
  // Visibility from the pilot's eye (body-frame offset) towards the landing
  // point, and the cloud's size.
  VisibilityMetrics metrics(const Eigen::Vector3d& eye_body, const Eigen::Vector3d& landing_point) const;
  double time() const { return state_.time; }
  const GroundCoverMap& covers() const { return model_.dust.covers; }
  const GroundCells& ground() const { return state_.dust.cells; }
  const std::vector<DustCluster>& dust() const { return state_.dust.clusters; }
  double ground_height() const { return state_.wake.ground_z; }
  // The model and the state inside (the wake's part of each is what
  // free_wake.h's functions read).
  const PhysicsModel& model() const { return model_; }
  const PhysicsState& state() const { return state_; }

 private:
  const PhysicsModel model_;
  PhysicsState state_;  // its ground cells point at model_.dust.covers
  PhysicsWorkspace workspace_;  // the steps' buffers
  StageTimes times_;
};

}  // namespace brownout::physics
