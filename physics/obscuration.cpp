#include "physics/obscuration.h"

#include <cmath>
#include <numbers>

#include "physics/deterministic_math.h"

namespace brownout::physics {

double central_optical_depth(const Cluster& cluster) {
  // eq. 5 at b = 0: Q pi a^2 N / (2 pi sigma^2) = Q a^2 N / (2 sigma^2).
  const double a = 0.5 * cluster.diameter;
  return kExtinctionEfficiency * a * a * cluster.count / (2.0 * cluster.sigma * cluster.sigma);
}

double optical_depth_at_impact(const Cluster& cluster, double impact_parameter) {
  const double s = cluster.sigma;
  return central_optical_depth(cluster) *
         dmath::exp(-impact_parameter * impact_parameter / (2.0 * s * s));
}

double normal_cdf(double x) {
  // Past 9 (in sigmas) the tail is below 1.2e-19: 0 or 1, without the
  // erfc, which costs ~5x glibc's in its deterministic form. Most clusters
  // a metrics ray meets lie wholly between its ends.
  if (x > 9.0) return 1.0;
  if (x < -9.0) return 0.0;
  return 0.5 * dmath::erfc(-x / std::numbers::sqrt2);
}

double cutoff_impact_parameter(const Cluster& cluster, double epsilon) {
  const double tau0 = central_optical_depth(cluster);
  if (!(tau0 > epsilon)) return 0.0;
  return cluster.sigma * std::sqrt(2.0 * dmath::log(tau0 / epsilon));
}

double optical_depth_along_segment(const Cluster& cluster, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction, double s_begin,
                                   double s_end) {
  // Closest approach of the ray to the centroid: s_c along the ray, b across.
  const Eigen::Vector3d to_centre = cluster.position - origin;
  const double s_centre = to_centre.dot(direction);
  const double b2 = std::max(0.0, to_centre.squaredNorm() - s_centre * s_centre);
  const double sigma = cluster.sigma;
  // Beyond 7 sigma the line sees exp(-24.5) ~ 2e-11 of tau0: nothing.
  if (b2 > 49.0 * sigma * sigma) return 0.0;
  const double tau_line = central_optical_depth(cluster) * dmath::exp(-b2 / (2.0 * sigma * sigma));
  // The density along the ray is a Gaussian in s: the visible part is the
  // difference of two normal CDFs (docs/model.md, Obscuration).
  const double upper = std::isinf(s_end) ? 1.0 : normal_cdf((s_end - s_centre) / sigma);
  const double lower = normal_cdf((s_begin - s_centre) / sigma);
  return tau_line * std::max(0.0, upper - lower);
}

double transmittance_along_segment(std::span<const Cluster> clusters,
                                   const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction, double s_begin,
                                   double s_end) {
  double tau = 0.0;
  for (const Cluster& c : clusters)
    tau += optical_depth_along_segment(c, origin, direction, s_begin, s_end);
  return dmath::exp(-tau);
}

}  // namespace brownout::physics
