#include "physics/wind.h"

#include <cmath>

#include "physics/deterministic_math.h"

namespace brownout::physics {

Eigen::Vector3d Wind::velocity(double z) const {
  if (speed == 0.0 || z <= 0.0) return Eigen::Vector3d::Zero();
  // eq. 2, the log law, scaled to U_r at z_r.
  const double u = speed * dmath::log((z + roughness) / roughness) /
                   dmath::log((reference_height + roughness) / roughness);
  // Blowing from `from`, so towards the opposite direction.
  return -u * Eigen::Vector3d(dmath::sin(from_rad), dmath::cos(from_rad), 0.0);
}

GriddedFlow::GriddedFlow(Eigen::Vector3d origin, Eigen::Vector3d spacing, int nx, int ny, int nz,
                         std::vector<Eigen::Vector3d> u)
    : origin_(origin), spacing_(spacing), nx_(nx), ny_(ny), nz_(nz), u_(std::move(u)) {}

Eigen::Vector3d GriddedFlow::velocity(const Eigen::Vector3d& p, double) const {
  const Eigen::Vector3d f = (p - origin_).cwiseQuotient(spacing_);
  const int n[3] = {nx_, ny_, nz_};
  int i0[3];
  double w[3];
  for (int k = 0; k < 3; ++k) {
    if (!(f[k] >= 0.0) || f[k] > n[k] - 1) return Eigen::Vector3d::Zero();
    i0[k] = std::min(int(f[k]), std::max(n[k] - 2, 0));
    w[k] = n[k] > 1 ? f[k] - i0[k] : 0.0;
  }
  auto at = [&](int i, int j, int k) {
    i = std::min(i, nx_ - 1);
    j = std::min(j, ny_ - 1);
    k = std::min(k, nz_ - 1);
    return u_[(size_t(k) * ny_ + j) * nx_ + i];
  };
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        v += (di ? w[0] : 1 - w[0]) * (dj ? w[1] : 1 - w[1]) * (dk ? w[2] : 1 - w[2]) *
             at(i0[0] + di, i0[1] + dj, i0[2] + dk);
  return v;
}

}  // namespace brownout::physics
