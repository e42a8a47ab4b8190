#include "physics/entrainment.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "physics/dust_state.h"

namespace brownout::physics {

GroundCells::GroundCells(double cell_size, const GroundCoverMap* map)
    : size_(cell_size), map_(map), initial_(map->covers().size(), 0.0) {}

std::int64_t GroundCells::key(const Eigen::Vector2d& p) const {
  const std::int64_t i = std::int64_t(std::floor(p.x() / size_));
  const std::int64_t j = std::int64_t(std::floor(p.y() / size_));
  return (i + (1ll << 30)) * (1ll << 31) + (j + (1ll << 30));
}

Eigen::Vector2d GroundCells::centre_of(const Eigen::Vector2d& p) const {
  return {(std::floor(p.x() / size_) + 0.5) * size_, (std::floor(p.y() / size_) + 0.5) * size_};
}

GroundCell& GroundCells::at(const Eigen::Vector2d& p) {
  auto [it, created] = cells_.try_emplace(key(p));
  if (created) {
    // The cover under the cell's centre, its loose material split by size.
    GroundCell& cell = it->second;
    cell.cover = map_->cover_at(centre_of(p));
    if (cell.cover != GroundCoverMap::kBare) {
      const GroundCover& c = map_->covers()[size_t(cell.cover)];
      const std::vector<SizeBin> bins = c.bins();
      for (size_t b = 0; b < bins.size(); ++b) {
        cell.mass[b] = c.surface_loading * cell_area() * bins[b].fraction;
        initial_[size_t(cell.cover)] += cell.mass[b];
      }
    }
  }
  return it->second;
}

std::vector<Eigen::Vector2d> GroundCells::centres_near(const Eigen::Vector2d& p,
                                                       double radius) const {
  std::vector<Eigen::Vector2d> out;
  const int n = int(std::ceil(radius / size_)) + 1;
  const Eigen::Vector2d c = centre_of(p);
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const Eigen::Vector2d q = c + size_ * Eigen::Vector2d(i, j);
      if ((q - p).norm() <= radius) out.push_back(q);
    }
  return out;
}

double GroundCells::initial_mass() const {
  return std::accumulate(initial_.begin(), initial_.end(), 0.0);
}

std::vector<double> GroundCells::ground_mass_by_cover() const {
  std::vector<double> m(initial_.size(), 0.0);
  for (const auto& [k, c] : cells_)
    if (c.cover != GroundCoverMap::kBare)
      for (double v : c.mass) m[size_t(c.cover)] += v;
  return m;
}

std::vector<double> GroundCells::pending_mass_by_cover() const {
  std::vector<double> m(initial_.size(), 0.0);
  for (const auto& [k, c] : cells_)
    if (c.cover != GroundCoverMap::kBare)
      for (double v : c.pending) m[size_t(c.cover)] += v;
  return m;
}

double GroundCells::ground_mass() const {
  const std::vector<double> m = ground_mass_by_cover();
  return std::accumulate(m.begin(), m.end(), 0.0);
}

double GroundCells::pending_mass() const {
  const std::vector<double> m = pending_mass_by_cover();
  return std::accumulate(m.begin(), m.end(), 0.0);
}

