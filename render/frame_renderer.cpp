#include "render/frame_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"
#include "physics/obscuration.h"
#include "render/gl_context.h"

namespace brownout::render {

FrameRenderer::FrameRenderer(const GlContext& context, const std::filesystem::path& shader_dir,
                             int width, int height, const TriangleMesh* terrain)
    : gl_(context.gl()),
      width_(width),
      height_(height),
      scene_(gl_, width, height, {ColorFormat::kRgba32f, ColorFormat::kR32f}, true),
      multisample_resolve_(gl_, shader_dir),
      accumulation_(gl_, width, height, {ColorFormat::kRgba32f, ColorFormat::kR32f}, false),
      discs_(gl_, width, height, {ColorFormat::kRgba32f, ColorFormat::kR32f}, false, &scene_),
      disc_accumulation_(gl_, width, height, {ColorFormat::kRgba32f, ColorFormat::kR32f}, false),
      output_(gl_, width, height, {ColorFormat::kRgba8}, false),
      sky_(gl_, shader_dir),
      terrain_(terrain ? std::make_unique<TerrainPass>(gl_, shader_dir, *terrain) : nullptr),
      shader_dir_(shader_dir),
      dust_(gl_, shader_dir),
      sun_shadow_(gl_),
      aircraft_shadow_(std::make_unique<AircraftShadowMap>(gl_, shader_dir)),
      resolve_(gl_, shader_dir) {
  if (terrain)
    for (const Eigen::Vector3f& p : terrain->positions)
      terrain_floor_ = std::isnan(terrain_floor_) ? double(p.z()) : std::min(terrain_floor_, double(p.z()));
}

void FrameRenderer::ensure_terrain_shadow(const RenderSettings& settings) {
  if (!settings.lit || !relief_ || settings.sun_direction == terrain_shadow_sun_) return;
  terrain_shadow_ = bake_terrain_sun_shadow(*relief_, settings.sun_direction.cast<double>());
  terrain_shadow_sun_ = settings.sun_direction;
  sun_shadow_.upload_terrain(terrain_shadow_);
}

void FrameRenderer::prepare(const RenderSettings& settings) {
  ensure_terrain_shadow(settings);
  if (!settings.lit || settings.samples <= 1 || (multisampled_ && multisampled_asked_ == settings.samples)) return;
  const int most = max_texture_samples(gl_);
  if (settings.samples > most)
    throw SystemError("image.samples: " + std::to_string(settings.samples) +
                      " samples a pixel asked; this OpenGL (" +
                      reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER)) + ") gives at most " +
                      std::to_string(most));
  multisampled_ = std::make_unique<Framebuffer>(gl_, width_, height_,
                                                std::vector{ColorFormat::kRgba32f, ColorFormat::kR32f}, true,
                                                nullptr, settings.samples);
  multisampled_asked_ = settings.samples;
}

void FrameRenderer::set_terrain_relief(std::shared_ptr<const physics::TerrainRaycast> relief) {
  relief_ = std::move(relief);
  terrain_shadow_ = TerrainSunShadow{};
  terrain_shadow_sun_ = Eigen::Vector3f::Zero();
  sun_shadow_.upload_terrain(terrain_shadow_);
}

void FrameRenderer::set_aircraft_shadow_texels(int size) {
  aircraft_shadow_ = std::make_unique<AircraftShadowMap>(gl_, shader_dir_, size);
}

int FrameRenderer::add_aircraft(const physics::AircraftSpec& aircraft, const Airframe& airframe,
                                const TriangleMesh* model) {
  aircraft_.push_back(std::make_unique<AircraftPass>(gl_, shader_dir_, aircraft, airframe, model));
  return int(aircraft_.size()) - 1;
}

