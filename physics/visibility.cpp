#include "physics/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "physics/obscuration.h"
#include "physics/parallel.h"

namespace brownout::physics {
namespace {

}  // namespace

double mass_weighted_percentile(std::vector<std::pair<double, double>> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double total = 0;
  for (const auto& [x, w] : v) total += w;
  double acc = 0;
  for (const auto& [x, w] : v) {
    acc += w;
    if (acc >= q * total) return x;
  }
  return v.back().first;
}

namespace {

// The clusters prepared once for many rays: centroid, sigma, tau0.
struct RayTracer {
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> sigma, tau0;

  explicit RayTracer(std::span<const Cluster> clusters) {
    for (const Cluster& c : clusters) {
      const double t = central_optical_depth(c);
      if (!(t > 1e-9)) continue;  // cannot matter on any ray
      centre.push_back(c.position);
      sigma.push_back(c.sigma);
      tau0.push_back(t);
    }
  }
  // The same sum as transmittance_along_segment, with the far clusters
  // rejected before any exp or erfc.
  double transmittance(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double s_end) const {
    double tau = 0;
    for (size_t i = 0; i < centre.size(); ++i) {
      const Eigen::Vector3d to = centre[i] - o;
      const double sc = to.dot(d), b2 = to.squaredNorm() - sc * sc, s2 = sigma[i] * sigma[i];
      if (b2 > 49.0 * s2) continue;
      const double upper = std::isinf(s_end) ? 1.0 : normal_cdf((s_end - sc) / sigma[i]);
      tau += tau0[i] * std::exp(-b2 / (2 * s2)) * std::max(0.0, upper - normal_cdf(-sc / sigma[i]));
    }
    return std::exp(-tau);
  }
};

}  // namespace

VisibilityMetrics visibility_metrics(std::span<const Cluster> clusters, const ViewOfGround& view) {
  VisibilityMetrics m;
  m.cluster_count = clusters.size();
  const RayTracer tracer(clusters);
  // Eye to the landing point.
  const Eigen::Vector3d to_landing = view.landing_point - view.eye;
  m.landing_transmittance = tracer.transmittance(view.eye, to_landing.normalized(), to_landing.norm());
  // Horizon ahead.
  const Eigen::Vector3d ahead(std::sin(view.heading), std::cos(view.heading), 0.0);
  m.horizon_transmittance =
      tracer.transmittance(view.eye, ahead, std::numeric_limits<double>::infinity());
  // The lower field of view: rays from 2 deg below the horizon to the
  // lowest depression, across the horizontal field of view, that reach the
  // ground; the share of them with T > 0.5.
  const int columns = 13, rows = 7;
  const double height = view.eye.z() - view.ground_z;
  std::vector<char> visible(size_t(columns) * rows, 0);
  if (height > 0)
    parallel_for(visible.size(), default_thread_count(), [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k) {
        const int i = int(k) % columns, j = int(k) / columns;
        const double depression =
            2.0 * M_PI / 180 + (view.lowest_depression - 2.0 * M_PI / 180) * j / (rows - 1);
        const double az = view.heading + view.horizontal_fov * (double(i) / (columns - 1) - 0.5);
        const Eigen::Vector3d d(std::sin(az) * std::cos(depression),
                                std::cos(az) * std::cos(depression), -std::sin(depression));
        visible[k] = tracer.transmittance(view.eye, d, height / std::sin(depression)) > 0.5;
      }
    }, 8);
  int seen = 0;
  for (char v : visible) seen += v;
  m.ground_visible_fraction = height > 0 ? double(seen) / visible.size() : 1.0;
  return m;
}

}  // namespace brownout::physics
