#pragma once
// One frame: sky, terrain, dust, resolve, read-back. Owns the render
// targets for one image size and the passes.

#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>

#include "physics/aircraft_state.h"
#include "physics/cluster.h"
#include "physics/rotor.h"
#include "render/aircraft_pass.h"
#include "render/aircraft_shadow_map.h"
#include "render/camera.h"
#include "render/frame_stage_times.h"
#include "render/dust_pass.h"
#include "render/framebuffer.h"
#include "render/image.h"
#include "render/multisample_resolve.h"
#include "render/render_settings.h"
#include "render/resolve_pass.h"
#include "render/sky_pass.h"
#include "render/sun_shadow_texture.h"
#include "render/triangle_mesh.h"
#include "render/terrain_pass.h"

namespace brownout::render {

class GlContext;

// An aircraft to draw: which (add_aircraft's number), where, and when
// (the flight's time, s, at which the shutter opens: where the blades are).
struct AircraftPose {
  int id = 0;
  physics::AircraftState state;
  double time_s = 0;
};

class FrameRenderer {
 public:
  // `terrain` may be null (sky and dust only).
  FrameRenderer(const GlContext& context, const std::filesystem::path& shader_dir, int width,
                int height, const TriangleMesh* terrain);

  // The aircraft shadow map's texels a side (AircraftShadowMap::kSize by
  // default), for its convergence study.
  void set_aircraft_shadow_texels(int size);

  // The terrain whose hills shade the land behind them, the aircraft and
  // the dust from the sun (terrain_sun_shadow.h): the physics' ground, the
  // mesh without its drawn ground objects (a rock's shadow is finer than
  // the map's cells). Null: none (flat ground casts no shadow). The map is
  // baked by prepare() or the first lit frame, and again when the sun moves.
  void set_terrain_relief(std::shared_ptr<const physics::TerrainRaycast> relief);
  // The map the last lit frame used (empty without relief).
  const TerrainSunShadow& terrain_sun_shadow() const { return terrain_shadow_; }

  // Makes now what frames drawn with `settings` need (the multisampled
  // surfaces; the terrain's shadow map, so that a host's first frame does
  // not wait for it), so that a GL that cannot give them fails before any work:
  // SystemError naming image.samples and the GL's limit. render() makes
  // them too when first asked.
  void prepare(const RenderSettings& settings);

  // Makes an aircraft drawable; returns its id for AircraftPose.
  // `model`: an assimp mesh to draw instead of the built outline (may be null).
  int add_aircraft(const physics::AircraftSpec& aircraft, const Airframe& airframe, const TriangleMesh* model = nullptr);

  // Renders one frame; camera.width/height must match the renderer's size.
  // `cockpit`: the aircraft whose cockpit the camera is in, whose cockpit
  // frame (Airframe::cockpit) is drawn in lit frames (unless
  // settings.cockpit_frame is false); none when null. It casts its
  // airframe's and blades' shadow on the ground and the dust whether or
  // not `aircraft` draws it (the pilot sees the own shadow), unless
  // settings.cockpit_shadow is false.
  Image render(const Camera& camera, const RenderSettings& settings,
               std::span<const physics::Cluster> clusters, std::span<const AircraftPose> aircraft = {},
               const AircraftPose* cockpit = nullptr);
  // The frame's main dust pass (not the second one over the rotor discs).
  const DustDrawStats& last_dust_stats() const { return dust_stats_; }
  // Each stage's time, summed over the frames rendered with stage timing
  // on (overlay: 0, it is the caller's). On, every stage waits for the GL
  // to finish (the demo's frames measured no slower: 536 against 552 ms
  // in cloud); off (the default, as for a host's renderer) nothing waits.
  void set_stage_timing(bool on) { stage_timing_ = on; }
  const FrameStageTimes& stage_times() const { return times_; }

 private:
  // Bakes the terrain's shadow map for a lit frame's sun, if not yet.
  void ensure_terrain_shadow(const RenderSettings& settings);
  // The airframes' depth from the sun (lit frames with aircraft), or none.
  void draw_aircraft_shadow_map(const RenderSettings& settings, std::span<const AircraftPose> aircraft);
  // The frame's dust pass, exact or multi-resolution as the settings say,
  // into `target` (cleared) to `distance_texture`; only `region`'s pixels
  // (frame pixels from the bottom-left) when given. `nearest`: the exact
  // pass's read_terrain_nearest for these distances (may be null).
  DustDrawStats draw_dust(const Camera& camera, const RenderSettings& settings,
                          std::span<const physics::Cluster> clusters, std::span<const ClusterLight> light,
                          GLuint distance_texture, const Framebuffer& target, const std::array<int, 4>* region,
                          const TerrainNearest* nearest = nullptr);

  const Gl& gl_;
  int width_, height_;
  Framebuffer scene_;         // colour RGBA32F, ray distance R32F, depth
  // The surfaces at settings.samples a pixel (lit frames), made when first
  // asked for, resolved into scene_.
  std::unique_ptr<Framebuffer> multisampled_;
  int multisampled_asked_ = 0;  // the samples it was made for (the GL may have given more)
  MultisampleResolve multisample_resolve_;
  Framebuffer accumulation_;  // sum (w a L, tau), RGBA32F, and sum w a, R32F (dust.frag)
  Framebuffer discs_;         // rotor discs: premultiplied RGBA32F, ray distance R32F; the scene's depth
  Framebuffer disc_accumulation_;  // the dust in front of the discs, as accumulation_
  Framebuffer output_;        // RGBA8
  SkyPass sky_;
  std::unique_ptr<TerrainPass> terrain_;
  std::vector<std::unique_ptr<AircraftPass>> aircraft_;
  std::filesystem::path shader_dir_;
  DustPass dust_;
  SunShadowTexture sun_shadow_;
  std::shared_ptr<const physics::TerrainRaycast> relief_;
  // The terrain mesh's lowest point (NaN without one): the ground under the
  // dust, for its light, where no relief is given (flat ground).
  double terrain_floor_ = std::numeric_limits<double>::quiet_NaN();
  TerrainSunShadow terrain_shadow_;
  Eigen::Vector3f terrain_shadow_sun_ = Eigen::Vector3f::Zero();  // the sun it was baked for
  std::unique_ptr<AircraftShadowMap> aircraft_shadow_;
  ResolvePass resolve_;
  DustDrawStats dust_stats_;
  FrameStageTimes times_;
  bool stage_timing_ = false;
  // The clusters in front of the discs and their light, kept between
  // frames for their storage.
  std::vector<physics::Cluster> front_clusters_;
  std::vector<ClusterLight> front_light_;
};

}  // namespace brownout::render
