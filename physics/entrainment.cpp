#include "physics/entrainment.h"

#include <cmath>
#include <numeric>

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

}  // namespace brownout::physics
