#include "render/terrain_sun_shadow.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brownout::render {
namespace {

constexpr float kNothing = kNoTerrain;

// The four cell centres about (fx, fy), in cells from the first centre,
// and their bilinear weights, as GL_LINEAR takes them with clamped edges
// (the caller has put the point within half a cell of the map).
struct Corners {
  size_t cell[4];
  double weight[4];
};
Corners corners_at(double fx, double fy, int nx, int ny) {
  const int x0 = std::clamp(int(std::floor(fx)), 0, std::max(nx - 2, 0));
  const int y0 = std::clamp(int(std::floor(fy)), 0, std::max(ny - 2, 0));
  const int x1 = std::min(x0 + 1, nx - 1), y1 = std::min(y0 + 1, ny - 1);
  const double ax = std::clamp(fx - x0, 0.0, 1.0), ay = std::clamp(fy - y0, 0.0, 1.0);
  auto at = [&](int x, int y) { return size_t(y) * size_t(nx) + size_t(x); };
  return {{at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1)},
          {(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay}};
}

}  // namespace

Eigen::Matrix3f TerrainSunShadow::texture_from_world() const {
  Eigen::Matrix3f m;
  m << float(1.0 / (cell * nx)), 0.0f, float((0.5 - origin.x() / cell) / nx), 0.0f, float(1.0 / (cell * ny)),
      float((0.5 - origin.y() / cell) / ny), 0.0f, 0.0f, 1.0f;
  return m;
}

double sun_disc_above(double d) {
  d = std::clamp(d, -1.0, 1.0);
  return (std::acos(-d) + d * std::sqrt(1.0 - d * d)) / std::numbers::pi;
}

double TerrainSunShadow::disc_share(double z, double h, double t) const {
  // The crest, t toward the sun at h + t tan e, stands at angle alpha above
  // the point's horizontal: the disc's centre is e - alpha above it.
  const double crest = h + t * tan_elevation;
  const double alpha = std::atan2(crest - z, std::max(t, 1e-3));
  return sun_disc_above((elevation - alpha) / (0.5 * kSunAngularDiameter));
}

bool TerrainSunShadow::sample(double x, double y, Sample& out) const {
  if (empty()) return false;
  // Texel centres at integer + 0.5 of the texture, as GL_LINEAR reads them.
  const double fx = (x - origin.x()) / cell, fy = (y - origin.y()) / cell;
  if (!(fx >= -0.5 && fy >= -0.5 && fx <= nx - 0.5 && fy <= ny - 0.5)) return false;
  const Corners k = corners_at(fx, fy, nx, ny);
  out = Sample{};
  for (int i = 0; i < 4; ++i) {
    out.h += k.weight[i] * horizon[2 * k.cell[i]];
    out.t += k.weight[i] * horizon[2 * k.cell[i] + 1];
    out.on_ground = out.on_ground && ground[k.cell[i]] != kNothing;
    out.ground += k.weight[i] * ground[k.cell[i]];
  }
  return true;
}

double TerrainSunShadow::ground_visibility(double x, double y) const {
  Sample m;
  if (!sample(x, y, m) || !m.on_ground) return 1.0;  // off the map or the mesh: nothing casts
  return disc_share(m.ground, m.h, m.t);
}

double TerrainSunShadow::visibility(const Eigen::Vector3d& world, double spread) const {
  Sample m;
  if (!sample(world.x(), world.y(), m)) return 1.0;  // off the map: nothing casts
  const double h = m.h, t = m.t, g = m.ground;
  const bool on_ground = m.on_ground;
  if (spread <= 0.0) return disc_share(world.z(), h, t);
  // A cluster: its particles' heights a normal N(z, spread^2) cut off at
  // the ground (the part below is never seen, and a Gaussian's tail there
  // is no shadow), the share of the disc averaged over them. The share is
  // 1 above z1 (the crest below the disc's lower edge), 0 below z0 (above
  // its upper edge; none when that edge is past the zenith); between, it
  // is smooth and taken at 32 midpoints.
  const double zc = world.z(), inv = 1.0 / spread;
  const double floor_z = on_ground ? std::max(g, zc - 8.0 * spread) : zc - 8.0 * spread;
  auto upper_mass = [&](double z) { return 0.5 * std::erfc((z - zc) * inv / std::sqrt(2.0)); };
  const double seen = upper_mass(floor_z);
  if (!(seen > 1e-12)) return disc_share(floor_z, h, t);  // all of it below the ground: its top's light
  const double r = 0.5 * kSunAngularDiameter, crest = h + t * tan_elevation;
  const double z1 = crest - t * std::tan(elevation - r);
  const double z0 = elevation + r < 0.5 * std::numbers::pi ? crest - t * std::tan(elevation + r) : floor_z;
  const double a = std::clamp(z0, floor_z, zc + 8.0 * spread), b = std::clamp(z1, floor_z, zc + 8.0 * spread);
  double lit = upper_mass(b);
  if (b > a) {
    constexpr int kNodes = 32;
    const double dz = (b - a) / kNodes;
    for (int k = 0; k < kNodes; ++k) {
      const double z = a + (k + 0.5) * dz, u = (z - zc) * inv;
      lit += std::exp(-0.5 * u * u) * inv / std::sqrt(2.0 * std::numbers::pi) * disc_share(z, h, t) * dz;
    }
  }
  return std::clamp(lit / seen, 0.0, 1.0);
}

