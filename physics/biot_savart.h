#pragma once
// Induced velocity of straight vortex segments (Biot-Savart) with a
// desingularised Vatistas n = 2 core, and of their images in a ground plane.
//
// The hot kernel works on float SoA arrays so that it vectorises (AVX-512,
// AVX2 or SSE2, picked at run time): the dust needs the velocity at tens of
// thousands of points, the wake at every marker twice per step.

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace brownout::physics {

// Straight segments A -> B with circulation Gamma and core radius r_c.
// Coordinates are relative to the ground plane (z = 0 on the ground): the
// image of a segment is then mirrored exactly (z -> -z) in floating point,
// so the ground-normal velocity of a segment and its image cancels to the
// last bit on the ground.
struct SegmentSet {
  std::vector<float> ax, ay, az, bx, by, bz;
  std::vector<float> strength;  // Gamma / (4 pi), m^2/s
  std::vector<float> core;      // r_c^4 |B - A|^4, m^8 (precomputed for the kernel)

  size_t size() const { return ax.size(); }
  void clear();
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma, double core_radius);
};

// Points in the same ground-relative frame, SoA.
struct PointSet {
  std::vector<float> x, y, z;
  size_t size() const { return x.size(); }
  void resize(size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
  }
};

// Adds to u the velocity induced at points [first, last) by every segment
// and, if `with_images`, by its mirror image through z = 0 with opposite
// circulation (the ground's normal velocity then vanishes on z = 0).
// Evaluations: (last - first) * segments.size() * (with_images ? 2 : 1).
void add_induced_velocity(const SegmentSet& segments, bool with_images, const PointSet& points,
                          size_t first, size_t last, PointSet& u);

// The same sum, unvectorised and without multi-versioning: bit-identical to
// add_induced_velocity on every CPU (the kernel's fixed lane order), which
// the tests check.
void add_induced_velocity_scalar(const SegmentSet& segments, bool with_images, const PointSet& points,
                                 size_t first, size_t last, PointSet& u);

// The same for one segment in double precision: the reference the tests
// hold the kernel to. Vatistas n = 2: v = v_potential h^2 / sqrt(r_c^4 + h^4),
// h the distance from the segment's line.
Eigen::Vector3d segment_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                                 double core_radius, const Eigen::Vector3d& p);

// Name of the instruction set the kernel runs with here ("avx512f", "avx2"
// or "default"), for benchmark reports.
const char* induced_velocity_isa();

}  // namespace brownout::physics
