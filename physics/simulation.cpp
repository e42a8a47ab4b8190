#include "physics/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/obscuration.h"

namespace brownout::physics {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Simulation::Simulation(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers,
                       SimulationOptions options)
    : aircraft_(std::move(aircraft)),
      covers_(std::move(covers)),
      options_(std::move(options)),
      cells_(1.0, &covers_) {
  require(!aircraft_.rotors.empty(), "aircraft: no rotors");
  require(mass_kg > 0 && std::isfinite(mass_kg), "mass must be > 0 kg");
  for (const GroundCover& cover : covers_.covers()) {
    const std::string name = "ground cover " + cover.name + ": ";
    require(cover.diameter > 0, name + "diameter must be > 0");
    const std::vector<SizeBin> bins = cover.bins();
    require(bins.size() <= size_t(kMaxSizeBins), name + "at most 8 size bins");
    double sum = 0;
    for (const SizeBin& b : bins) {
      require(b.diameter > 0 && b.fraction >= 0, name + "size bins: diameter > 0, fraction >= 0");
      sum += b.fraction;
    }
    require(std::abs(sum - 1.0) < 1e-6, name + "size bin fractions must sum to 1");
    require(cover.particle_density > 0, name + "particle density must be > 0");
    require(cover.friction > 0, name + "friction coefficient must be > 0");
    require(cover.surface_loading >= 0, name + "surface loading must be >= 0");
    require(cover.roughness > 0 && cover.displacement_height > 0,
            name + "roughness and displacement height must be > 0");
  }
  require(options_.cluster_budget >= 1 && options_.cluster_budget <= 10'000'000,
          "cluster budget must be 1 to 10,000,000 (about 100 bytes each)");
  reference_radius_ = aircraft_.rotors[0].radius;
  for (const auto& r : aircraft_.rotors) reference_radius_ = std::max(reference_radius_, r.radius);
  const double cell = options_.cell_size > 0 ? options_.cell_size : 0.5 * reference_radius_;
  // Each cover's sizes settle and respond at their own speeds.
  for (size_t c = 0; c < covers_.covers().size(); ++c) {
    const GroundCover& cover = covers_.covers()[c];
    first_bin_.push_back(bins_.size());
    for (const SizeBin& b : cover.bins()) {
      const double vt = terminal_speed(b.diameter, cover.particle_density, options_.air);
      bins_.push_back({int(c), b.diameter, vt,
                       response_time(b.diameter, cover.particle_density, vt, options_.air),
                       cover.with_diameter(b.diameter)});
    }
  }
  first_bin_.push_back(bins_.size());  // past the last cover's: a cover's count is the difference
  deposited_.assign(covers_.covers().size(), 0.0);
  removed_.assign(covers_.covers().size(), 0.0);
  cells_ = GroundCells(cell, &covers_);
  wake_ = std::make_unique<FreeWake>(aircraft_, mass_kg, options_.air, options_.wake, options_.wind,
                                     options_.external);
  // The flow grid covers the lifting region and a margin.
  grid_spec_.half_width = (options_.active_radius + 1.0) * reference_radius_;
  grid_spec_.spacing = reference_radius_ / 2.5;
}

Eigen::Vector3d Simulation::air_velocity(const Eigen::Vector3d& p) const {
  // Outside the grid the wake's far field is small: the wind alone.
  return grid_.at(p, options_.wind.velocity(p.z() - wake_->ground_height()));
}

void Simulation::update(const AircraftState& next, double hat, double dt) {
  require(dt > 0 && std::isfinite(dt), "update: dt must be > 0 s (got " + std::to_string(dt) + ")");
  require(next.position.allFinite() && std::isfinite(hat), "update: the aircraft state must be finite");
  if (!started_) {
    wake_->reset(next, hat, 0.0);
    state_ = next;
    started_ = true;
  }
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto c0 = clock::now();
  // The wake in its own steps, the aircraft moved linearly across the frame.
  const AircraftState from = state_;
  const double t0 = time_, t1 = time_ + dt;
  while (wake_->time() + 0.5 * wake_->time_step() < t1) {
    const double s = std::clamp((wake_->time() + wake_->time_step() - t0) / dt, 0.0, 1.0);
    AircraftState mid = next;
    mid.position = from.position + s * (next.position - from.position);
    const double ground_z = next.position.z() - hat;
    wake_->step(mid, mid.position.z() - ground_z);
  }
  state_ = next;
  time_ = t1;
  const auto c1 = clock::now();
  since_grid_ += dt;
  if (since_grid_ >= options_.grid_interval - 1e-12) {
    const Eigen::Vector3d centre = wake_->hub(0);
    grid_.sample(*wake_, centre, grid_spec_);
    since_grid_ = 0;
  }
  const auto c2 = clock::now();
  entrain(dt);
  const auto c3 = clock::now();
  transport(dt);
  recycle();
  const auto c4 = clock::now();
  times_.wake += seconds(c0, c1);
  times_.flow_grid += seconds(c1, c2);
  times_.entrainment += seconds(c2, c3);
  times_.transport += seconds(c3, c4);
}

void Simulation::entrain(double dt) {
  const double ground_z = wake_->ground_height();
  const Eigen::Vector2d hub = wake_->hub(0).head<2>();
  for (const Eigen::Vector2d& c : cells_.centres_near(hub, options_.active_radius * reference_radius_)) {
    GroundCell& cell = cells_.at(c);
    if (cell.cover == GroundCoverMap::kBare) continue;
    const GroundCover& cover = covers_.covers()[size_t(cell.cover)];
    const size_t first = first_bin_[size_t(cell.cover)];
    const size_t count = first_bin_[size_t(cell.cover) + 1] - first;
    cell.since_emit += dt;
    // U at the cell's cover's displacement height, u* by the log law over
    // its roughness, the flux law per size.
    const double h = cover.displacement_height;
    const Eigen::Vector3d p(c.x(), c.y(), ground_z + h);
    const double u = air_velocity(p).head<2>().norm();
    const double u_star = friction_velocity(u, h, cover.roughness);
    bool any_pending = false;
    for (size_t b = 0; b < count; ++b) {
      if (cell.mass[b] > 0) {
        const double flux = vertical_dust_flux(bins_[first + b].at_size, options_.air, u_star);
        const double lifted = std::min(cell.mass[b], flux * cells_.cell_area() * dt);
        cell.mass[b] -= lifted;
        cell.pending[b] += lifted;
      }
      any_pending |= cell.pending[b] > 0;
    }
    // Release what was lifted as one cluster per size now and then (a
    // cluster per cell per step would exhaust any budget).
    if (!any_pending || cell.since_emit < options_.emission_interval) continue;
    for (size_t b = 0; b < count; ++b) {
      if (!(cell.pending[b] > 0)) continue;
      DustCluster d;
      d.diameter = bins_[first + b].diameter;
      d.density = cover.particle_density;
      d.bin = int(first + b);
      d.mass = cell.pending[b];
      d.sigma = 0.5 * cells_.cell_size();
      d.position = {c.x(), c.y(), ground_z + std::max(h, 0.5 * d.sigma)};
      d.velocity = air_velocity(d.position);
      if (dust_.size() >= options_.cluster_budget) {
        // At the budget: the cluster farthest from the aircraft makes room.
        auto far = std::max_element(
            dust_.begin(), dust_.end(), [&](const DustCluster& a, const DustCluster& o) {
              return (a.position.head<2>() - hub).squaredNorm() <
                     (o.position.head<2>() - hub).squaredNorm();
            });
        remove_cluster_mass(*far);
        *far = dust_.back();
        dust_.pop_back();
      }
      dust_.push_back(d);
      cell.pending[b] = 0;
    }
    cell.since_emit = 0;
  }
}

void Simulation::transport(double dt) {
  const double ground_z = wake_->ground_height();
  for (size_t i = 0; i < dust_.size();) {
    DustCluster& d = dust_[i];
    const Eigen::Vector3d u = air_velocity(d.position);
    advance_cluster(d, u, bins_[d.bin].terminal, bins_[d.bin].tau, dt);
    // K: calm air plus the wake's turbulence, growing with the puff.
    const Eigen::Vector3d wind = options_.wind.velocity(d.position.z() - ground_z);
    const double k = options_.atmospheric_diffusivity +
                     options_.turbulence_coefficient * (u - wind).norm() * d.sigma;
    if (d.sigma < options_.max_sigma) diffuse_cluster(d, k, dt);
    // A centroid that reaches the ground deposits: none is ever below it.
    if (d.position.z() <= ground_z) {
      deposited_[size_t(source_cover(d))] += d.mass;
      dust_[i] = dust_.back();
      dust_.pop_back();
      continue;
    }
    ++i;
  }
}

void Simulation::recycle() {
  const Eigen::Vector2d hub = wake_->hub(0).head<2>();
  const double r2 = std::pow(options_.recycle_radius * reference_radius_, 2);
  for (size_t i = 0; i < dust_.size();) {
    if ((dust_[i].position.head<2>() - hub).squaredNorm() > r2) {
      remove_cluster_mass(dust_[i]);
      dust_[i] = dust_.back();
      dust_.pop_back();
      continue;
    }
    ++i;
  }
}

std::vector<MassBudget> Simulation::mass_budget_by_cover() const {
  const size_t n = covers_.covers().size();
  std::vector<MassBudget> out(n);
  const std::vector<double> ground = cells_.ground_mass_by_cover();
  const std::vector<double> pending = cells_.pending_mass_by_cover();
  const std::vector<double> airborne = airborne_mass_by_cover();
  for (size_t c = 0; c < n; ++c) {
    out[c].initial = cells_.initial_mass_by_cover()[c];
    out[c].ground = ground[c];
    out[c].airborne = pending[c] + airborne[c];
    out[c].deposited = deposited_[c];
    out[c].removed = removed_[c];
  }
  return out;
}

MassBudget Simulation::mass_budget() const {
  MassBudget total;
  for (const MassBudget& b : mass_budget_by_cover()) {
    total.initial += b.initial;
    total.ground += b.ground;
    total.airborne += b.airborne;
    total.deposited += b.deposited;
    total.removed += b.removed;
  }
  return total;
}

std::vector<double> Simulation::airborne_mass_by_cover() const {
  std::vector<double> m(covers_.covers().size(), 0.0);
  for (const DustCluster& d : dust_) m[size_t(source_cover(d))] += d.mass;
  return m;
}

VisibilityMetrics Simulation::metrics(const Eigen::Vector3d& eye_body,
                                      const Eigen::Vector3d& landing_point) const {
  ViewOfGround view;
  view.eye = state_.position + state_.world_from_body() * eye_body;
  view.heading = state_.heading;
  view.landing_point = landing_point;
  view.ground_z = wake_->ground_height();
  const std::vector<Cluster> c = render_clusters();
  VisibilityMetrics m = visibility_metrics(c, view);
  std::vector<std::pair<double, double>> heights, radii;
  for (const DustCluster& d : dust_) {
    m.airborne_mass += d.mass;
    heights.emplace_back(d.position.z() - view.ground_z, d.mass);
    radii.emplace_back((d.position.head<2>() - landing_point.head<2>()).norm(), d.mass);
  }
  m.cloud_height = mass_weighted_percentile(heights, 0.95);
  m.cloud_radius = mass_weighted_percentile(radii, 0.95);
  return m;
}

std::vector<ClusterView> Simulation::clusters() const {
  std::vector<ClusterView> out;
  out.reserve(dust_.size());
  for (const Cluster& c : render_clusters())
    out.push_back({c.position, c.sigma, 0.5 * c.diameter, c.count,
                   1.0 - std::exp(-central_optical_depth(c))});
  return out;
}

std::vector<Cluster> Simulation::render_clusters() const {
  std::vector<Cluster> out;
  out.reserve(dust_.size());
  for (const DustCluster& d : dust_) {
    Cluster c;
    c.position = d.position;
    c.sigma = d.sigma;
    c.count = d.count();
    c.diameter = d.diameter;
    c.color = covers_.covers()[size_t(source_cover(d))].albedo;
    out.push_back(c);
  }
  return out;
}

}  // namespace brownout::physics