void entrain(const DustModel& model, DustState& state, const AirAtDust& air, const Eigen::Vector2d& hub, double dt,
             DustScratch* scratch) {
  DustScratch own;
  DustScratch& s = scratch ? *scratch : own;
  GroundCells& cells = state.cells;
  // The cells that can lift, and the air at each one's cover's
  // displacement height, in one batch.
  std::vector<GroundCell*>& active = s.active;
  std::vector<Eigen::Vector3d> &at = s.at, &air_velocity = s.air;
  active.clear();
  at.clear();
  for (const Eigen::Vector2d& c : cells.centres_near(hub, model.options.active_radius * model.reference_radius)) {
    GroundCell& cell = cells.at(c);
    if (cell.cover == GroundCoverMap::kBare) continue;
    active.push_back(&cell);
    at.emplace_back(c.x(), c.y(), air.ground_z() + model.covers.covers()[size_t(cell.cover)].displacement_height);
  }
  air_velocity.resize(at.size());
  air.at(at, air_velocity);
  std::vector<DustCluster>& released = s.released;
  released.clear();
  for (size_t n = 0; n < active.size(); ++n) {
    GroundCell& cell = *active[n];
    const GroundCover& cover = model.covers.covers()[size_t(cell.cover)];
    const size_t first = model.first_class[size_t(cell.cover)];
    const size_t count = model.first_class[size_t(cell.cover) + 1] - first;
    cell.since_emit += dt;
    // U at the cell's cover's displacement height, u* by the log law over
    // its roughness, the flux law per size.
    const double h = cover.displacement_height;
    const double u = air_velocity[n].head<2>().norm();
    const double u_star = friction_velocity(u, h, cover.roughness);
    bool any_pending = false;
    for (size_t b = 0; b < count; ++b) {
      if (cell.mass[b] > 0) {
        const SizeClass& size = model.classes[first + b];
        const double flux = vertical_dust_flux(size.at_size, model.options.air, u_star, size.threshold);
        const double lifted = std::min(cell.mass[b], flux * cells.cell_area() * dt);
        cell.mass[b] -= lifted;
        cell.pending[b] += lifted;
      }
      any_pending |= cell.pending[b] > 0;
    }
    // Release what was lifted as one cluster per size now and then (a
    // cluster per cell per step would exhaust any budget).
    if (!any_pending || cell.since_emit < model.options.emission_interval) continue;
    for (size_t b = 0; b < count; ++b) {
      if (!(cell.pending[b] > 0)) continue;
      DustCluster d;
      d.diameter = model.classes[first + b].diameter;
      d.density = cover.particle_density;
      d.bin = int(first + b);
      d.mass = cell.pending[b];
      d.sigma = 0.5 * cells.cell_size();
      d.position = {at[n].x(), at[n].y(), air.ground_z() + std::max(h, 0.5 * d.sigma)};
      released.push_back(d);
      cell.pending[b] = 0;
    }
    cell.since_emit = 0;
  }
  // The new clusters start with the air where they are released.
  at.resize(released.size());
  air_velocity.resize(released.size());
  for (size_t i = 0; i < released.size(); ++i) at[i] = released[i].position;
  air.at(at, air_velocity);
  std::vector<DustCluster>& clusters = state.clusters;
  for (size_t i = 0; i < released.size(); ++i) {
    released[i].velocity = air_velocity[i];
    released[i].id = state.next_id++;
    released[i].origin = released[i].position;
    clusters.push_back(released[i]);
  }
  // Over the budget the clusters farthest from the aircraft make room, the
  // new ones as much as the others: all that must go are found in one pass
  // (nth_element, ties by index so the choice is the same on every
  // machine), then removed from the back.
  const size_t budget = model.options.cluster_budget;
  if (clusters.size() > budget) {
    const size_t go = clusters.size() - budget;
    std::vector<DustScratch::Candidate>& candidates = s.candidates;
    candidates.resize(clusters.size());
    for (size_t i = 0; i < clusters.size(); ++i)
      candidates[i] = {(clusters[i].position.head<2>() - hub).squaredNorm(), uint32_t(i)};
    auto farther = [](const DustScratch::Candidate& a, const DustScratch::Candidate& b) {
      return a.distance2 != b.distance2 ? a.distance2 > b.distance2 : a.index < b.index;
    };
    std::nth_element(candidates.begin(), candidates.begin() + long(go) - 1, candidates.end(), farther);
    std::vector<uint32_t>& evicted = s.evicted;
    evicted.resize(go);
    for (size_t k = 0; k < go; ++k) evicted[k] = candidates[k].index;
    // Descending, so the last cluster that swap-and-pop moves is never one still to go.
    std::sort(evicted.begin(), evicted.end(), std::greater<>());
    for (uint32_t i : evicted) remove_cluster(model, state, i, state.removed);
  }
}

}  // namespace brownout::physics
