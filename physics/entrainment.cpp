#include "physics/entrainment.h"

#include <cmath>

namespace brownout::physics {

bool CoverRegion::contains(const Eigen::Vector2d& p) const {
  switch (kind) {
    case Kind::kEverywhere:
      return true;
    case Kind::kCircle:
      return (p - centre).norm() <= radius;
    case Kind::kPolygon: {
      // Even-odd rule.
      bool inside = false;
      for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Eigen::Vector2d& a = polygon[i];
        const Eigen::Vector2d& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
          inside = !inside;
      }
      return inside;
    }
  }
  return false;
}

GroundCells::GroundCells(double cell_size, double loading, std::vector<double> fractions,
                         CoverRegion region)
    : size_(cell_size), loading_(loading), fractions_(std::move(fractions)), region_(std::move(region)) {}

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
  if (created && region_.contains(centre_of(p))) {
    // Loose material only inside the cover's region, split by size.
    for (size_t b = 0; b < fractions_.size(); ++b) {
      it->second.mass[b] = loading_ * cell_area() * fractions_[b];
      initial_ += it->second.mass[b];
    }
  }
  return it->second;
}

std::vector<Eigen::Vector2d> GroundCells::centres_near(const Eigen::Vector2d& p, double radius) const {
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

double GroundCells::ground_mass() const {
  double m = 0;
  for (const auto& [k, c] : cells_)
    for (double v : c.mass) m += v;
  return m;
}

double GroundCells::pending_mass() const {
  double m = 0;
  for (const auto& [k, c] : cells_)
    for (double v : c.pending) m += v;
  return m;
}

}  // namespace brownout::physics
