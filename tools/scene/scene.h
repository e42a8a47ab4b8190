#pragma once
// A scene as the program runs it: validated, immutable values built once
// from the scene file (docs/scene-format.md).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "physics/aircraft_state.h"
#include "physics/atmosphere.h"
#include "physics/cluster.h"
#include "physics/free_wake.h"
#include "physics/ground_cover.h"
#include "physics/simulation.h"
#include "physics/terrain_raycast.h"
#include "physics/trajectory.h"
#include "physics/rotor.h"
#include "physics/wind.h"
#include "common/error.h"
#include "render/airframe.h"
#include "render/ground_objects.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/triangle_mesh.h"
#include "tools/job/briefing_overlay.h"
#include "tools/scene/yaml_document.h"

namespace brownout::tools {

struct TerrainSpec {
  std::filesystem::path mesh;  // resolved against the scene file's folder
  render::MeshLoadOptions options;
  std::shared_ptr<const render::TriangleMesh> loaded;  // read once by the parser
  bool pad_marking = true;  // paint the landing marking at the dust section's landing point
  bool texture = true;      // lit frames: the ground's metre-scale texture (render::RenderSettings::terrain_texture)
  // Rocks and scrub around the landing point (render/ground_objects.h),
  // drawn only (tools/scene/drawn_terrain.h): the physics casts its rays
  // against `loaded` alone.
  render::GroundObjectOptions objects;
};

// The flow part of a scene: aircraft, where it hovers, the ground, the air.
struct FlowScene {
  physics::AircraftSpec aircraft;
  render::Airframe airframe;            // its outline, for the outside views
  double mass_kg = 0;                   // operating mass, kg
  physics::AircraftState state;         // hover pose (fixed position)
  double ground_height = 0;             // flat ground z, m
  physics::Atmosphere air;
  physics::Wind wind;
  physics::WakeOptions wake;
  std::shared_ptr<physics::GriddedFlow> external;  // external_flow.table, if any
  std::optional<physics::Trajectory> trajectory;   // none: hover at `state`
  // The terrain mesh as the physics sees it (HAT by ray cast); none: flat
  // ground at ground_height.
  std::shared_ptr<const physics::TerrainRaycast> terrain;
  // aircraft.model: a mesh drawn instead of the built outline (none: the outline).
  std::shared_ptr<const render::TriangleMesh> model;

