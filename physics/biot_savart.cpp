#include "physics/biot_savart.h"

#include <cmath>
#include <numbers>

namespace brownout::physics {

void SegmentSet::clear() {
  for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &strength, &core}) v->clear();
}

void SegmentSet::add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                     double core_radius) {
  ax.push_back(float(a.x()));
  ay.push_back(float(a.y()));
  az.push_back(float(a.z()));
  bx.push_back(float(b.x()));
  by.push_back(float(b.y()));
  bz.push_back(float(b.z()));
  strength.push_back(float(gamma / (4.0 * std::numbers::pi)));
  const double l2 = (b - a).squaredNorm();
  const double rc2 = core_radius * core_radius;
  core.push_back(float(rc2 * rc2 * l2 * l2));
}

namespace {

// Velocity at (x, y, z) of the segment A -> B of strength Gamma/(4 pi),
// added to v. With r1 = P - A, r2 = P - B, r0 = B - A and c = r1 x r2
// (|c| = h |r0|, h the distance from the segment's line):
//   v = Gamma/(4 pi) c [r0 . (r1/|r1| - r2/|r2|)] / sqrt(|r0|^4 r_c^4 + |c|^4),
// which is Biot-Savart times the Vatistas n = 2 factor h^2/sqrt(r_c^4 + h^4),
// finite everywhere (on the segment, c = 0). `core` is r_c^4 |r0|^4.
[[gnu::always_inline]] inline void add_segment(float x, float y, float z, float ax, float ay,
                                               float az, float bx, float by, float bz,
                                               float strength, float core, float& vx, float& vy,
                                               float& vz) {
  const float r1x = x - ax, r1y = y - ay, r1z = z - az;
  const float r2x = x - bx, r2y = y - by, r2z = z - bz;
  const float cx = r1y * r2z - r1z * r2y;
  const float cy = r1z * r2x - r1x * r2z;
  const float cz = r1x * r2y - r1y * r2x;
  const float c2 = cx * cx + cy * cy + cz * cz;
  // The tiny term keeps 0/0 out when P sits on an end point (then c = 0).
  const float n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z + 1e-20f);
  const float n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z + 1e-20f);
  // r0 . (r1/|r1| - r2/|r2|) = g / (|r1| |r2|): one division per segment
  // instead of three (division and square root dominate the kernel).
  const float r0x = bx - ax, r0y = by - ay, r0z = bz - az;
  const float g = (r0x * r1x + r0y * r1y + r0z * r1z) * n2 - (r0x * r2x + r0y * r2y + r0z * r2z) * n1;
  const float k = strength * g / (n1 * n2 * std::sqrt(core + c2 * c2) + 1e-30f);
  vx += k * cx;
  vy += k * cy;
  vz += k * cz;
}

// Segments are summed in kLanes fixed lanes (segment i into lane i mod
// kLanes, each lane in index order), and the lanes then in lane order: the
// same operations in the same order whatever the vector width, so every
// instruction set (and an unvectorised build) gives bit-identical
// velocities, and the wake, the dust and physics-driven goldens do not
// depend on the CPU. 16 lanes fill one AVX-512 register.
constexpr size_t kLanes = 16;

[[gnu::always_inline]] inline void add_pair(float x, float y, float z, const float* ax, const float* ay,
                                            const float* az, const float* bx, const float* by,
                                            const float* bz, const float* strength, const float* core,
                                            size_t i, bool with_images, float& vx, float& vy, float& vz) {
  // Segment and image (mirrored through z = 0, circulation reversed) in
  // one iteration: on z = 0 their normal components are equal and opposite
  // to the bit and cancel before they reach the sum.
  float sx = 0.0f, sy = 0.0f, sz = 0.0f;
  add_segment(x, y, z, ax[i], ay[i], az[i], bx[i], by[i], bz[i], strength[i], core[i], sx, sy, sz);
  if (with_images)
    add_segment(x, y, z, ax[i], ay[i], -az[i], bx[i], by[i], -bz[i], -strength[i], core[i], sx, sy, sz);
  vx += sx;
  vy += sy;
  vz += sz;
}

// The lanes summed in lane order, added to the point's velocity.
[[gnu::always_inline]] inline void add_lanes(const float* lx, const float* ly, const float* lz, float& ux,
                                             float& uy, float& uz) {
  float vx = 0.0f, vy = 0.0f, vz = 0.0f;
  for (size_t l = 0; l < kLanes; ++l) {
    vx += lx[l];
    vy += ly[l];
    vz += lz[l];
  }
  ux += vx;
  uy += vy;
  uz += vz;
}

