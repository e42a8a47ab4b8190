#include "physics/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "physics/obscuration.h"
#include "physics/parallel.h"
#include "physics/deterministic_math.h"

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

VisibilityMetrics visibility_metrics(std::span<const Cluster> clusters, const ViewOfGround& view) {
  VisibilityMetrics m;
  m.cluster_count = clusters.size();
  // Eye to the landing point.
  const Eigen::Vector3d to_landing = view.landing_point - view.eye;
  m.landing_transmittance = transmittance_along_segment(clusters, view.eye, to_landing.normalized(), 0.0,
                                                        to_landing.norm());
  // Horizon ahead.
  const Eigen::Vector3d ahead(dmath::sin(view.heading), dmath::cos(view.heading), 0.0);
  m.horizon_transmittance =
      transmittance_along_segment(clusters, view.eye, ahead, 0.0, std::numeric_limits<double>::infinity());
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
        const Eigen::Vector3d d(dmath::sin(az) * dmath::cos(depression),
                                dmath::cos(az) * dmath::cos(depression), -dmath::sin(depression));
        visible[k] = transmittance_along_segment(clusters, view.eye, d, 0.0, height / dmath::sin(depression)) > 0.5;
      }
    }, 8);
  int seen = 0;
  for (char v : visible) seen += v;
  m.ground_visible_fraction = height > 0 ? double(seen) / visible.size() : 1.0;
  return m;
}

}  // namespace brownout::physics
