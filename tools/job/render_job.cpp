#include "tools/job/render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.h"
#include "tools/job/briefing_overlay.h"
#include "tools/job/comparison_frame.h"
#include "tools/scene/data_dirs.h"
#include "tools/scene/drawn_terrain.h"

namespace brownout::tools {

std::filesystem::path resolve_shader_dir(const std::string& requested) {
  const std::filesystem::path dir = requested.empty() ? default_shader_dir() : std::filesystem::path(requested);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "dust.frag", ec))
    throw InputError("shaders: " + dir.string() +
                     ": no shaders there (give --shaders DIR or set BROWNOUT_SHADER_DIR)");
  return dir;
}

std::unique_ptr<Scene> second_side_scene(const Scene& scene) {
  auto second = std::make_unique<Scene>(scene);
  second->flow->aircraft = scene.compare[1].aircraft;
  second->flow->airframe = scene.compare[1].airframe;
  second->flow->mass_kg = scene.compare[1].mass_kg;
  second->flow->model = scene.compare[1].model;
  // With an offset it lands elsewhere: the same flight moved, and the
  // landing point its metrics look at with it.
  const Eigen::Vector3d offset = scene.compare[1].offset;
  if (offset != Eigen::Vector3d::Zero()) {
    second->flow->trajectory = scene.flow->trajectory->shifted(offset);
    second->flow->state = second->flow->trajectory->state_at(second->flow->trajectory->start());
    if (second->dust) second->dust->landing_point += offset;
  }
  return second;
}

RenderJob::RenderJob(const Scene& scene, render::GlBackend backend,
                     const std::filesystem::path& shader_dir)
    : scene_(scene) {
  context_ = render::create_gl_context(backend);
  renderer_ = std::make_unique<render::FrameRenderer>(
      *context_, shader_dir, scene.camera.width, scene.camera.height,
      drawn_terrain(scene).get());
  // Its hills' shadow from the sun: the physics' ground (no rocks or scrub).
  renderer_->set_terrain_relief(shadow_relief(scene));
  renderer_->set_stage_timing(true);  // the render command's timing line splits by stage
  renderer_->prepare(scene.settings);  // a GL short of image.samples fails before any physics
  sides_.resize(scene.compare.empty() ? 1 : 2);
  sides_[0].scene = &scene;
  if (!scene.compare.empty()) {
    // The second aircraft flies the first's trajectory over the same ground.
    sides_[1].own_scene = second_side_scene(scene);
    sides_[1].scene = sides_[1].own_scene.get();
  }
  for (Side& side : sides_)
    if (side.scene->flow)
      side.aircraft_id = renderer_->add_aircraft(side.scene->flow->aircraft, side.scene->flow->airframe,
                                                 side.scene->flow->model.get());
  if (scene.overlay || !scene.compare.empty()) text_ = std::make_unique<render::TextRenderer>(render::default_font_path());
}

int RenderJob::output_width() const { return scene_.camera.width * int(sides_.size()); }
int RenderJob::output_height() const {
  return scene_.camera.height + (sides_.size() > 1 ? comparison_strip_height(scene_.camera.height) : 0);
}

RenderJob::~RenderJob() = default;

physics::AircraftState RenderJob::pose_at(int k, size_t side) const {
  if (stored_ && stored_k_ == k) return stored_frame_.sides[side].pose;
  const Scene& scene = *sides_[side].scene;
  return scene.flow ? scene.flow->state_at(k / scene_.fps) : physics::AircraftState{};
}

render::Camera RenderJob::camera_at(const ViewSpec& view, int k, size_t side) const {
  render::Camera cam = view.camera;
  if (view.kind != ViewKind::kFixed && scene_.flow) {
    const physics::AircraftState s = pose_at(k, side);
    // This side's aircraft: in a comparison each panel's camera rides with
    // its own (its pilot's eye, its airframe's middle).
    const FlowScene& flow = *sides_[side].scene->flow;
    // What the outside cameras look at: the middle of the airframe.
    const render::Airframe& f = flow.airframe;
    const Eigen::Vector3d centre = s.position + s.world_from_body() *
        Eigen::Vector3d(f.cabin_x, 0, -(f.cabin_floor + 0.5 * f.cabin_height));
    render::Camera c;
    switch (view.kind) {
      case ViewKind::kCockpit: {
        // At the pilot's eye, looking along the nose, pitched by the view's pitch.
        const Eigen::Vector3d eye = s.position + s.world_from_body() * flow.aircraft.pilot_eye_body;
        c = render::from_attitude(eye, s.heading, s.pitch + view.pitch, s.roll);
        break;
      }
      case ViewKind::kChase: {
        // Behind along the heading (level), above; never below the ground.
        const Eigen::Vector3d back(-std::sin(s.heading), -std::cos(s.heading), 0);
        Eigen::Vector3d eye = centre + view.chase_distance * back + Eigen::Vector3d(0, 0, view.chase_height);
        eye.z() = std::max(eye.z(), flow.ground_below(eye + Eigen::Vector3d(0, 0, 1e4)) + 1.5);
        c = render::look_at(eye, centre);
        break;
      }
      default:
        c = (view.observer - centre).norm() < 1e-6 ? render::look_at(view.observer, centre + Eigen::Vector3d(0, 1, 0))
                                                     : render::look_at(view.observer, centre);
        break;
    }
    c.vertical_fov_rad = cam.vertical_fov_rad;
    c.near_m = cam.near_m;
    c.far_m = cam.far_m;
    cam = c;
  }
  cam.width = scene_.camera.width;
  cam.height = scene_.camera.height;
  return cam;
}

