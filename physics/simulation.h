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
// samples the flow on a grid around the aircraft, lifts dust where the
// threshold passes, moves, spreads, deposits and recycles clusters, and
// keeps the mass budget exact. No OpenGL, no files.
//
// Inside, a thin wrapper: the dust's const model (DustModel) and state
// (DustState), advanced by the steps entrain (entrainment.h),
// transport_clusters and recycle_clusters (cluster_transport.h).

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "physics/aircraft_state.h"
#include "physics/cluster.h"
#include "physics/cluster_transport.h"
#include "physics/dust_model.h"
#include "physics/dust_state.h"
#include "physics/entrainment.h"
#include "physics/free_wake.h"
#include "physics/ground_cover.h"
#include "physics/ground_cover_map.h"
#include "physics/simulation_options.h"
#include "physics/visibility.h"

namespace brownout::physics {

// What an image generator needs per cluster (the seed's run-time protocol).
struct ClusterView {
  Eigen::Vector3d position;  // centroid, world, m
  double sigma;              // Gaussian spread, m
  double particle_radius;    // a = D / 2, m
  double count;              // particles
  double opacity;            // 1 - exp(-tau(0)): alpha through the centre
};

// Wall time spent in each stage of update, s (for benchmarks).
struct StageTimes {
  double wake = 0;         // free-wake steps
  double flow = 0;         // the air at the clusters and ground cells (the tree code)
  double entrainment = 0;  // lift-off and release, without the air
  double transport = 0;    // clusters: drag, diffusion, deposition, recycling, without the air
};

// Airborne + ground + deposited + removed = initial, at every step, in all
// and for each cover.
struct MassBudget {
  double initial = 0;    // loose material in every ground cell created, kg
  double ground = 0;     // still on the ground, kg
  double airborne = 0;   // in clusters and lifted-but-pending, kg
  double deposited = 0;  // settled back on the ground, kg
  double removed = 0;    // recycled far behind the aircraft, kg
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
  std::vector<Cluster> render_clusters() const;

  MassBudget mass_budget() const;
  // Per cover of the map (its index in covers().covers()).
  std::vector<MassBudget> mass_budget_by_cover() const;
  // Mass in the clusters by the cover each was lifted from, kg (sums to
  // VisibilityMetrics::airborne_mass).
  std::vector<double> airborne_mass_by_cover() const;
  // The cover a cluster was lifted from (index into covers().covers()).
  int source_cover(const DustCluster& d) const { return model_.source_cover(d); }
  const StageTimes& stage_times() const { return times_; }
  // Visibility from the pilot's eye (body-frame offset) towards the landing
  // point, and the cloud's size.
  VisibilityMetrics metrics(const Eigen::Vector3d& eye_body, const Eigen::Vector3d& landing_point) const;
  double time() const { return time_; }
  const FreeWake& wake() const { return *wake_; }
  const GroundCoverMap& covers() const { return model_.covers; }
  const GroundCells& ground() const { return dust_.cells; }
  const std::vector<DustCluster>& dust() const { return dust_.clusters; }
  // What stays fixed over the flight, and what the dust steps advance.
  const DustModel& dust_model() const { return model_; }
  const DustState& dust_state() const { return dust_; }
  double ground_height() const { return wake_->ground_height(); }

 private:
  AircraftSpec aircraft_;
  const DustModel model_;  // holds the options
  DustState dust_;  // its cells point at model_.covers
  std::unique_ptr<FreeWake> wake_;
  AircraftState state_;
  bool started_ = false;
  double time_ = 0;
  StageTimes times_;
};

}  // namespace brownout::physics
