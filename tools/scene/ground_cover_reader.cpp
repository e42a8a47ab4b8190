// The scene's ground cover and the dust simulation's options (docs/scene-format.md).
#include <algorithm>

#include "tools/scene/ground_cover_file.h"
#include "tools/scene/section_readers.h"
#include "tools/scene/value_limits.h"

namespace brownout::tools::scene_reader {

void read_ground_cover(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("ground_cover")) return;
  if (!scene.flow) root.fail("ground_cover", "needs an aircraft section");
  YamlMap g = root.map("ground_cover");
  DustScene dust;
  std::shared_ptr<const render::TriangleMesh> painted;
  dust.covers = read_cover_map(g, scene.terrain ? scene.terrain->mesh : std::filesystem::path(),
                               scene.terrain ? scene.terrain->loaded.get() : nullptr, scene.flow->terrain,
                               dir, &painted);
  // The terrain shows each material's cover where the file gives it no colour.
  if (painted) scene.terrain->loaded = painted;
  // The landing point defaults to the ground under the origin.
  const Eigen::Vector3d origin_on_ground(0, 0, scene.flow->ground_below({0, 0, 1e6}));
  if (root.has("simulation")) {
    YamlMap s = root.map("simulation");
    const long budget = s.integer("cluster_budget", long(dust.options.cluster_budget));
    if (budget < 1 || budget > 10'000'000)
      s.fail("cluster_budget", "must be 1 to 10,000,000 (got " + std::to_string(budget) + "; about " +
                                   std::to_string(std::max(budget, 0L) / 10'000'000 + 1) + " GB at 100 bytes a cluster)");
    dust.options.cluster_budget = size_t(budget);
    dust.landing_point = s.length_vector3("landing_point", origin_on_ground);
    require_coordinates(s, "landing_point", dust.landing_point);
    dust.options.active_radius = s.number("active_radius", dust.options.active_radius);
    s.require_range("active_radius", dust.options.active_radius, 1.0, 20.0);
    dust.options.recycle_radius = s.number("recycle_radius", dust.options.recycle_radius);
    s.require_range("recycle_radius", dust.options.recycle_radius, 2.0, 100.0);
    s.finish();
  } else {
    dust.landing_point = origin_on_ground;
  }
  scene.dust = std::move(dust);
}

}  // namespace brownout::tools::scene_reader
