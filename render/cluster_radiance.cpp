#include "render/cluster_radiance.h"

#include <algorithm>
#include <cmath>

namespace brownout::render {

Eigen::Vector3d cluster_radiance(const physics::Cluster& c, const ClusterLight& light,
                                 const RenderSettings& s, const Eigen::Vector3d& eye) {
  const Eigen::Vector3d colour = c.color.cast<double>();
  if (!s.lit) return colour;
  // The dust's single-scattering albedo from its bulk colour R, the
  // reflectance of a deep layer of it: w = 1 - ((1 - R) / (1 + R))^2
  // (Hapke 1981; dust.vert gives the reasoning).
  const Eigen::Vector3d bulk = colour.cwiseMax(0.0).cwiseMin(1.0);
  Eigen::Vector3d albedo;
  for (int k = 0; k < 3; ++k) albedo[k] = 1.0 - std::pow((1.0 - bulk[k]) / (1.0 + bulk[k]), 2);
  const Eigen::Vector3d sun_direction = s.sun_direction.cast<double>();
  const Eigen::Vector3d to_centre = c.position - eye;
  const double L = to_centre.norm();
  const Eigen::Vector3d w = L > 1e-20 ? Eigen::Vector3d(to_centre / L) : Eigen::Vector3d::Zero();
  // Henyey-Greenstein times 4 pi per scattering order, each order's
  // asymmetry c^i g (cluster_lighting.h: the octaves).
  const double cos_theta = w.dot(sun_direction);
  double g = s.phase_g, sun = 0.0;
  for (int i = 0; i < kPhaseSlots; ++i) {
    sun += (1.0 - g * g) / std::pow(1.0 + g * g - 2.0 * g * cos_theta, 1.5) *
           double(light.sun[size_t(i)]);
    g *= kOctaveEccentricity;
  }
  const Eigen::Vector3d ambient = s.ambient.cast<double>(), sun_colour = s.sun_color.cast<double>();
  const Eigen::Vector3d ground = bulk.cwiseProduct(
      ambient + sun_colour * (std::max(sun_direction.z(), 0.0) * double(light.ground_sun)));
  return albedo.cwiseProduct(ambient * double(light.sky) + ground * double(light.ground) +
                             sun_colour * sun);
}

}  // namespace brownout::render
