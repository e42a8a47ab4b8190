#pragma once
// Free-vortex rotor wake near the ground (docs/model.md, Rotor and wake).
//
// Each blade trails a tip vortex of Lagrangian markers, one released every
// delta-psi of rotation. Markers convect with wind + induced + external
// velocity in the inertial frame (the aircraft moves through its own wake),
// second order in time (Heun's predictor-corrector). Induced velocity is
// Biot-Savart over straight segments with a Vatistas n = 2 core that grows
// with age (Squire). The ground is a plane at the aircraft's height above
// terrain, represented by image vortices; no marker ever goes below it: a
// marker that would is held on it and slides along it.

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "physics/aircraft_state.h"
#include "physics/atmosphere.h"
#include "physics/biot_savart.h"
#include "physics/rotor.h"
#include "physics/vortex_tree.h"
#include "physics/wall_jet.h"
#include "physics/wind.h"

namespace brownout::physics {

// The one set of defaults (docs/model.md, Far wake: each is where a 1.5x
// refinement changes the outwash at 2-5 R and the disk inflow by < 3%).
struct WakeOptions {
  double dpsi_rad = 15.0 * 3.14159265358979 / 180.0;  // marker release step, rad (2.5-15 deg)
  double age_revolutions = 8.0;   // wake kept at least this many revolutions (longer when the ground is far: set_wake_age)
  // Past this age (revolutions) every other marker goes: the old wake, its
  // cores grown and far from the rotor, is carried at 2 delta-psi. 0: never.
  double coarsen_revolutions = 2.0;
  double core_radius_chords = 0.5;  // initial core radius r_0 in blade chords
  double delta = 0.0;             // Squire's turbulent viscosity factor; 0: 1 + a1 Gamma / nu
  double box_radius = 6.0;        // markers beyond this many R horizontally from the hub are cut
  double box_above = 2.0;         // ... or this many R above the hub
  double taper_fraction = 0.25;   // the oldest part of the wake fades its circulation to zero
  bool wall_jet = true;           // hand the ground-running vortices off to the far wall jet
  double handoff_radius = 1.5;    // R from the hub where the wall jet takes over (centre of the blend)
  double handoff_width = 1.0;     // R over which the vortices fade out and the jet fades in
  double handoff_height = 1.0;    // R: only vortices this close to the ground hand off
  double gust_intensity = kGustIntensity;  // the wall jet's u'_rms / U (wall_jet.h); 0: steady
  double gust_octaves = kGustOctaves;  // the gusts' band about the spectrum's peak (wall_jet.h)
  unsigned threads = 0;           // 0: all cores
  VortexTreeOptions tree;         // the induced velocity's tree code (vortex_tree.h)
};

// Squire core growth: r_c(t) = sqrt(r_0^2 + 4 alpha delta nu t), alpha = 1.25643.
inline constexpr double kLambOseenAlpha = 1.25643;
// Bhagwat & Leishman (2002): delta = 1 + a1 Gamma / nu with a1 = 6.5e-5.
inline constexpr double kSquireA1 = 6.5e-5;

// Thrown when a marker becomes non-finite; names the time and the rotor.
class WakeDivergence : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What stays fixed over a flight: the aircraft, its mass, the air, the
// options, the wind and any external flow, and the time step they set.
struct WakeModel {
  AircraftSpec aircraft;
  double mass_kg = 0;
  Atmosphere air;
  WakeOptions options;  // threads resolved (never 0)
  Wind wind;
  const ExternalFlow* external = nullptr;  // not owned; may be null
  double dt = 0;  // delta-psi / Omega of the fastest rotor, s
  std::vector<WallJetGusts> gusts;  // each rotor's wall-jet gusts at time 0 (phases seeded by its index)
};

// Builds the model: the one place its derived values are set.
WakeModel build_wake_model(AircraftSpec aircraft, double mass_kg, Atmosphere air, WakeOptions options, Wind wind,
                           const ExternalFlow* external);

// One rotor's part of the wake's state.
struct RotorWakeState {
  double thrust = 0, gamma = 0, delta = 1, core0 = 0, max_age = 0;
  double jet_strength = 0;  // running mean share of filaments that reached the ground past the hand-off
  WallJet jet;

