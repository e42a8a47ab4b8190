#include "render/cluster_lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "physics/obscuration.h"

namespace brownout::render {

namespace {

// Trilinear interpolation of a field of n[0] x n[1] x n[2] values (x
// fastest) at q, in units of the spacing from the first value; q is
// clamped to the field, as GL_LINEAR with GL_CLAMP_TO_EDGE does.
template <typename T>
double trilinear(const std::vector<T>& field, const std::array<int, 3>& n, const Eigen::Vector3d& q) {
  std::array<int, 3> i0{};
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(q[a], 0.0, double(n[size_t(a)] - 1));
    i0[size_t(a)] = std::min(int(c), n[size_t(a)] - 2);
    f[size_t(a)] = c - i0[size_t(a)];
  }
  double sum = 0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        sum += w * double(field[(size_t(i0[2] + dz) * size_t(n[1]) + size_t(i0[1] + dy)) * size_t(n[0]) +
                                size_t(i0[0] + dx)]);
      }
  return sum;
}

// A regular grid of the clusters' extinction coefficient (1/m, each cell's
// exact average of every Gaussian), in an orthonormal frame whose third
// axis is `axis`: optical depths along the frame's six axis directions are
// then prefix sums, one pass over the cells each.
class ExtinctionGrid {
 public:
  ExtinctionGrid(std::span<const physics::Cluster> clusters, const LightingGrid& options,
                 const Eigen::Vector3d& axis) {
    // The frame: rows of to_grid_ are its axes in world coordinates.
    const Eigen::Vector3d z = axis.normalized();
    const Eigen::Vector3d helper = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = helper.cross(z).normalized(), y = z.cross(x);
    to_grid_.row(0) = x;
    to_grid_.row(1) = y;
    to_grid_.row(2) = z;
    lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d hi = -lo_;
    std::vector<size_t> used;
    std::vector<double> tau0(clusters.size());
    for (size_t i = 0; i < clusters.size(); ++i) {
      tau0[i] = physics::central_optical_depth(clusters[i]);
      if (!(tau0[i] > options.epsilon)) continue;
      used.push_back(i);
      const Eigen::Vector3d p = to_grid_ * clusters[i].position;
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(kReach * clusters[i].sigma);
      lo_ = lo_.cwiseMin(p - r);
      hi = hi.cwiseMax(p + r);
    }
    if (used.empty()) return;
    const int cells = std::max(options.cells, 2);
    h_ = std::max((hi - lo_).maxCoeff() / cells, 1e-3);
    for (int a = 0; a < 3; ++a) n_[a] = std::max(2, int(std::ceil((hi[a] - lo_[a]) / h_)));
    k_.assign(size_t(n_[0]) * n_[1] * n_[2], 0.0);
    std::array<std::vector<double>, 3> w;
    for (size_t i : used) {
      const physics::Cluster& c = clusters[i];
      const Eigen::Vector3d p = to_grid_ * c.position;
      // Integral of the extinction over space: tau(0) 2 pi sigma^2 (the
      // line integral through the centre of a 3-D Gaussian is 1 / 2 pi
      // sigma^2 of its total). An isotropic Gaussian factors along any
      // orthonormal axes: each cell's share is a product of three.
      const double total = tau0[i] * 2.0 * std::numbers::pi * c.sigma * c.sigma;
      std::array<int, 3> first{}, count{};
      for (int a = 0; a < 3; ++a) {
        first[a] = std::clamp(int(std::floor((p[a] - kReach * c.sigma - lo_[a]) / h_)), 0, n_[a] - 1);
        const int last = std::clamp(int(std::floor((p[a] + kReach * c.sigma - lo_[a]) / h_)), 0, n_[a] - 1);
        count[a] = last - first[a] + 1;
        w[a].resize(size_t(count[a]));
        double previous = physics::normal_cdf((lo_[a] + first[a] * h_ - p[a]) / c.sigma);
        for (int j = 0; j < count[a]; ++j) {
          const double next = physics::normal_cdf((lo_[a] + (first[a] + j + 1) * h_ - p[a]) / c.sigma);
          w[a][size_t(j)] = next - previous;
          previous = next;
        }
      }
      const double scale = total / (h_ * h_ * h_);
      for (int zz = 0; zz < count[2]; ++zz)
        for (int yy = 0; yy < count[1]; ++yy) {
          const double wyz = scale * w[1][size_t(yy)] * w[2][size_t(zz)];
          double* row = &k_[index(first[0], first[1] + yy, first[2] + zz)];
          for (int xx = 0; xx < count[0]; ++xx) row[xx] += wyz * w[0][size_t(xx)];
        }
    }
  }

