#pragma once
// Rocks and scrub scattered on the terrain around the landing point, for
// the eye only (the physics' ground is the terrain mesh alone): the small
// objects a pilot judges drift and height by near the ground, and loses in
// brownout. Seeded, so a scene draws the same objects every run.

#include <cstdint>
#include <functional>
#include <optional>

#include <Eigen/Dense>

#include "render/triangle_mesh.h"

namespace brownout::render {

// The most objects a scene may scatter (per_hectare x the ring's area):
// 100,000 is about 770,000 triangles (8 a rock, 7 a shrub), some 90 MB of
// vertices.
inline constexpr double kMaxGroundObjects = 100000;

struct GroundObjectOptions {
  bool enabled = true;
  std::uint64_t seed = 1;
  double per_hectare = 200;   // objects per 10,000 m^2 (one per 50 m^2)
  double radius_m = 150;      // scattered out to this from the centre
  double clear_radius_m = 15; // none nearer the centre (the landing pad)
};

// The objects' triangles in the world frame (z up), around `centre`, each
// standing on `height_at(x, y)` (none: off the terrain, no object there).
// Rocks (7 in 10): irregular, flattened octahedra 0.2-0.9 m across, a
// fifth sunk into the ground, grey-brown; scrub: low dark-olive cones
// 0.4-1.4 m across.
TriangleMesh scatter_ground_objects(const GroundObjectOptions& options, const Eigen::Vector2d& centre,
                                    const std::function<std::optional<double>(double, double)>& height_at);

// `terrain` with `objects` appended (vertices, colours, triangles; the
// objects' triangles take no material).
TriangleMesh with_objects(const TriangleMesh& terrain, const TriangleMesh& objects);

}  // namespace brownout::render