template <bool kImages>
[[gnu::always_inline]] inline void kernel_body(
    const float* __restrict ax, const float* __restrict ay, const float* __restrict az,
    const float* __restrict bx, const float* __restrict by, const float* __restrict bz,
    const float* __restrict strength, const float* __restrict core, size_t n_segments,
    const float* __restrict px, const float* __restrict py, const float* __restrict pz, size_t first,
    size_t last, float* __restrict ux, float* __restrict uy, float* __restrict uz) {
  const size_t full = n_segments - n_segments % kLanes;
  for (size_t p = first; p < last; ++p) {
    const float x = px[p], y = py[p], z = pz[p];
    float lx[kLanes] = {}, ly[kLanes] = {}, lz[kLanes] = {};
    for (size_t i0 = 0; i0 < full; i0 += kLanes) {
#pragma omp simd
      for (size_t l = 0; l < kLanes; ++l)
        add_pair(x, y, z, ax, ay, az, bx, by, bz, strength, core, i0 + l, kImages, lx[l], ly[l], lz[l]);
    }
    for (size_t l = 0; full + l < n_segments; ++l)
      add_pair(x, y, z, ax, ay, az, bx, by, bz, strength, core, full + l, kImages, lx[l], ly[l], lz[l]);
    add_lanes(lx, ly, lz, ux[p], uy[p], uz[p]);
  }
}

// One kernel, compiled for three instruction sets; the loader picks the
// best the CPU has (GCC function multi-versioning).
__attribute__((target_clones("avx512f", "avx2", "default"))) void kernel(
    const float* __restrict ax, const float* __restrict ay, const float* __restrict az,
    const float* __restrict bx, const float* __restrict by, const float* __restrict bz,
    const float* __restrict strength, const float* __restrict core, size_t n_segments,
    bool with_images, const float* __restrict px, const float* __restrict py,
    const float* __restrict pz, size_t first, size_t last, float* __restrict ux,
    float* __restrict uy, float* __restrict uz) {
  if (with_images)
    kernel_body<true>(ax, ay, az, bx, by, bz, strength, core, n_segments, px, py, pz, first, last, ux, uy, uz);
  else
    kernel_body<false>(ax, ay, az, bx, by, bz, strength, core, n_segments, px, py, pz, first, last, ux, uy, uz);
}

// The same sum without multi-versioning or vectorisation hints: what the
// lane order promises every instruction set gives (tests compare the two
// bit for bit).
[[gnu::noinline]] void kernel_scalar(
    const float* ax, const float* ay, const float* az, const float* bx, const float* by, const float* bz,
    const float* strength, const float* core, size_t n_segments, bool with_images, const float* px,
    const float* py, const float* pz, size_t first, size_t last, float* ux, float* uy, float* uz) {
  const size_t full = n_segments - n_segments % kLanes;
  for (size_t p = first; p < last; ++p) {
    float lx[kLanes] = {}, ly[kLanes] = {}, lz[kLanes] = {};
    for (size_t i = 0; i < n_segments; ++i) {
      const size_t l = i < full ? i % kLanes : i - full;
      add_pair(px[p], py[p], pz[p], ax, ay, az, bx, by, bz, strength, core, i, with_images, lx[l], ly[l], lz[l]);
    }
    add_lanes(lx, ly, lz, ux[p], uy[p], uz[p]);
  }
}

}  // namespace

void add_induced_velocity(const SegmentSet& s, bool with_images, const PointSet& points,
                          size_t first, size_t last, PointSet& u) {
  kernel(s.ax.data(), s.ay.data(), s.az.data(), s.bx.data(), s.by.data(), s.bz.data(),
         s.strength.data(), s.core.data(), s.size(), with_images, points.x.data(), points.y.data(),
         points.z.data(), first, last, u.x.data(), u.y.data(), u.z.data());
}

void add_induced_velocity_scalar(const SegmentSet& s, bool with_images, const PointSet& points,
                                 size_t first, size_t last, PointSet& u) {
  kernel_scalar(s.ax.data(), s.ay.data(), s.az.data(), s.bx.data(), s.by.data(), s.bz.data(),
                s.strength.data(), s.core.data(), s.size(), with_images, points.x.data(), points.y.data(),
                points.z.data(), first, last, u.x.data(), u.y.data(), u.z.data());
}

Eigen::Vector3d segment_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                                 double core_radius, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r1 = p - a, r2 = p - b, r0 = b - a;
  const Eigen::Vector3d c = r1.cross(r2);
  const double n1 = r1.norm(), n2 = r2.norm();
  if (n1 == 0.0 || n2 == 0.0) return Eigen::Vector3d::Zero();
  const double f = r0.dot(r1 / n1 - r2 / n2);
  const double l2 = r0.squaredNorm(), c2 = c.squaredNorm();
  const double rc2 = core_radius * core_radius;
  const double denom = std::sqrt(rc2 * rc2 * l2 * l2 + c2 * c2);
  if (denom == 0.0) return Eigen::Vector3d::Zero();
  return gamma / (4.0 * std::numbers::pi) * f / denom * c;
}

const char* induced_velocity_isa() {
  // The same order of preference as the target_clones resolver.
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "avx512f";
  if (__builtin_cpu_supports("avx2")) return "avx2";
  return "default (SSE2)";
}

}  // namespace brownout::physics