  bool empty() const { return k_.empty(); }

  // Optical depth from each cell's centre to the grid's edge along axis
  // `a` (0-2) in direction `sign` (+1 or -1): half its own cell, then every
  // cell beyond.
  std::vector<double> depth_along(int a, int sign) const {
    std::vector<double> out(k_.size(), 0.0);
    const std::array<size_t, 3> stride = {1, size_t(n_[0]), size_t(n_[0]) * size_t(n_[1])};
    // The two other axes index the lines along a.
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const int m = n_[a];
    for (int j = 0; j < n_[c]; ++j)
      for (int i = 0; i < n_[b]; ++i) {
        const size_t base = size_t(i) * stride[size_t(b)] + size_t(j) * stride[size_t(c)];
        double beyond = 0;
        for (int s = 0; s < m; ++s) {
          const size_t cell = base + size_t(sign > 0 ? m - 1 - s : s) * stride[size_t(a)];
          out[cell] = (beyond + 0.5 * k_[cell]) * h_;
          beyond += k_[cell];
        }
      }
    return out;
  }

  // The shadow texture (cluster_lighting.h): depth from each face of the
  // cells along the sun (axis 2) to the grid's sun-side edge.
  SunShadow shadow() const {
    SunShadow out;
    if (empty()) return out;
    out.size = {n_[0] + 2, n_[1] + 2, n_[2] + 1};
    out.depth.assign(size_t(out.size[0]) * size_t(out.size[1]) * size_t(out.size[2]), 0.0f);
    for (int y = 0; y < n_[1]; ++y)
      for (int x = 0; x < n_[0]; ++x) {
        double beyond = 0;
        for (int z = n_[2]; z-- > 0;) {
          beyond += k_[index(x, y, z)];
          out.depth[(size_t(z) * size_t(out.size[1]) + size_t(y + 1)) * size_t(out.size[0]) + size_t(x + 1)] =
              float(beyond * h_);
        }
      }
    // World -> cells from lo_ (q), then texel centres: across, cell i's
    // centre q = i + 1/2 is texel i + 1's; along, face s (q = s) is texel s.
    Eigen::Matrix4d cells = Eigen::Matrix4d::Identity();
    cells.topLeftCorner<3, 3>() = to_grid_ / h_;
    cells.topRightCorner<3, 1>() = -lo_ / h_;
    Eigen::Matrix4d texels = Eigen::Matrix4d::Identity();
    const Eigen::Vector3d offset(1.0, 1.0, 0.5);
    for (int a = 0; a < 3; ++a) {
      texels(a, a) = 1.0 / out.size[size_t(a)];
      texels(a, 3) = offset[a] / out.size[size_t(a)];
    }
    out.texture_from_world = texels * cells;
    return out;
  }

  // World direction of grid axis a.
  Eigen::Vector3d axis(int a) const { return to_grid_.row(a).transpose(); }

  // Trilinear between cell centres of a field on this grid; `outside`
  // beyond the grid.
  double at(const std::vector<double>& field, const Eigen::Vector3d& world, double outside = 0) const {
    const Eigen::Vector3d q = (to_grid_ * world - lo_) / h_ - Eigen::Vector3d::Constant(0.5);
    for (int a = 0; a < 3; ++a)
      if (q[a] < -0.5 || q[a] > n_[a] - 0.5) return outside;
    return trilinear(field, n_, q);
  }
  double extinction(const Eigen::Vector3d& world) const { return at(k_, world); }

  // How far from `from` along unit `d` (world) the grid's far face is, at
  // most `length` (from outside the grid too: the march from below it
  // reads zero extinction until it enters); 0 where the line misses it.
  double exit_distance(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double length) const {
    const Eigen::Vector3d p = to_grid_ * from, dg = to_grid_ * d;
    double t_hi = length;
    for (int a = 0; a < 3; ++a) {
      const double lo = lo_[a], hi = lo_[a] + n_[a] * h_;
      if (std::abs(dg[a]) < 1e-12) {
        if (p[a] < lo || p[a] > hi) return 0.0;
        continue;
      }
      t_hi = std::min(t_hi, std::max((lo - p[a]) / dg[a], (hi - p[a]) / dg[a]));
    }
    return std::max(t_hi, 0.0);
  }

  // Optical depth from `from` along unit `d` (world) for up to `length`
  // or to the grid's edge, midpoint rule at one cell.
  double march(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double length) const {
    if (empty()) return 0.0;
    const double t_hi = exit_distance(from, d, length);
    if (!(t_hi > 0)) return 0.0;
    const int steps = std::max(1, int(std::ceil(t_hi / h_)));
    const double ds = t_hi / steps;
    double tau = 0;
    for (int s = 0; s < steps; ++s) tau += extinction(from + (s + 0.5) * ds * d);
    return tau * ds;
  }

