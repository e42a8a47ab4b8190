#pragma once
// Height above terrain by ray cast against the terrain's triangles (the
// image generator's HAT query): a ray from a point straight down, the first
// triangle it meets. Triangles are binned on a uniform grid in x, y so a
// query looks at a handful of them.
//
// Physics never sees a mesh file: the caller hands over positions and
// triangle indices (render::TriangleMesh has both).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Dense>

namespace brownout::physics {

class TerrainRaycast {
 public:
  TerrainRaycast(std::span<const Eigen::Vector3f> positions, std::span<const std::uint32_t> indices);

  // Height z of the highest surface at or below `from` straight under it;
  // none where the ray misses every triangle (off the mesh, or the point is
  // below the surface).
  std::optional<double> height_below(const Eigen::Vector3d& from) const;
  // Height z of the highest surface at (x, y); none off the mesh.
  std::optional<double> height_at(double x, double y) const;
  // The triangle (its number in the index list, 0-based) whose surface is
  // highest at (x, y); none off the mesh. Where two triangles share the
  // edge the point lies on, one of them.
  std::optional<size_t> triangle_at(double x, double y) const;
  size_t triangle_count() const { return tri_.size() / 3; }
  // x, y extent of the mesh.
  Eigen::Vector2d min_xy() const { return lo_; }
  Eigen::Vector2d max_xy() const { return hi_; }

 private:
  struct Hit {
    double z;
    size_t triangle;
  };
  std::optional<Hit> cast(double x, double y, double top) const;

  std::vector<Eigen::Vector3d> tri_;      // 3 vertices per triangle
  Eigen::Vector2d lo_, hi_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;      // per cell, into items_ (nx*ny + 1)
  std::vector<std::uint32_t> items_;      // triangle numbers
};

}  // namespace brownout::physics
