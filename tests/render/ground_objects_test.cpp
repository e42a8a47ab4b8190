// Rocks and scrub scattered on the terrain (render/ground_objects.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/ground_objects.h"

namespace brownout::render {
namespace {

// A tilted plane: z = 2 + 0.05 x, everywhere.
std::optional<double> slope(double x, double) { return 2.0 + 0.05 * x; }

TEST(GroundObjects, TheSameSeedPlacesTheSameObjectsEachStandingOnTheGround) {
  GroundObjectOptions o;
  const Eigen::Vector2d centre(10, -20);
  const TriangleMesh a = scatter_ground_objects(o, centre, slope);
  const TriangleMesh b = scatter_ground_objects(o, centre, slope);
  ASSERT_FALSE(a.positions.empty());
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.colors, b.colors);
  o.seed = 2;
  EXPECT_NE(scatter_ground_objects(o, centre, slope).positions, a.positions);
  o.seed = 1;

  // As many as the density asks for over the annulus: rocks have 8
  // triangles, scrub 7, so the triangle count lies between 7 and 8 a piece.
  const double expected = o.per_hectare * std::numbers::pi *
                          (o.radius_m * o.radius_m - o.clear_radius_m * o.clear_radius_m) / 1e4;
  const double triangles = double(a.triangle_count());
  EXPECT_GE(triangles, 7.0 * std::round(expected));
  EXPECT_LE(triangles, 8.0 * std::round(expected));

  // Within the annulus (give or take an object's size), off the pad, each
  // object reaching from at or below the ground to above it.
  size_t first = 0;
  while (first < a.indices.size()) {
    const size_t n = 3 * ((a.colors[a.indices[first]].x() > 0.2f) ? 8 : 7);  // rock or scrub (by colour)
    double lowest = 1e30, highest = -1e30;
    for (size_t k = first; k < first + n; ++k) {
      const Eigen::Vector3d p = a.positions[a.indices[k]].cast<double>();
      const double rho = (p.head<2>() - centre).norm();
      EXPECT_GT(rho, o.clear_radius_m - 1.0);
      EXPECT_LT(rho, o.radius_m + 1.0);
      const double above = p.z() - *slope(p.x(), p.y());
      lowest = std::min(lowest, above);
      highest = std::max(highest, above);
    }
    EXPECT_LE(lowest, 0.0);
    EXPECT_GT(highest, 0.05);
    EXPECT_LT(highest, 1.2);
    // Every face points out of its object (lit from outside).
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (size_t k = first; k < first + n; ++k) middle += a.positions[a.indices[k]].cast<double>() / double(n);
    for (size_t k = first; k < first + n; k += 3) {
      Eigen::Vector3d face = Eigen::Vector3d::Zero();
      for (size_t j = k; j < k + 3; ++j) face += a.positions[a.indices[j]].cast<double>() / 3.0;
      EXPECT_GT(a.normals[a.indices[k]].cast<double>().dot(face - middle), 0.0);
    }
    first += n;
  }

  // Off the terrain: no object there; switched off: none at all.
  EXPECT_TRUE(scatter_ground_objects(o, centre, [](double, double) { return std::optional<double>(); }).positions.empty());
  o.enabled = false;
  EXPECT_TRUE(scatter_ground_objects(o, centre, slope).positions.empty());
}

TEST(GroundObjects, AppendedToTheTerrainTheyKeepItsTrianglesFirst) {
  TriangleMesh terrain;
  terrain.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  terrain.normals.assign(3, Eigen::Vector3f::UnitZ());
  terrain.colors.assign(3, Eigen::Vector3f::Ones());
  terrain.indices = {0, 1, 2};
  terrain.material_names = {"ground"};
  terrain.triangle_material = {0};
  const TriangleMesh objects = scatter_ground_objects(GroundObjectOptions{}, Eigen::Vector2d::Zero(), slope);
  const TriangleMesh both = with_objects(terrain, objects);
  ASSERT_EQ(both.triangle_count(), 1 + objects.triangle_count());
  EXPECT_EQ(both.triangle_material.size(), both.triangle_count());
  EXPECT_EQ(both.triangle_material[0], 0);
  EXPECT_EQ(both.triangle_material.back(), -1);
  EXPECT_EQ(both.positions[both.indices[3]], objects.positions[objects.indices[0]]);
}

}  // namespace
}  // namespace brownout::render