std::vector<render::Image> RenderJob::render_views(int k, const std::vector<bool>& wanted) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const bool physics = scene_.dust && scene_.flow;
  const bool need_metrics = physics && (scene_.overlay || sides_.size() > 1);
  // From a physics file: frame k as stored, and the strip's history.
  if (physics && stored_) {
    stored_frame_ = stored_->frame(k);
    stored_k_ = k;
    for (size_t i = 0; i < sides_.size(); ++i) {
      sides_[i].metrics = stored_frame_.sides[i].metrics;
      const std::vector<double>& history = stored_->landing_transmittance(int(i));
      sides_[i].transmittance.assign(history.begin(), history.begin() + k + 1);
    }
  }
  // Simulate every frame up to k in order (each side), keeping what the
  // strip and the overlay read, so a resumed render draws the same frames.
  if (physics && !stored_)
    for (int j = next_frame_; j <= k; ++j)
      for (Side& side : sides_) {
        if (!side.flight) side.flight = std::make_unique<FlightJob>(*side.scene);
        side.flight->advance_to(j / scene_.fps);
        if (need_metrics && (j == k || sides_.size() > 1)) side.metrics = side.flight->metrics();
        if (sides_.size() > 1) side.transmittance.push_back(side.metrics.landing_transmittance);
      }
  next_frame_ = std::max(next_frame_, k + 1);
  const auto t1 = Clock::now();

  // What every view draws of each side: its clusters (and the scene's own),
  // and the overlay's values.
  std::vector<std::vector<physics::Cluster>> clusters(sides_.size());
  std::vector<OverlayValues> overlay(sides_.size());
  for (size_t i = 0; i < sides_.size(); ++i) {
    const physics::AircraftState pose = pose_at(k, i);
    if (physics) clusters[i] = stored_ ? stored_frame_.sides[i].clusters : sides_[i].flight->simulation().render_clusters();
    clusters[i].insert(clusters[i].end(), scene_.clusters.begin(), scene_.clusters.end());
    if (scene_.overlay) {
      overlay[i].t = k / scene_.fps;
      overlay[i].radar_altitude = pose.position.z() - scene_.flow->ground_below(pose.position);
      overlay[i].ground_speed = pose.velocity.head<2>().norm();
      if (physics) {
        overlay[i].visibility = sides_[i].metrics.ground_visible_fraction;
        overlay[i].landing_transmittance = sides_[i].metrics.landing_transmittance;
      }
    }
  }
  std::vector<render::Image> images(scene_.views.size());
  for (size_t v = 0; v < scene_.views.size(); ++v) {
    if (!wanted.empty() && !wanted[v]) continue;
    const ViewSpec& view = scene_.views[v];
    std::vector<render::Image> panels;
    for (size_t i = 0; i < sides_.size(); ++i) {
      // Each panel follows its own aircraft (a fixed camera is the same for both).
      const render::Camera camera = camera_at(view, k, i);
      const render::AircraftPose own{sides_[i].aircraft_id, pose_at(k, i), k / scene_.fps};
      std::vector<render::AircraftPose> poses;
      if (view.show_aircraft && own.id >= 0) poses.push_back(own);
      // Each panel's marking at its own landing point (an offset side lands elsewhere).
      render::RenderSettings settings = scene_.settings;
      if (sides_[i].scene->dust)
        settings.pad_centre = sides_[i].scene->dust->landing_point.head<2>().cast<float>();
      // From the own cockpit: its frame (if the view keeps it) and its shadow.
      const bool in_cockpit = view.kind == ViewKind::kCockpit && own.id >= 0;
      settings.cockpit_frame = view.cockpit_frame;
      settings.cockpit_shadow = view.own_shadow;
      panels.push_back(renderer_->render(camera, settings, clusters[i], poses, in_cockpit ? &own : nullptr));
      if (scene_.overlay) {
        const auto t = Clock::now();
        OverlayValues values = overlay[i];
        if (sides_[i].scene->dust) values.landing_in_view = camera.sees(sides_[i].scene->dust->landing_point);
        draw_overlay(panels.back(), *text_, *scene_.overlay, values);
        overlay_seconds_ += std::chrono::duration<double>(Clock::now() - t).count();
      }
    }
    if (sides_.size() == 1) {
      images[v] = std::move(panels[0]);
    } else {
      // A comparison always has dust physics (the parser requires ground
      // cover): one transmittance per frame simulated, frame 0 first.
      auto upto_k = [k](const std::vector<double>& t) {
        return std::vector<double>(t.begin(), t.begin() + k + 1);
      };
      const auto t = Clock::now();
      const ComparisonSeries a{scene_.compare[0].label, upto_k(sides_[0].transmittance)};
      const ComparisonSeries b{scene_.compare[1].label, upto_k(sides_[1].transmittance)};
      images[v] = compose_comparison(panels[0], panels[1], a, b, scene_.fps, scene_.frame_count, *text_);
      overlay_seconds_ += std::chrono::duration<double>(Clock::now() - t).count();
    }
  }
  physics_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  render_seconds_ += std::chrono::duration<double>(Clock::now() - t1).count();
  return images;
}

}  // namespace brownout::tools
