#include "render/ground_objects.h"

#include <cmath>
#include <numbers>

#include "common/splitmix64.h"

namespace brownout::render {
namespace {

// The scene's seed through SplitMix64: the same objects on every platform.
struct Random {
  SplitMix64 generator;
  std::uint64_t next() { return generator.next(); }
  double uniform() { return generator.uniform(); }  // [0, 1)
  double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

// A flat triangle whose normal points away from `inside`.
void add_triangle(TriangleMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& inside, const Eigen::Vector3f& color) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.dot((a + b + c) / 3.0 - inside) < 0) n = -n;
  const std::uint32_t first = std::uint32_t(m.positions.size());
  for (const Eigen::Vector3d* p : {&a, &b, &c}) {
    m.positions.push_back(p->cast<float>());
    m.normals.push_back(n.normalized().cast<float>());
    m.colors.push_back(color);
  }
  m.indices.insert(m.indices.end(), {first, first + 1, first + 2});
}

// An octahedron about `base` (its bottom a fifth of its height below the
// ground), each of the six corners pushed in or out by up to 25%.
void add_rock(TriangleMesh& m, Random& r, const Eigen::Vector3d& base, double size, const Eigen::Vector3f& color) {
  const double half = 0.5 * size, height = r.between(0.45, 0.7) * size, yaw = r.between(0, 2 * std::numbers::pi);
  const Eigen::Vector3d centre = base + Eigen::Vector3d(0, 0, 0.5 * height - 0.2 * height);
  Eigen::Vector3d ring[4];
  for (int k = 0; k < 4; ++k) {
    const double a = yaw + k * 0.5 * std::numbers::pi, s = half * r.between(0.75, 1.25);
    ring[k] = centre + Eigen::Vector3d(s * std::cos(a), s * std::sin(a), r.between(-0.1, 0.1) * height);
  }
  const Eigen::Vector3d top = centre + Eigen::Vector3d(0, 0, 0.5 * height * r.between(0.8, 1.2));
  const Eigen::Vector3d bottom = centre - Eigen::Vector3d(0, 0, 0.5 * height);
  for (int k = 0; k < 4; ++k) {
    add_triangle(m, ring[k], ring[(k + 1) % 4], top, centre, color);
    add_triangle(m, ring[(k + 1) % 4], ring[k], bottom, centre, color);
  }
}

// A low cone of seven sides about `base`.
void add_scrub(TriangleMesh& m, Random& r, const Eigen::Vector3d& base, double size, const Eigen::Vector3f& color) {
  const double half = 0.5 * size, height = r.between(0.35, 0.6) * size, yaw = r.between(0, 2 * std::numbers::pi);
  const Eigen::Vector3d top = base + Eigen::Vector3d(0, 0, height);
  constexpr int kSides = 7;
  for (int k = 0; k < kSides; ++k) {
    const double a0 = yaw + 2 * std::numbers::pi * k / kSides, a1 = yaw + 2 * std::numbers::pi * (k + 1) / kSides;
    const Eigen::Vector3d p0 = base + half * Eigen::Vector3d(std::cos(a0), std::sin(a0), -0.1);
    const Eigen::Vector3d p1 = base + half * Eigen::Vector3d(std::cos(a1), std::sin(a1), -0.1);
    add_triangle(m, p0, p1, top, base, color);
  }
}

}  // namespace

TriangleMesh scatter_ground_objects(const GroundObjectOptions& o, const Eigen::Vector2d& centre,
                                    const std::function<std::optional<double>(double, double)>& height_at) {
  TriangleMesh m;
  if (!o.enabled || !(o.radius_m > o.clear_radius_m)) return m;
  Random r{SplitMix64{o.seed}};
  const double area = std::numbers::pi * (o.radius_m * o.radius_m - o.clear_radius_m * o.clear_radius_m);
  const long count = std::lround(o.per_hectare * area / 1e4);
  for (long i = 0; i < count; ++i) {
    // Uniform over the annulus: r^2 uniform between its radii.
    const double rho = std::sqrt(r.between(o.clear_radius_m * o.clear_radius_m, o.radius_m * o.radius_m));
    const double theta = r.between(0, 2 * std::numbers::pi);
    const bool rock = r.uniform() < 0.7;
    // Log-uniform sizes: many small stones, few big ones.
    const double size = rock ? 0.2 * std::pow(4.5, r.uniform()) : 0.4 * std::pow(3.5, r.uniform());
    const double shade = r.between(0.85, 1.15);
    const double x = centre.x() + rho * std::cos(theta), y = centre.y() + rho * std::sin(theta);
    const std::optional<double> z = height_at(x, y);
    if (!z) continue;
    const Eigen::Vector3d base(x, y, *z);
    if (rock)
      add_rock(m, r, base, size, Eigen::Vector3f(0.30f, 0.27f, 0.23f) * float(shade));
    else
      add_scrub(m, r, base, size, Eigen::Vector3f(0.10f, 0.12f, 0.06f) * float(shade));
  }
  return m;
}

TriangleMesh with_objects(const TriangleMesh& terrain, const TriangleMesh& objects) {
  TriangleMesh m = terrain;
  const std::uint32_t first = std::uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), objects.positions.begin(), objects.positions.end());
  m.normals.insert(m.normals.end(), objects.normals.begin(), objects.normals.end());
  m.colors.insert(m.colors.end(), objects.colors.begin(), objects.colors.end());
  for (std::uint32_t i : objects.indices) m.indices.push_back(first + i);
  if (!m.triangle_material.empty()) m.triangle_material.resize(m.triangle_count(), -1);
  return m;
}

}  // namespace brownout::render
