#include "physics/cluster_transport.h"

#include <chrono>
#include <cmath>

#include "physics/dust_state.h"
#include "physics/ground_cover.h"
#include "physics/deterministic_math.h"

namespace brownout::physics {

double response_time(double d, double rho_p, double w, const Atmosphere& air) {
  const double re = w * d / air.kinematic_viscosity();
  // tau = 4 rho_p D / (3 rho_a C_D |w|) with C_D = 24/Re (1 + 0.15 Re^0.687).
  return rho_p * d * d / (18.0 * air.dynamic_viscosity * (1.0 + 0.15 * dmath::pow(re, 0.687)));
}

double terminal_speed(double d, double rho_p, const Atmosphere& air) {
  double v = kGravity * response_time(d, rho_p, 0.0, air);  // Stokes first
  for (int i = 0; i < 200; ++i) {
    const double next = kGravity * response_time(d, rho_p, v, air);
    if (std::abs(next - v) < 1e-13 * next) return next;
    v = 0.5 * (v + next);
  }
  return v;
}

void advance_cluster(DustCluster& c, const Eigen::Vector3d& u, double terminal, double tau,
                     double dt) {
  advance_cluster(c, u, terminal, tau, dmath::exp(-dt / tau), dt);
}

void advance_cluster(DustCluster& c, const Eigen::Vector3d& u, double terminal, double tau, double decay,
                     double dt) {
  const Eigen::Vector3d v_eq = u - Eigen::Vector3d(0, 0, terminal);
  const Eigen::Vector3d dv = c.velocity - v_eq;
  c.position += v_eq * dt + dv * (tau * (1.0 - decay));
  c.velocity = v_eq + dv * decay;
  c.age += dt;
}

void AirAtDust::at(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out) const {
  const auto start = std::chrono::steady_clock::now();
  wake_velocity(wake, state, p, out, scratch);
  if (seconds) *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void transport_clusters(const DustModel& model, DustState& state, const AirAtDust& air, double dt,
                        DustScratch* scratch) {
  DustScratch own;
  DustScratch& s = scratch ? *scratch : own;
  std::vector<DustCluster>& clusters = state.clusters;
  std::vector<Eigen::Vector3d> &at = s.at, &air_velocity = s.air;
  at.resize(clusters.size());
  air_velocity.resize(clusters.size());
  for (size_t i = 0; i < at.size(); ++i) at[i] = clusters[i].position;
  air.at(at, air_velocity);
  // e^{-dt/tau} depends on the size class alone: once per class.
  std::vector<double>& decay = s.decay;
  decay.resize(model.classes.size());
  for (size_t b = 0; b < decay.size(); ++b) decay[b] = dmath::exp(-dt / model.classes[b].tau);
  // (One thread: the work per cluster is too light to pay for moving the
  // clusters to another core's cache; measured slower on two.)
  for (size_t i = 0; i < clusters.size();) {
    DustCluster& d = clusters[i];
    const SizeClass& size = model.classes[size_t(d.bin)];
    const Eigen::Vector3d u = air_velocity[i];
    advance_cluster(d, u, size.terminal, size.tau, decay[size_t(d.bin)], dt);
    // K: calm air plus the wake's turbulence, growing with the puff.
    const Eigen::Vector3d wind = model.options.wind.velocity(d.position.z() - air.ground_z());
    const double k =
        model.options.atmospheric_diffusivity + model.options.turbulence_coefficient * (u - wind).norm() * d.sigma;
    if (d.sigma < model.options.max_sigma) diffuse_cluster(d, k, dt);
    // A centroid that reaches the ground deposits: none is ever below it.
    if (d.position.z() <= air.ground_z()) {
      remove_cluster(model, state, i, state.deposited);
      // The last cluster took its place: so does its air.
      air_velocity[i] = air_velocity.back();
      air_velocity.pop_back();
      continue;
    }
    ++i;
  }
}

void recycle_clusters(const DustModel& model, DustState& state, const Eigen::Vector2d& hub) {
  const double r = model.options.recycle_radius * model.reference_radius, r2 = r * r;
  for (size_t i = 0; i < state.clusters.size();) {
    if ((state.clusters[i].position.head<2>() - hub).squaredNorm() > r2) {
      remove_cluster(model, state, i, state.removed);
      continue;
    }
    ++i;
  }
}

}  // namespace brownout::physics
