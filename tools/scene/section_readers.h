#pragma once
// The scene file's sections, one reader per concept (tools/scene/*_reader.cpp),
// called in order by build_scene (scene_file.cpp). Each reads its keys of
// the root mapping into the scene and finishes the mappings it opens.
// Internal to the scene reader.

#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "physics/aircraft_state.h"
#include "render/triangle_mesh.h"
#include "tools/scene/scene.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools::scene_reader {

inline constexpr double kDegree = std::numbers::pi / 180.0;
inline constexpr double kMaxFlightSeconds = 86400.0;  // trajectories span at most a day

// A file named by `key` must be there and be a regular file.
void require_file(const YamlMap& m, const std::string& key, const std::filesystem::path& path);
// `key`: z or y, else the default of the mesh's file type.
render::UpAxis read_up_axis(YamlMap& m, const std::string& key, const std::filesystem::path& mesh);
// Reads the mesh `key` names; its own problems are reported at the key.
std::shared_ptr<const render::TriangleMesh> load_mesh_at(const YamlMap& m, const std::string& key,
                                                        const std::filesystem::path& path,
                                                        const render::MeshLoadOptions& options);

void read_image(YamlMap& root, Scene& scene);                                            // views_reader.cpp
void read_camera(YamlMap& root, Scene& scene);                                           // views_reader.cpp
void read_lighting(YamlMap& root, Scene& scene);                                         // lighting_reader.cpp
void read_terrain(YamlMap& root, Scene& scene, const std::filesystem::path& dir);        // terrain_reader.cpp
void read_dust(YamlMap& root, Scene& scene, const std::filesystem::path& dir);           // dust_reader.cpp
void read_flow(YamlMap& root, Scene& scene, const std::filesystem::path& dir);           // aircraft_reader.cpp
void read_ground_cover(YamlMap& root, Scene& scene, const std::filesystem::path& dir);   // ground_cover_reader.cpp

// trajectory_reader.cpp: the aircraft's path (read_flow calls it), and
// why the aircraft at `s` is not above the ground (wheels below it by more
// than 1 cm, or a rotor hub at or below it), or null.
void read_trajectory(YamlMap& root, YamlMap& aircraft, FlowScene& flow, const std::filesystem::path& dir,
                     double trim_pitch, bool heading_given);
const char* below_ground(const FlowScene& flow, const physics::AircraftState& s);

}  // namespace brownout::tools::scene_reader
