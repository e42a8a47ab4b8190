#pragma once
// The ground_cover section (docs/scene-format.md, ground_cover): one cover
// (a preset and overrides) everywhere or in a region, or covers mapped from
// the terrain itself, by the mesh's materials or a mask image over it.

#include <filesystem>
#include <memory>

#include "physics/ground_cover_map.h"
#include "render/triangle_mesh.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {

// One cover: `preset` (default fine_dust), then any key overridden.
physics::GroundCover read_cover(YamlMap& map);

// The whole section. `terrain` (may be null: no terrain section) is the
// loaded mesh, `raycast` its ray cast; with by_material, materials without
// a colour of their own are painted with their cover's albedo in the copy
// returned through `painted` (null when nothing was painted). Relative
// paths resolve against `dir`.
physics::GroundCoverMap read_cover_map(YamlMap& g, const std::filesystem::path& mesh_path,
                                       const render::TriangleMesh* terrain,
                                       std::shared_ptr<const physics::TerrainRaycast> raycast,
                                       const std::filesystem::path& dir,
                                       std::shared_ptr<const render::TriangleMesh>* painted);

// Largest cover mask read: 8192 x 8192 pixels (256 MiB decoded).
inline constexpr long long kMaxMaskPixels = 8192LL * 8192LL;

}  // namespace brownout::tools
