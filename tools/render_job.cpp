#include "tools/render_job.h"

#include <cstdlib>

#include "physics/error.h"

namespace brownout::tools {

std::filesystem::path resolve_shader_dir(const std::string& requested) {
  std::filesystem::path dir = requested;
  if (dir.empty()) {
    const char* env = std::getenv("BROWNOUT_SHADER_DIR");
    dir = (env && *env) ? env : BROWNOUT_DEFAULT_SHADER_DIR;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "dust.frag", ec))
    throw InputError("shaders: " + dir.string() +
                     ": no shaders there (give --shaders DIR or set BROWNOUT_SHADER_DIR)");
  return dir;
}

RenderJob::RenderJob(const Scene& scene, render::GlBackend backend,
                     const std::filesystem::path& shader_dir)
    : scene_(scene) {
  context_ = render::create_gl_context(backend);
  renderer_ = std::make_unique<render::FrameRenderer>(
      *context_, shader_dir, scene.camera.width, scene.camera.height,
      scene.terrain ? scene.terrain->loaded.get() : nullptr);
}

RenderJob::~RenderJob() = default;

render::Camera RenderJob::camera_at(int k) const {
  render::Camera cam = scene_.camera;
  if (scene_.cockpit_camera && scene_.flow) {
    // At the pilot's eye, looking along the nose, pitched by the camera's pitch.
    const physics::AircraftState s = scene_.flow->state_at(k / scene_.fps);
    const Eigen::Vector3d eye = s.position + s.world_from_body() * scene_.flow->aircraft.pilot_eye_body;
    render::Camera c = render::from_attitude(eye, s.heading, s.pitch + scene_.camera_pitch, s.roll);
    c.width = cam.width;
    c.height = cam.height;
    c.vertical_fov_rad = cam.vertical_fov_rad;
    c.near_m = cam.near_m;
    c.far_m = cam.far_m;
    cam = c;
  }
  return cam;
}

render::Image RenderJob::render_frame(int k) {
  if (!scene_.dust || !scene_.flow)
    return renderer_->render(camera_at(k), scene_.settings, scene_.clusters);
  // Physics-driven: simulate the flight up to t_k = k / fps, draw its clusters.
  if (!flight_) flight_ = std::make_unique<FlightJob>(scene_);
  flight_->advance_to(k / scene_.fps);
  std::vector<physics::Cluster> clusters = flight_->simulation().render_clusters();
  clusters.insert(clusters.end(), scene_.clusters.begin(), scene_.clusters.end());
  return renderer_->render(camera_at(k), scene_.settings, clusters);
}

}  // namespace brownout::tools
