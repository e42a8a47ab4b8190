#include "physics/terrain_raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace brownout::physics {

TerrainRaycast::TerrainRaycast(std::span<const Eigen::Vector3f> positions,
                               std::span<const std::uint32_t> indices) {
  const size_t n = indices.size() / 3;
  if (n == 0) throw std::invalid_argument("terrain ray cast: no triangles");
  tri_.reserve(3 * n);
  lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  hi_ = -lo_;
  for (size_t i = 0; i < 3 * n; ++i) {
    if (indices[i] >= positions.size()) throw std::invalid_argument("terrain ray cast: index out of range");
    tri_.push_back(positions[indices[i]].cast<double>());
    lo_ = lo_.cwiseMin(tri_.back().head<2>());
    hi_ = hi_.cwiseMax(tri_.back().head<2>());
  }
  // About two triangles a cell: cell side from the mean triangle's size.
  const Eigen::Vector2d extent = (hi_ - lo_).cwiseMax(1e-6);
  cell_ = std::max(std::sqrt(extent.x() * extent.y() / double(n)), 1e-3);
  nx_ = std::clamp(int(std::ceil(extent.x() / cell_)), 1, 4096);
  ny_ = std::clamp(int(std::ceil(extent.y() / cell_)), 1, 4096);
  cell_ = std::max(extent.x() / nx_, extent.y() / ny_);
  auto cell_range = [&](size_t t, int* x0, int* x1, int* y0, int* y1) {
    Eigen::Vector2d a = tri_[3 * t].head<2>(), b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(tri_[3 * t + k].head<2>());
      b = b.cwiseMax(tri_[3 * t + k].head<2>());
    }
    *x0 = std::clamp(int((a.x() - lo_.x()) / cell_), 0, nx_ - 1);
    *x1 = std::clamp(int((b.x() - lo_.x()) / cell_), 0, nx_ - 1);
    *y0 = std::clamp(int((a.y() - lo_.y()) / cell_), 0, ny_ - 1);
    *y1 = std::clamp(int((b.y() - lo_.y()) / cell_), 0, ny_ - 1);
  };
  // Two passes: count, then fill (a compact list per cell).
  start_.assign(size_t(nx_) * ny_ + 1, 0);
  for (size_t t = 0; t < n; ++t) {
    int x0, x1, y0, y1;
    cell_range(t, &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++start_[size_t(y) * nx_ + x + 1];
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t t = 0; t < n; ++t) {
    int x0, x1, y0, y1;
    cell_range(t, &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) items_[fill[size_t(y) * nx_ + x]++] = std::uint32_t(t);
  }
}

std::optional<TerrainRaycast::Hit> TerrainRaycast::cast(double x, double y, double top) const {
  if (!(x >= lo_.x() && x <= hi_.x() && y >= lo_.y() && y <= hi_.y())) return std::nullopt;
  const int cx = std::clamp(int((x - lo_.x()) / cell_), 0, nx_ - 1);
  const int cy = std::clamp(int((y - lo_.y()) / cell_), 0, ny_ - 1);
  const size_t c = size_t(cy) * nx_ + cx;
  std::optional<Hit> best;
  for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
    const Eigen::Vector3d *v = &tri_[3 * size_t(items_[k])];
    // Barycentric coordinates of (x, y) in the triangle's projection; a
    // small tolerance so a ray down a shared edge hits one of the two.
    const double d = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
    if (std::abs(d) < 1e-12) continue;  // vertical triangle: a ray down its plane meets no area
    const double l1 = ((x - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (y - v[0].y())) / d;
    const double l2 = ((v[1].x() - v[0].x()) * (y - v[0].y()) - (x - v[0].x()) * (v[1].y() - v[0].y())) / d;
    const double l0 = 1 - l1 - l2;
    constexpr double kEdge = -1e-9;
    if (l0 < kEdge || l1 < kEdge || l2 < kEdge) continue;
    const double z = l0 * v[0].z() + l1 * v[1].z() + l2 * v[2].z();
    if (z <= top && (!best || z > best->z)) best = Hit{z, size_t(items_[k])};
  }
  return best;
}

std::optional<double> TerrainRaycast::height_below(const Eigen::Vector3d& from) const {
  const std::optional<Hit> hit = cast(from.x(), from.y(), from.z());
  return hit ? std::optional<double>(hit->z) : std::nullopt;
}

std::optional<double> TerrainRaycast::height_at(double x, double y) const {
  const std::optional<Hit> hit = cast(x, y, std::numeric_limits<double>::infinity());
  return hit ? std::optional<double>(hit->z) : std::nullopt;
}

std::optional<size_t> TerrainRaycast::triangle_at(double x, double y) const {
  const std::optional<Hit> hit = cast(x, y, std::numeric_limits<double>::infinity());
  return hit ? std::optional<size_t>(hit->triangle) : std::nullopt;
}

}  // namespace brownout::physics