  // Ground height under a point: the terrain's surface below it (cast from
  // 1 m above, so wheels resting on it find it), else the flat ground.
  double ground_below(const Eigen::Vector3d& p) const {
    if (terrain)
      if (const auto z = terrain->height_below(p + Eigen::Vector3d(0, 0, 1.0))) return *z;
    return ground_height;
  }
  double height_above_terrain() const { return state.position.z() - ground_below(state.position); }
  physics::AircraftState state_at(double t) const {
    return trajectory ? trajectory->state_at(t) : state;
  }
};

// The dust part: ground cover and the simulation's settings.
struct DustScene {
  // Which cover lies where: one everywhere or in a region, or per terrain
  // material or mask colour.
  physics::GroundCoverMap covers;
  // The dust's options; the air, wind, wake and external flow in them are
  // the FlowScene's, which simulation_options (tools/job/flight_job.h)
  // puts in when the flight runs: each is read once, into one place.
  physics::SimulationOptions options;
  Eigen::Vector3d landing_point = Eigen::Vector3d::Zero();  // for the visibility metrics, m
};

// One camera of a scene. A fixed camera stands where the scene says; the
// others ride with the aircraft.
enum class ViewKind {
  kFixed,     // position and look_at or heading/pitch/roll
  kCockpit,   // at the pilot's eye, looking along the nose (pitched by `pitch`)
  kChase,     // behind and above the aircraft along its heading, looking at it
  kObserver,  // a fixed point on or above the ground, looking at the aircraft
};

struct ViewSpec {
  std::string name;                 // its folder under --out when the scene has several views
  ViewKind kind = ViewKind::kFixed;
  render::Camera camera;            // fixed: all of it; the others: field of view, near, far
  double pitch = 0.0;               // cockpit: relative to the aircraft, rad
  double chase_distance = 35.0;     // chase: behind the aircraft, m
  double chase_height = 10.0;       // chase: above it, m
  Eigen::Vector3d observer = Eigen::Vector3d::Zero();  // observer: where it stands, m
  bool show_aircraft = true;        // draw the aircraft (never from its own cockpit by default)
  bool cockpit_frame = false;       // cockpit view: draw the aircraft's cockpit frame (its default)
  bool own_shadow = true;           // cockpit view: the own aircraft casts its shadow (drawn or not)
};

// One side of a comparison: an aircraft, its weight, its label.
struct CompareEntry {
  physics::AircraftSpec aircraft;
  render::Airframe airframe;
  double mass_kg = 0;
  std::string label;
  std::shared_ptr<const render::TriangleMesh> model;  // its `model`, if any
  // The second entry's `offset`: it flies the trajectory moved this far
  // (and its landing point with it), m; zero for the first.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct Scene {
  std::filesystem::path file;          // the scene file itself
  int frame_count = 1;                 // frames in the scene
  double fps = 30.0;                   // frames per second, 1/s
  render::Camera camera;               // includes the image size
  render::RenderSettings settings;     // lighting and dust drawing
  std::optional<TerrainSpec> terrain;  // none: sky and dust only
  std::vector<physics::Cluster> clusters;  // from dust.clusters, if given
  bool has_view = false;               // image and camera given (render needs them)
  std::optional<FlowScene> flow;       // aircraft given (probe needs it)
  std::optional<DustScene> dust;       // ground_cover given (with an aircraft: physics-driven dust)
  // The cameras: one from `camera` (frames straight into --out), or the
  // `views` list (each into its own folder). `camera` above holds the image
  // size and the first view's camera.
  std::vector<ViewSpec> views;
  bool views_in_folders = false;
  // compare: two aircraft on the one trajectory (flow holds the first);
  // empty otherwise.
  std::vector<CompareEntry> compare;
  std::optional<OverlayOptions> overlay;  // the briefing overlay, if asked for
};

// Largest image side and pixel count the renderer accepts; beyond this the
// render targets alone would need gigabytes (about 44 bytes a pixel).
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 8192LL * 8192LL;
inline constexpr long long kBytesPerPixel = 44;
inline constexpr long long kBytesPerSample = 24;  // multisampled surfaces: RGBA32F, R32F, depth32F

// Memory a render of the scene needs at most: the render targets and each
// view's finished frame; refused beyond kMaxRenderBytes (one view at the
// largest image, 8192 x 8192, just fits at image.samples: 1; at the
// default 4, in lit frames, the largest is about 4700 x 4700).
inline constexpr long long kMaxRenderBytes = kMaxImagePixels * (kBytesPerPixel + 4);

// Parses and validates a scene file, reads its cluster CSV. Throws
// InputError naming the file, line and key.
Scene load_scene(const std::filesystem::path& file);
// The same from text in memory (fuzzing); relative paths resolve against `dir`.
Scene parse_scene(const std::string& text, const std::string& file_label,
                  const std::filesystem::path& dir);

// The same from a parsed document (a sweep's base scene with a case's
// values set in it); `label` names it in errors.
Scene scene_from_yaml(const YamlNode& root, const std::string& label, const std::filesystem::path& dir);

// Checks an image size (from the scene or the command line) against the
// limits above; `where` labels the error.
void validate_image_size(long width, long height, const FileLoc& where, const std::string& key);
// The estimate above, and the check against the cap (InputError with the
// estimate); `where` and `key` label the error.
long long estimate_render_bytes(const Scene& scene);
// The render targets' part of it for one renderer of width x height
// drawing with `settings` (brownout_renderer_create checks it too).
long long render_target_bytes(long long width, long long height, const render::RenderSettings& settings);
void validate_render_memory(const Scene& scene, const FileLoc& where, const std::string& key);

}  // namespace brownout::tools
