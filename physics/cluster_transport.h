#pragma once
// Lagrangian transport of particle clusters, LDTRAN style (docs/model.md,
// Transport): drag and gravity on the centroid, spread growing by turbulent
// diffusion, deposition on the ground.

#include <cstdint>

#include <Eigen/Dense>

#include "physics/atmosphere.h"

namespace brownout::physics {

// A cluster of N similar particles: the state the transport advances.
struct DustCluster {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centroid, world, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // particle velocity, m/s
  double sigma = 1.0;                                  // spread, m
  double mass = 0.0;                                   // kg (the conserved quantity)
  double diameter = 10e-6;                             // particle diameter D, m
  double density = 2650.0;                             // particle density, kg/m^3
  double age = 0.0;                                    // s since lift-off
  int bin = 0;                                         // size bin of its ground cover
  // Its name for life: given at birth from DustState::next_id (1, 2, ...
  // in the order of release), never reused in the flight (the C API hands
  // it to hosts that track clusters).
  std::uint64_t id = 0;
  // Where its centroid was released, world, m. The renderer's detail
  // noise (render/dust_detail.h) is a field carried with the dust: a
  // cluster reads it at x - position + origin.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();

  double particle_mass() const { return density * 3.14159265358979 / 6.0 * diameter * diameter * diameter; }
  double count() const { return mass / particle_mass(); }
};

// Particle response time for slip speed w: tau = rho_p D^2 / (18 mu f(Re)),
// f = 1 + 0.15 Re^0.687 (Schiller & Naumann), Re = w D / nu.
double response_time(double diameter, double density, double slip_speed, const Atmosphere& air);

// Terminal settling speed in still air: v_t = g tau(v_t), solved by iteration.
double terminal_speed(double diameter, double density, const Atmosphere& air);

// Advances velocity and centroid over dt with the air velocity u held
// constant: exact for linear drag with the response time of the terminal
// slip, v -> v_eq = u + g tau exponentially:
//   v(dt) = v_eq + (v0 - v_eq) e^{-dt/tau},
//   x(dt) = x0 + v_eq dt + (v0 - v_eq) tau (1 - e^{-dt/tau}).
// Stable for any dt: dust response times (ms) are far below a 60 Hz step.
void advance_cluster(DustCluster& c, const Eigen::Vector3d& air_velocity, double terminal,
                     double tau, double dt);
// The same with decay = e^{-dt/tau} given (the transport computes it once
// a step per size class).
void advance_cluster(DustCluster& c, const Eigen::Vector3d& air_velocity, double terminal, double tau,
                     double decay, double dt);

// Spread growth by turbulent diffusion: d(sigma^2)/dt = 2 K, exact for K
// constant over the step.
inline void diffuse_cluster(DustCluster& c, double diffusivity, double dt) {
  c.sigma = std::sqrt(c.sigma * c.sigma + 2.0 * diffusivity * dt);
}

struct DustModel;
struct DustState;
struct DustScratch;
struct AirAtDust;

// The transport step: every cluster moves under drag and gravity in the air
// at its centroid, spreads with K = K_air + c |u - wind| sigma (the wake's
// turbulence growing with the puff) until model.options.max_sigma, and deposits
// when its centroid reaches the ground (its mass to state.deposited).
// `scratch`: the step's buffers (null: its own).
void transport_clusters(const DustModel& model, DustState& state, const AirAtDust& air, double dt,
                        DustScratch* scratch = nullptr);

// The recycling step: clusters beyond model.options.recycle_radius R of the hub are
// removed (their mass to state.removed).
void recycle_clusters(const DustModel& model, DustState& state, const Eigen::Vector2d& hub);

}  // namespace brownout::physics