Image FrameRenderer::render(const Camera& camera, const RenderSettings& settings,
                            std::span<const physics::Cluster> clusters, std::span<const AircraftPose> aircraft,
                            const AircraftPose* cockpit) {
  if (camera.width != width_ || camera.height != height_)
    throw SystemError("camera size does not match the renderer's");

  // With stage timing, each stage timed to its end: glFinish (llvmpipe
  // draws at a flush, so without it the time would land in whichever stage
  // flushes). Off, nothing waits.
  using Clock = std::chrono::steady_clock;
  auto mark = Clock::now();
  auto lap = [&](double& into, bool gl) {
    if (!stage_timing_) return;
    if (gl) gl_.Finish();
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  // The own aircraft of a cockpit view casts its shadow too (a pilot judges
  // height by it), drawn or not; with settings.cockpit_shadow false it
  // casts none, drawn or not.
  std::vector<AircraftPose> casting(aircraft.begin(), aircraft.end());
  if (cockpit) {
    std::erase_if(casting, [&](const AircraftPose& a) { return a.id == cockpit->id; });
    if (settings.cockpit_shadow) casting.push_back(*cockpit);
  }
  draw_aircraft_shadow_map(settings, casting);
  lap(times_.aircraft_shadow, true);
  dust_.set_aircraft_shadow(aircraft_shadow_.get());

  // Scene: sky first (it writes infinite distance), then terrain with depth;
  // in lit frames at several samples a pixel, resolved to one after.
  const bool multisampled = settings.lit && settings.samples > 1;
  if (multisampled) prepare(settings);
  const Framebuffer& surfaces = multisampled ? *multisampled_ : scene_;
  surfaces.bind();
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  sky_.draw(camera, settings);
  // Lit: the light at each cluster and the clouds' shadow, from one grid,
  // before the surfaces that lie in the shadow are drawn.
  std::vector<ClusterLight> light;
  SunShadow shadow;
  lap(times_.surfaces, true);
  ensure_terrain_shadow(settings);
  if (settings.lit) {
    // The ground under the dust, for its light: the relief where given
    // (render and the C API give it), else the mesh's lowest point.
    LightingGrid grid{settings.lighting_cells, settings.epsilon};
    if (relief_)
      grid.ground_height = [relief = relief_.get(), floor = terrain_floor_](double x, double y) {
        return relief->height_at(x, y).value_or(floor);
      };
    else if (!std::isnan(terrain_floor_))
      grid.ground_height = [floor = terrain_floor_](double, double) { return floor; };
    light = light_clusters(clusters, settings.sun_direction.cast<double>(), camera.position, grid, &shadow);
    // A hill between a cluster and the sun takes the sun from it, every
    // order of its scattering (the light enters the cloud from the sun's
    // side): by the share of the cluster's particles, spread over sigma in
    // height, that lie above the sun's horizon. From the ground under it
    // too, which lights it from below.
    if (!terrain_shadow_.empty())
      for (size_t i = 0; i < clusters.size(); ++i) {
        const physics::Cluster& c = clusters[i];
        const float v = float(terrain_shadow_.visibility(c.position, c.sigma));
        for (float& w : light[i].sun) w *= v;
        light[i].ground_sun *= float(terrain_shadow_.ground_visibility(c.position.x(), c.position.y()));
      }
  }
  sun_shadow_.upload(shadow);
  lap(times_.lighting, true);
  if (terrain_) terrain_->draw(camera, settings, &sun_shadow_, aircraft_shadow_.get());
  for (const AircraftPose& a : aircraft)
    aircraft_.at(size_t(a.id))->draw(camera, settings, a.state, &sun_shadow_, aircraft_shadow_.get());
  // The cockpit's frame in front of everything, in lit frames only (the
  // unlit ones measure the dust's transmittance).
  if (cockpit && settings.lit && settings.cockpit_frame) aircraft_.at(size_t(cockpit->id))->draw_cockpit(camera, settings, cockpit->state, &sun_shadow_);
  if (multisampled) multisample_resolve_.draw(surfaces, scene_);

  lap(times_.surfaces, true);

  // Rotor discs: a layer of their own against the scene's depth, and the
  // screen rectangle they can cover.
  discs_.bind();
  const float zero[4] = {0, 0, 0, 0};
  // Distance -1 where there is no disc: no surface, for the dust passes
  // (dust_depth_range.frag leaves it out of a coarse cell's range).
  const float no_disc[4] = {-1, -1, -1, -1};
  gl_.ClearBufferfv(GL_COLOR, 0, zero);
  gl_.ClearBufferfv(GL_COLOR, 1, no_disc);
  std::array<int, 4> rect = {width_, height_, 0, 0};
  double farthest_disc = 0;
  for (const AircraftPose& a : aircraft) {
    const AircraftPass& pass = *aircraft_.at(size_t(a.id));
    pass.draw_discs(camera, settings, a.state, a.time_s, &sun_shadow_);
    const AircraftPass::DiscExtent e = pass.disc_extent(camera, a.state);
    const std::array<int, 4>& r = e.rect;
    if (r[2] <= r[0] || r[3] <= r[1]) continue;
    rect = {std::min(rect[0], r[0]), std::min(rect[1], r[1]), std::max(rect[2], r[2]), std::max(rect[3], r[3])};
    farthest_disc = std::max(farthest_disc, e.farthest_m);
  }

  lap(times_.discs, true);

  // Dust: optical depth and radiance, summed. The exact pass first reads
  // where the terrain lies (before the target is bound and cleared, see
  // DustPass::read_terrain_nearest).
  const TerrainNearest nearest =
      settings.exact_dust ? dust_.read_terrain_nearest(camera, scene_.color_texture(1)) : TerrainNearest{};
  dust_stats_ =
      draw_dust(camera, settings, clusters, light, scene_.color_texture(1), accumulation_, nullptr, &nearest);
  lap(times_.dust, true);
  // The dust in front of the discs, where they can be: only clusters with
  // a part nearer the eye than the farthest disc point (the rest add
  // nothing to it, as the dust pass's own cutoff says).
  bool front_drawn = false;
  if (rect[2] > rect[0] && rect[3] > rect[1]) {
    front_clusters_.clear();
    front_light_.clear();
    for (size_t i = 0; i < clusters.size(); ++i) {
      const physics::Cluster& c = clusters[i];
      if (!(physics::central_optical_depth(c) > settings.epsilon)) continue;
      if ((c.position - camera.position).norm() - physics::cutoff_impact_parameter(c, settings.epsilon) >= farthest_disc)
        continue;
      front_clusters_.push_back(c);
      if (!light.empty()) front_light_.push_back(light[i]);
    }
    if (!front_clusters_.empty()) {
      draw_dust(camera, settings, front_clusters_, front_light_, discs_.color_texture(1), disc_accumulation_, &rect);
      front_drawn = true;
    }
  }
  if (!front_drawn) {
    disc_accumulation_.bind();
    clear_accumulation(gl_);
  }

  lap(times_.dust_over_discs, true);

  // Resolve to 8 bits and read back, flipping GL's bottom-up rows.
  output_.bind();
  resolve_.draw(scene_.color_texture(0), {accumulation_.color_texture(0), accumulation_.color_texture(1)},
                discs_.color_texture(0), {disc_accumulation_.color_texture(0), disc_accumulation_.color_texture(1)},
                settings.lit, settings.lit && settings.dither);
  Image image = image_from_gl_rows(width_, height_, output_.read_rgba8(0));
  lap(times_.resolve, false);  // the read-back waited for it
  return image;
}

void FrameRenderer::draw_aircraft_shadow_map(const RenderSettings& settings, std::span<const AircraftPose> aircraft) {
  if (!settings.lit || aircraft.empty()) {
    aircraft_shadow_->clear();
    return;
  }
  // A sphere holding every airframe and its discs.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const AircraftPose& a : aircraft) centre += a.state.position;
  centre /= double(aircraft.size());
  double radius = 1.0;
  for (const AircraftPose& a : aircraft)
    radius = std::max(radius, (a.state.position - centre).norm() + aircraft_.at(size_t(a.id))->bounding_radius());
  aircraft_shadow_->begin(settings.sun_direction.cast<double>(), centre, radius);
  for (const AircraftPose& a : aircraft)
    aircraft_.at(size_t(a.id))->draw_depth(aircraft_shadow_->depth_program(), aircraft_shadow_->light_view_projection(),
                                           a.state);
  aircraft_shadow_->begin_discs();
  for (const AircraftPose& a : aircraft)
    aircraft_.at(size_t(a.id))->draw_disc_shadows(aircraft_shadow_->disc_program(),
                                                  aircraft_shadow_->light_view_projection(), a.state, a.time_s,
                                                  settings.shutter_s);
  aircraft_shadow_->end();
}

DustDrawStats FrameRenderer::draw_dust(const Camera& camera, const RenderSettings& settings,
                                       std::span<const physics::Cluster> clusters, std::span<const ClusterLight> light,
                                       GLuint distance_texture, const Framebuffer& target,
                                       const std::array<int, 4>* region, const TerrainNearest* nearest) {
  // Each pass clears its target: the fast one between its coarse levels
  // and its own draws, the exact one here.
  if (!settings.exact_dust)
    return dust_.draw_multiresolution(camera, settings, clusters, distance_texture, target, false, light, region);
  target.bind();
  clear_accumulation(gl_);
  if (region) {
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor((*region)[0], (*region)[1], (*region)[2] - (*region)[0], (*region)[3] - (*region)[1]);
  }
  const DustDrawStats stats = dust_.draw(camera, settings, clusters, distance_texture, false, light, nearest);
  if (region) gl_.Disable(GL_SCISSOR_TEST);
  return stats;
}

}  // namespace brownout::render