  std::vector<std::vector<Eigen::Vector3d>> markers;  // per blade, newest first
  std::vector<std::vector<double>> ages;              // s, same layout
  // Share of its circulation each marker still carries (1 at release):
  // what a ground vortex hands to the wall jet it never takes back, even
  // when it recirculates toward the rotor.
  std::vector<std::vector<double>> retained;
};

// What a step advances: plain data, copyable (a copy is a checkpoint of
// the wake), read by every velocity query.
struct WakeState {
  double time = 0, ground_z = 0;  // s; the ground plane's height, m
  long steps = 0;                 // steps since the wake started (markers are released one a step)
  AircraftState pose;             // the aircraft at `time`
  std::vector<RotorWakeState> rotors;
  // The vortex lines of this state, and their tree: what every velocity
  // query reads (queries write nothing, so threads may share them).
  SegmentSet segments;
  VortexTree tree;
  bool tree_current = false;  // tree is of segments
};

// Buffers the wake's steps and queries reuse (they keep their capacity
// from call to call): the caller's, one per step or query running at a
// time. Nothing in them carries over from one call to the next: a fresh
// one gives the same bits. Where a function takes a null scratch it uses
// buffers of its own, allocated for the call.
struct WakeScratch {
  std::vector<Eigen::Vector3d> markers, start;  // every marker flattened; where Heun's step started
  std::vector<Eigen::Vector3d> u0, u1;          // the markers' velocities at both ends of the step
  PointSet points, induced;                     // query points and what the vortices induce, float SoA
  std::vector<double> share;                    // the free wake's share at each query point (the rest the wall jet's)
  std::vector<Eigen::Vector3d> jets;            // the wall jets there
  std::vector<uint32_t> free;                   // the points where the free wake has a share
  std::vector<Eigen::Vector3d> free_points, free_induced;  // those points, and what the vortices induce there
  VortexTreeScratch tree;
};

// The wake's steps and queries as functions of one const model and one
// state: any number of states may share a model, each advanced or queried
// from its own thread (a query writes nothing).
//
// An empty wake at time t with the aircraft at `pose`, the ground
// `height_above_terrain` below the body origin. Throws std::invalid_argument
// if a hub is at or below the ground.
WakeState start_wake(const WakeModel& model, const AircraftState& pose, double height_above_terrain, double t);
// Advances `state` one step, to state.time + model.dt (Heun's method).
// `then_queried` false: another step follows before any velocity query, so
// the tree for the queries is not built (until then a query sums directly:
// slower, never stale). Throws WakeDivergence if a marker is not finite.
void step_wake(const WakeModel& model, WakeState& state, const AircraftState& next, double height_above_terrain,
               bool then_queried = true, WakeScratch* scratch = nullptr);
// Total air velocity (wake + images + wall jet + wind + external) at world points.
void wake_velocity(const WakeModel& model, const WakeState& state, std::span<const Eigen::Vector3d> points,
                   std::span<Eigen::Vector3d> out, WakeScratch* scratch = nullptr);
// Only what the free vortices (and their images) induce, by the direct sum
// over every segment (`direct`) or by the tree code.
void wake_induced_velocity(const WakeModel& model, const WakeState& state, std::span<const Eigen::Vector3d> points,
                           std::span<Eigen::Vector3d> out, bool direct, WakeScratch* scratch = nullptr);
// Rotor i's hub, and its shaft axis (unit, up through the disk), world frame.
Eigen::Vector3d rotor_hub(const WakeModel& model, const WakeState& state, size_t rotor);
Eigen::Vector3d rotor_shaft_axis(const WakeModel& model, const WakeState& state, size_t rotor);
// Throws std::invalid_argument if the state's rotors and blades are not the model's.
void check_wake_state(const WakeModel& model, const WakeState& state);

// The wake of one aircraft as an object: a model and the one state it owns.
class FreeWake {
 public:
  // `external` may be null. `mass_kg` sets the thrust (with the vertical
  // acceleration of each state).
  FreeWake(AircraftSpec aircraft, double mass_kg, Atmosphere air, WakeOptions options, Wind wind,
           const ExternalFlow* external = nullptr);

  // Starts an empty wake at time t with the aircraft at `state`, the ground
  // `height_above_terrain` below the body origin.
  void reset(const AircraftState& state, double height_above_terrain, double t);
  // Advances one wake time step to the state at time() + time_step().
  // `then_queried` false: another step follows before any velocity query,
  // so the tree for the queries is not built (until then a query sums
  // directly: slower, never stale).
  void step(const AircraftState& next, double height_above_terrain, bool then_queried = true);

  double time() const { return wake_.time; }
  double time_step() const { return model_.dt; }  // delta-psi / Omega of the fastest rotor, s
  double ground_height() const { return wake_.ground_z; }
  const AircraftSpec& aircraft() const { return model_.aircraft; }
  const AircraftState& state() const { return wake_.pose; }

  // Total air velocity (wake + images + wind + external) at world points.
  void velocity(std::span<const Eigen::Vector3d> points, std::span<Eigen::Vector3d> out) const;
  Eigen::Vector3d velocity(const Eigen::Vector3d& point) const;
  // Only what the free vortices (and their images) induce: no wall jet, no
  // wall layer (the disk inflow and the markers' own motion). Summed by the
  // tree code (vortex_tree.h) with WakeOptions::tree.
  void induced_velocity(std::span<const Eigen::Vector3d> points,
                        std::span<Eigen::Vector3d> out) const;
  // The same by the direct sum over every segment (`direct`) or by the tree.
  void induced_velocity(std::span<const Eigen::Vector3d> points, std::span<Eigen::Vector3d> out,
                        bool direct) const;
  // The far wall jet of each rotor (strength 0 until its vortices reach the
  // ground past the hand-off), ground-relative.
  const WallJet& wall_jet(size_t rotor) const { return wake_.rotors[rotor].jet; }

  // Per rotor: thrust (N), tip-vortex circulation (m^2/s), hub and shaft
  // axis (unit, pointing up through the disk) in the world frame.
  double thrust(size_t rotor) const { return wake_.rotors[rotor].thrust; }
  double circulation(size_t rotor) const { return wake_.rotors[rotor].gamma; }
  Eigen::Vector3d hub(size_t rotor) const;
  Eigen::Vector3d shaft_axis(size_t rotor) const;
  // Markers of each blade's tip filament, newest (at the tip) first.
  const std::vector<std::vector<Eigen::Vector3d>>& filaments(size_t rotor) const {
    return wake_.rotors[rotor].markers;
  }
  size_t marker_count() const;
  size_t segment_count() const { return wake_.segments.size(); }
  // The vortex segments at the current state, ground-relative (z = 0 on
  // the ground), as the velocity sums read them.
  const SegmentSet& segments() const { return wake_.segments; }
  // The model and the state: a copy of the state is a checkpoint, and
  // restoring it makes the wake go on as it did from there (the same bits).
  const WakeModel& model() const { return model_; }
  const WakeState& wake_state() const { return wake_; }
  // Throws std::invalid_argument if the state's rotors and blades are not
  // the model's.
  void restore(WakeState state);

 private:
  const WakeModel model_;
  WakeState wake_;
  WakeScratch scratch_;  // the steps' (the const queries use their own)
};

}  // namespace brownout::physics