 private:
  // Cells out to kReach sigma hold all but 5e-4 of a Gaussian along each axis.
  static constexpr double kReach = 3.5;
  size_t index(int x, int y, int z) const { return (size_t(z) * n_[1] + y) * n_[0] + x; }
  Eigen::Matrix3d to_grid_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d lo_;
  double h_ = 1;
  std::array<int, 3> n_{};
  std::vector<double> k_;
};

}  // namespace

double SunShadow::optical_depth(const Eigen::Vector3d& world) const {
  if (empty()) return 0.0;
  // GL_LINEAR with GL_CLAMP_TO_EDGE: texel centres at (i + 1/2) / size.
  const Eigen::Vector4d t = texture_from_world * world.homogeneous();
  const Eigen::Vector3d q(t[0] * size[0] - 0.5, t[1] * size[1] - 0.5, t[2] * size[2] - 0.5);
  return trilinear(depth, size, q);
}

std::vector<ClusterLight> light_clusters(std::span<const physics::Cluster> clusters,
                                         const Eigen::Vector3d& sun_in, const Eigen::Vector3d& eye,
                                         const LightingGrid& options, SunShadow* shadow) {
  std::vector<ClusterLight> out(clusters.size());
  if (shadow) *shadow = SunShadow{};
  if (options.cells <= 0) return out;
  const Eigen::Vector3d sun = sun_in.normalized();
  // One grid aligned with the sun: the depth towards the sun and along
  // the other five directions of its axes are prefix sums.
  const ExtinctionGrid grid(clusters, options, sun);
  if (grid.empty()) return out;
  if (shadow) *shadow = grid.shadow();
  std::array<std::vector<double>, 6> axis_depth;
  for (int a = 0; a < 3; ++a)
    for (int sign : {-1, 1}) axis_depth[size_t(2 * a + (sign > 0))] = grid.depth_along(a, sign);
  const std::vector<double>& to_sun = axis_depth[5];
  std::array<double, 6> up_component{};
  for (int a = 0; a < 3; ++a)
    for (int sign : {-1, 1}) up_component[size_t(2 * a + (sign > 0))] = sign * grid.axis(a).z();
  // Each cluster on its own: split over the cores, the same result for
  // any split.
  auto light_range = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const physics::Cluster& c = clusters[i];
      // What the viewer sees of a cluster inside a thick cloud is the skin
      // of the cloud towards the eye: the light comes from about where the
      // optical depth to the eye falls to 1. The sun and the sky are taken
      // there, within 2 sigma of the centre (the cluster's own volume). The
      // sunlit top of a dense layer is then bright seen from above and its
      // underside dark seen from below, as one radiance per cluster can show.
      Eigen::Vector3d seen = c.position;
      double eye_depth = 0;
      const Eigen::Vector3d to_eye = eye - c.position;
      const double distance = to_eye.norm();
      if (distance > 1e-9) {
        const Eigen::Vector3d d = to_eye / distance;
        const double reach = std::min(2.0 * c.sigma, distance);
        const double beyond = grid.march(c.position + reach * d, d, distance - reach);
        // From 2 sigma back towards the centre in fifths of the reach, while
        // the depth to the eye stays below 1.
        double walked = reach, depth = beyond;
        const int steps = 5;
        for (int k = 0; k < steps && depth < 1.0; ++k) {
          const double step = reach / steps;
          depth += step * grid.extinction(c.position + (walked - 0.5 * step) * d);
          if (depth < 1.0) walked -= step;
        }
        seen = c.position + walked * d;
        // What hides it: the rest of the cloud between the eye and a sigma
        // in front of its centre (its own particles on that stretch, a
        // share Q(1) - Q(L / sigma) of its line's, are its own light's
        // business: dust.frag takes its opacity on each ray). Continuous in
        // the clusters' positions (the walk above is not), so the colour
        // does not jump between frames.
        const double front = std::min(c.sigma, distance);
        const double own = physics::central_optical_depth(c) * (physics::normal_cdf(-front / c.sigma) -
                                                                physics::normal_cdf(-distance / c.sigma));
        eye_depth = std::max(0.0, grid.march(c.position + front * d, d, distance - front) - own);
      }
      const double tau_sun = grid.at(to_sun, seen);
      // The ground straight under the cluster, and the sun it sees through
      // the cloud: from the grid's prefix sums where it lies in the grid,
      // marched in from below it otherwise. One point stands for all the
      // ground the cluster sees below it (under a small cloud aloft its
      // shadow lies off to the side, and the ground under it is sunlit).
      const double ground_z = options.ground_height ? options.ground_height(c.position.x(), c.position.y())
                                                    : std::numeric_limits<double>::quiet_NaN();
      const bool has_ground = std::isfinite(ground_z);
      const Eigen::Vector3d under(c.position.x(), c.position.y(), has_ground ? std::min(ground_z, seen.z()) : 0.0);
      double tau_sun_ground = 0;
      if (has_ground) {
        tau_sun_ground = grid.at(to_sun, under, -1.0);
        if (tau_sun_ground < 0) tau_sun_ground = grid.march(under, sun, 1e9);
      }
      // The chance that light scattered here meets dust again before it
      // leaves the cloud: one minus the mean escape transmittance over six
      // orthogonal directions (isotropic scattering).
      double escape = 0;
      for (const std::vector<double>& d : axis_depth) escape += std::exp(-grid.at(d, c.position));
      const double p_again = std::clamp(1.0 - escape / 6.0, 0.0, 1.0);
      // The sky: the upper hemisphere, sampled along the axis directions that
      // point up, weighted by their cosine with the zenith.
      std::array<double, 6> tau_axis{};
      for (size_t k = 0; k < 6; ++k) tau_axis[k] = grid.at(axis_depth[k], seen);
      // Down to the ground only: the grid's depth along an axis pointing
      // down, less its depth from where that axis meets the ground (the
      // Gaussians' tails below the ground lie behind it).
      std::array<double, 6> tau_to_ground = tau_axis;
      for (size_t k = 0; has_ground && k < 6; ++k) {
        if (up_component[k] >= 0) continue;
        const Eigen::Vector3d d = (k % 2 ? 1.0 : -1.0) * grid.axis(int(k / 2));
        const Eigen::Vector3d hit = seen + (std::max(seen.z() - under.z(), 0.0) / -d.z()) * d;
        tau_to_ground[k] = std::max(0.0, tau_axis[k] - grid.at(axis_depth[k], hit));
      }
      ClusterLight& l = out[i];
      l.sun = {};
      l.sky = 0;
      l.ground = 0;
      l.ground_sun = float(std::exp(-tau_sun_ground));
      l.extinction = float(grid.extinction(seen));
      l.eye_depth = float(eye_depth);
      for (int o = 0; o < kScatteringOrders; ++o) {
        // Order o needs o more scatterings: (b P)^o.
        const double a = std::pow(kOctaveAttenuation, o), w = std::pow(kOctaveContribution * p_again, o);
        l.sun[size_t(std::min(o, kPhaseSlots - 1))] += float(w * std::exp(-a * tau_sun));
        // The ground's light: the same over the axes that point down.
        double sky = 0, cosines = 0, ground = 0, ground_cosines = 0;
        for (size_t k = 0; k < 6; ++k) {
          const double up = up_component[k];
          if (up > 0) {
            sky += up * std::exp(-a * tau_axis[k]);
            cosines += up;
          } else if (up < 0) {
            ground -= up * std::exp(-a * tau_to_ground[k]);
            ground_cosines -= up;
          }
        }
        l.sky += float(w * sky / cosines);
        if (has_ground && ground_cosines > 0) l.ground += float(w * ground / ground_cosines);
      }
    }
  };
  const size_t n = clusters.size();
  const unsigned threads = n < 2048 ? 1u : std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  const size_t chunk = (n + threads - 1) / threads;
  for (unsigned t = 1; t < threads; ++t)
    pool.emplace_back(light_range, std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
  light_range(0, std::min(n, chunk));
  for (std::thread& t : pool) t.join();
  return out;
}

std::vector<double> grid_optical_depth(std::span<const physics::Cluster> clusters,
                                       std::span<const Eigen::Vector3d> from, const Eigen::Vector3d& direction,
                                       const LightingGrid& options) {
  std::vector<double> out(from.size(), 0.0);
  const ExtinctionGrid grid(clusters, options, direction);
  if (grid.empty()) return out;
  const std::vector<double> depth = grid.depth_along(2, +1);
  for (size_t i = 0; i < from.size(); ++i) out[i] = grid.at(depth, from[i]);
  return out;
}

double exact_optical_depth(std::span<const physics::Cluster> clusters, const Eigen::Vector3d& from,
                           const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.normalized();
  double tau = 0;
  for (const physics::Cluster& c : clusters)
    tau += physics::optical_depth_along_segment(c, from, d, 0.0, std::numeric_limits<double>::infinity());
  return tau;
}

}  // namespace brownout::render
