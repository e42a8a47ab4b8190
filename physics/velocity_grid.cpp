#include "physics/velocity_grid.h"

#include <algorithm>
#include <cmath>

namespace brownout::physics {

void VelocityGrid::sample(const FreeWake& wake, const Eigen::Vector3d& centre,
                          const VelocityGridSpec& spec) {
  spec_ = spec;
  nx_ = ny_ = int(std::ceil(2.0 * spec.half_width / spec.spacing)) + 1;
  origin_ = {centre.x() - spec.half_width, centre.y() - spec.half_width, wake.ground_height()};
  points_.clear();
  for (double h : spec.levels)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        points_.emplace_back(origin_.x() + i * spec.spacing, origin_.y() + j * spec.spacing,
                             origin_.z() + h);
  values_.resize(points_.size());
  wake.velocity(points_, values_);
}

bool VelocityGrid::contains(const Eigen::Vector3d& p) const {
  if (points_.empty()) return false;
  const double fx = (p.x() - origin_.x()) / spec_.spacing, fy = (p.y() - origin_.y()) / spec_.spacing;
  const double h = p.z() - origin_.z();
  return fx >= 0 && fy >= 0 && fx <= nx_ - 1 && fy <= ny_ - 1 && h <= spec_.levels.back();
}

Eigen::Vector3d VelocityGrid::at(const Eigen::Vector3d& p, const Eigen::Vector3d& fallback) const {
  if (!contains(p)) return fallback;
  const double fx = (p.x() - origin_.x()) / spec_.spacing, fy = (p.y() - origin_.y()) / spec_.spacing;
  const int i = std::min(int(fx), nx_ - 2), j = std::min(int(fy), ny_ - 2);
  const double tx = fx - i, ty = fy - j;
  // Levels are uneven: find the pair around h (below the first level, the
  // first level's value scaled down to zero on the ground, where the
  // images leave only tangential flow and the log law takes it to zero).
  const double h = p.z() - origin_.z();
  const auto& lv = spec_.levels;
  int k = int(std::upper_bound(lv.begin(), lv.end(), h) - lv.begin()) - 1;
  double tz, scale = 1.0;
  if (k < 0) {
    k = 0;
    tz = 0.0;
    scale = std::max(h, 0.0) / lv[0];
  } else if (k >= int(lv.size()) - 1) {
    k = int(lv.size()) - 2;
    tz = 1.0;
  } else {
    tz = (h - lv[k]) / (lv[k + 1] - lv[k]);
  }
  auto value = [&](int ii, int jj, int kk) { return values_[(size_t(kk) * ny_ + jj) * nx_ + ii]; };
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        v += (di ? tx : 1 - tx) * (dj ? ty : 1 - ty) * (dk ? tz : 1 - tz) * value(i + di, j + dj, k + dk);
  return scale * v;
}

}  // namespace brownout::physics
