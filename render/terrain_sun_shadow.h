#pragma once
// The terrain's shadow from the sun (docs/model.md, Rendering: the
// terrain's shadow): over a height field, a point (x, y, z) sees the sun
// above every hill when z lies above the sun's horizon height there,
//   h_s(x, y) = max over t > 0 of  h(p + t s_h) - t tan(e),
// h the terrain's height, s_h the sun's horizontal direction, e its
// elevation: the highest terrain on the way to the sun less the sun ray's
// rise over the distance. One map of h_s (and of the distance t to the
// point that sets it) shades the terrain (a hill's shadow on the land
// behind it), the aircraft and the dust alike: any height, one lookup.
// Baked once per terrain and sun on the CPU; no GL here.
//
// The sun's disc (0.53 degrees across) makes the edge a penumbra: from a
// point at height z the crest, t toward the sun at h_s + t tan e, stands
// at alpha = atan((h_s + t tan e - z) / t) above the horizontal, e - alpha
// below the disc's centre, and the share of the disc seen is that of a
// disc above a straight horizon (the crest is straight across the disc's
// half-degree). Near the point's own height this is a band of about
// t theta / cos^2(e).

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "physics/terrain_raycast.h"

namespace brownout::render {

// The sun's angular diameter, rad (0.533 degrees: the mean of its apparent
// diameter over the year, 0.524-0.542 degrees; Astronomical Almanac).
inline constexpr double kSunAngularDiameter = 0.0093;
// Cells along the terrain's longer side (convergence: tests/render/
// terrain_sun_shadow_test.cpp): 2 m on the 2 km default terrain.
inline constexpr int kTerrainShadowCells = 1024;

// A cell's h_s where no terrain lies toward the sun, and its ground off the
// mesh: far below anything, so that the share of the sun there is whole.
inline constexpr float kNoTerrain = -1e30f;

struct TerrainSunShadow {
  int nx = 0, ny = 0;           // cells; empty: no terrain relief to cast (every point lit)
  Eigen::Vector2d origin{0, 0};  // the first cell's centre, m
  double cell = 1.0;            // m
  double tan_elevation = 0;     // the sun's
  double elevation = 0;         // rad
  // Per cell: h_s (m; kNoTerrain where nothing lies toward the sun) and
  // the distance to the point that sets it (m), x fastest.
  std::vector<float> horizon;   // RG pairs
  std::vector<float> ground;    // the terrain's height at each cell centre (m; kNoTerrain off the mesh)

  bool empty() const { return horizon.empty(); }
  // (x, y, 1) to the map's texture coordinates: texel (i + 0.5) / nx holds
  // cell i's centre, origin + i cell.
  Eigen::Matrix3f texture_from_world() const;
  // The share of the sun's disc a point sees past the terrain, 0..1,
  // bilinear in h_s and t as the GPU samples them (shaders/sun_shadow.glsl,
  // terrain_sun). With `spread` > 0 (m; a cluster's sigma) the point is a
  // normal in height, and the share is over its part above the ground (the
  // part below is never seen, and a Gaussian's tail there is no shadow).
  double visibility(const Eigen::Vector3d& world, double spread = 0.0) const;
  // The share the ground itself sees at (x, y) (1 off the map or its mesh).
  double ground_visibility(double x, double y) const;
  // The share of the sun's disc seen from height z where the map holds
  // h_s = h and the crest's distance t (the GPU's arithmetic).
  double disc_share(double z, double h, double t) const;

 private:
  // The map at (x, y), bilinear as the GPU samples it: h_s, t and the
  // ground, and whether all four cells lie on the mesh; false off the map.
  struct Sample {
    double h = 0, t = 0, ground = 0;
    bool on_ground = true;
  };
  bool sample(double x, double y, Sample& out) const;
};

// The share of a disc above a straight line, its centre d radii above it
// (0 at d <= -1, 1/2 at 0, 1 at d >= 1): (acos(-d) + d sqrt(1 - d^2)) / pi.
double sun_disc_above(double d);

// The map for `terrain` and unit `sun` (toward the sun). Empty with the
// sun at or below the horizon (then the Lambert term and the aircraft's
// own light hold, as without a terrain) or straight overhead, and where
// no hill casts a shadow on anything above the ground (flat ground; the
// default dunes under a sun higher than their lee faces).
TerrainSunShadow bake_terrain_sun_shadow(const physics::TerrainRaycast& terrain, const Eigen::Vector3d& sun,
                                         int cells = kTerrainShadowCells);

}  // namespace brownout::render
