#include "tools/scene/drawn_terrain.h"

#include "physics/terrain_raycast.h"
#include "render/ground_objects.h"

namespace brownout::tools {

std::shared_ptr<const render::TriangleMesh> drawn_terrain(const Scene& scene) {
  if (!scene.terrain) return nullptr;
  const TerrainSpec& t = *scene.terrain;
  if (!t.objects.enabled || t.loaded->positions.empty()) return t.loaded;
  // Each object on the surface under it: the flow's ray caster when the
  // scene has one (the same mesh), else one of our own.
  std::unique_ptr<const physics::TerrainRaycast> own;
  const physics::TerrainRaycast* ground = scene.flow ? scene.flow->terrain.get() : nullptr;
  if (!ground) {
    own = std::make_unique<const physics::TerrainRaycast>(t.loaded->positions, t.loaded->indices);
    ground = own.get();
  }
  // About the landing point, else the terrain's middle.
  const Eigen::Vector2d centre = scene.dust ? Eigen::Vector2d(scene.dust->landing_point.head<2>())
                                            : Eigen::Vector2d(0.5 * (ground->min_xy() + ground->max_xy()));
  const render::TriangleMesh objects = render::scatter_ground_objects(
      t.objects, centre, [ground](double x, double y) { return ground->height_at(x, y); });
  if (objects.positions.empty()) return t.loaded;
  return std::make_shared<const render::TriangleMesh>(render::with_objects(*t.loaded, objects));
}

std::shared_ptr<const physics::TerrainRaycast> shadow_relief(const Scene& scene) {
  if (scene.flow && scene.flow->terrain) return scene.flow->terrain;
  if (!scene.terrain || !scene.terrain->loaded) return nullptr;
  return std::make_shared<physics::TerrainRaycast>(scene.terrain->loaded->positions, scene.terrain->loaded->indices);
}

}  // namespace brownout::tools
