#include "physics/wake_probes.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "physics/deterministic_math.h"

namespace brownout::physics {

double disk_mean_inflow(const FreeWake& wake, size_t rotor, int radial, int azimuthal) {
  const RotorSpec& r = wake.aircraft().rotors[rotor];
  const Eigen::Vector3d hub = wake.hub(rotor), axis = wake.shaft_axis(rotor);
  const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  std::vector<Eigen::Vector3d> points, u;
  std::vector<double> weight;
  for (int i = 0; i < radial; ++i) {
    const double rr = (i + 0.5) / radial * r.radius;
    for (int j = 0; j < azimuthal; ++j) {
      const double psi = 2.0 * std::numbers::pi * (j + 0.5) / azimuthal;
      points.push_back(hub + rr * (dmath::cos(psi) * e1 + dmath::sin(psi) * e2));
      weight.push_back(rr);  // annulus area grows with r
    }
  }
  u.resize(points.size());
  wake.induced_velocity(points, u);
  double sum = 0, wsum = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    sum += -u[k].dot(axis) * weight[k];
    wsum += weight[k];
  }
  return sum / wsum;
}

double wake_radius_at_depth(const FreeWake& wake, size_t rotor, double depth) {
  const Eigen::Vector3d hub = wake.hub(rotor), axis = wake.shaft_axis(rotor);
  double sum = 0;
  int n = 0;
  for (const auto& f : wake.filaments(rotor))
    for (size_t k = 0; k + 1 < f.size(); ++k) {
      const double d0 = -(f[k] - hub).dot(axis), d1 = -(f[k + 1] - hub).dot(axis);
      if ((d0 - depth) * (d1 - depth) > 0 || d0 == d1) continue;
      const double s = (depth - d0) / (d1 - d0);
      const Eigen::Vector3d p = f[k] + s * (f[k + 1] - f[k]) - hub;
      sum += (p - p.dot(axis) * axis).norm();
      ++n;
      break;  // the first passage of this filament
    }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace brownout::physics
