// The scene's terrain, and the mesh files it and the aircraft name (docs/scene-format.md).

#include <cmath>
#include <numbers>

#include "render/ground_objects.h"
#include "render/input_file.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools::scene_reader {

// A file named by `key` must be there and be a regular file.
void require_file(const YamlMap& m, const std::string& key, const std::filesystem::path& path) {
  if (const std::string why = render::unreadable_reason(path); !why.empty()) m.fail(key, why + ": " + path.string());
}

// `key`: z or y, else the default of the mesh's file type.
render::UpAxis read_up_axis(YamlMap& m, const std::string& key, const std::filesystem::path& mesh) {
  if (!m.has(key)) return render::default_up_axis(mesh);
  const std::string axis = m.string(key);
  if (axis != "z" && axis != "y") m.fail(key, "must be z or y (got '" + axis + "')");
  return axis == "y" ? render::UpAxis::kY : render::UpAxis::kZ;
}

// Reads the mesh `key` names; its own problems are reported at the key.
std::shared_ptr<const render::TriangleMesh> load_mesh_at(const YamlMap& m, const std::string& key,
                                                        const std::filesystem::path& path,
                                                        const render::MeshLoadOptions& options) {
  try {
    return std::make_shared<const render::TriangleMesh>(render::load_mesh(path, options));
  } catch (const InputError& e) {
    throw InputError(m.loc(key), m.name(key), e.what());
  }
}

void read_terrain(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("terrain")) return;
  YamlMap t = root.map("terrain");
  TerrainSpec spec;
  spec.mesh = dir / t.string("mesh");
  spec.options.up_axis = read_up_axis(t, "up_axis", spec.mesh);
  spec.options.default_color = t.color("color", spec.options.default_color);
  spec.pad_marking = t.boolean("pad_marking", spec.pad_marking);
  spec.texture = t.boolean("texture", spec.texture);
  scene.settings.terrain_texture = spec.texture;
  // Ground objects: `objects: false`, or a mapping of their settings.
  if (t.has("objects")) {
    render::GroundObjectOptions& o = spec.objects;
    if (!t.is_map("objects")) {
      o.enabled = t.boolean("objects");
    } else {
      YamlMap m = t.map("objects");
      o.enabled = m.boolean("enabled", o.enabled);
      const long seed = m.integer("seed", long(o.seed));
      if (seed < 0) m.fail("seed", "must be 0 or more (got " + std::to_string(seed) + ")");
      o.seed = std::uint64_t(seed);
      o.per_hectare = m.number("per_hectare", o.per_hectare);
      m.require_range("per_hectare", o.per_hectare, 0.0, 2000.0);
      o.radius_m = m.length_m("radius", o.radius_m);
      m.require_range("radius", o.radius_m, 0.0, 2000.0);
      o.clear_radius_m = m.length_m("clear_radius", o.clear_radius_m);
      m.require_range("clear_radius", o.clear_radius_m, 0.0, o.radius_m);
      // Each range alone allows millions of objects together (GBs of
      // triangles and as many ray casts): the ring's count is capped.
      const double count = o.per_hectare * std::numbers::pi *
                           (o.radius_m * o.radius_m - o.clear_radius_m * o.clear_radius_m) / 1e4;
      if (count > render::kMaxGroundObjects)
        m.fail("per_hectare", "with this radius and clear_radius places " + format_number(std::round(count)) +
                                  " objects; at most " + format_number(render::kMaxGroundObjects));
      m.finish();
    }
  }
  t.finish();
  require_file(t, "mesh", spec.mesh);
  // Read once here: the physics casts rays against it, the renderer draws it.
  spec.loaded = load_mesh_at(t, "mesh", spec.mesh, spec.options);
  scene.terrain = spec;
}

}  // namespace brownout::tools::scene_reader