TerrainSunShadow bake_terrain_sun_shadow(const physics::TerrainRaycast& terrain, const Eigen::Vector3d& sun,
                                         int cells) {
  TerrainSunShadow m;
  const Eigen::Vector3d s = sun.normalized();
  const double horizontal = s.head<2>().norm();
  // At or below the horizon, or overhead (no shadow longer than nothing).
  if (!(s.z() > 0.0) || !(horizontal > 1e-9) || cells < 2) return m;
  const Eigen::Vector2d lo = terrain.min_xy(), hi = terrain.max_xy();
  const Eigen::Vector2d extent = hi - lo;
  m.cell = std::max(extent.maxCoeff() / double(cells - 1), 1e-3);
  // (The longer side's count is `cells` exactly: a rounding down would
  // leave its last half cell off the map.)
  m.nx = std::max(2, int(std::floor(extent.x() / m.cell + 1e-6)) + 1);
  m.ny = std::max(2, int(std::floor(extent.y() / m.cell + 1e-6)) + 1);
  m.origin = lo;
  m.tan_elevation = s.z() / horizontal;
  m.elevation = std::atan2(s.z(), horizontal);
  const Eigen::Vector2d toward = s.head<2>() / horizontal;

  // The terrain's height at every cell centre (the highest surface there).
  const size_t n = size_t(m.nx) * size_t(m.ny);
  std::vector<float> height(n, kNothing);
  float top = kNothing;
  for (int y = 0; y < m.ny; ++y)
    for (int x = 0; x < m.nx; ++x) {
      const std::optional<double> h = terrain.height_at(lo.x() + x * m.cell, lo.y() + y * m.cell);
      if (!h) continue;
      height[size_t(y) * size_t(m.nx) + size_t(x)] = float(*h);
      top = std::max(top, float(*h));
    }
  // Bilinear between cell centres; off the mesh (any corner) nothing.
  auto height_near = [&](double px, double py) -> double {
    const double fx = (px - lo.x()) / m.cell, fy = (py - lo.y()) / m.cell;
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= m.nx - 1 && fy <= m.ny - 1)) return kNothing;
    const Corners k = corners_at(fx, fy, m.nx, m.ny);
    double h = 0;
    for (int i = 0; i < 4; ++i) {
      if (height[k.cell[i]] == kNothing) return kNothing;
      h += k.weight[i] * height[k.cell[i]];
    }
    return h;
  };

  // March from each cell centre toward the sun in half-cell steps (a crest
  // is sampled within a quarter cell), until even the terrain's top would
  // lie below the best found.
  const double step = 0.5 * m.cell;
  m.horizon.assign(2 * n, 0.0f);
  for (int y = 0; y < m.ny; ++y)
    for (int x = 0; x < m.nx; ++x) {
      const double px = lo.x() + x * m.cell, py = lo.y() + y * m.cell;
      double best = kNothing, best_t = 0.0;
      for (double t = step;; t += step) {
        const double rise = t * m.tan_elevation;
        if (!(top - rise > best)) break;
        const double qx = px + t * toward.x(), qy = py + t * toward.y();
        if (!(qx >= lo.x() && qy >= lo.y() && qx <= hi.x() && qy <= hi.y())) break;
        const double h = height_near(qx, qy);
        if (h == kNothing) continue;
        if (h - rise > best) {
          best = h - rise;
          best_t = t;
        }
      }
      const size_t k = 2 * (size_t(y) * size_t(m.nx) + size_t(x));
      m.horizon[k] = float(best);
      m.horizon[k + 1] = float(best_t);
    }
  // Nothing drawn lies below the ground, so where even the penumbra's top
  // lies below the ground at every cell nothing is shaded: no map (and no
  // lookup for the shaders). A cell's line is below its ground when the
  // terrain there faces the sun; above it, or past it toward the sun, it
  // casts.
  bool casts = false;
  for (size_t c = 0; c < n && !casts; ++c)
    casts = height[c] != kNothing && m.horizon[2 * c] != kNothing &&
            m.disc_share(height[c], m.horizon[2 * c], m.horizon[2 * c + 1]) < 1.0;
  if (!casts) return TerrainSunShadow{};
  m.ground = std::move(height);
  return m;
}

}  // namespace brownout::render
