// The C API's off-screen renderer: a frame into the caller's RGBA buffer
// (capi/brownout.h).
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "capi/handles.h"
#include "capi/status.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "tools/job/render_job.h"
#include "tools/scene/drawn_terrain.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

using namespace brownout;
using capi::require_argument;
using capi::require_pointer;

namespace {

Eigen::Vector3d vector3(const double v[3]) { return {v[0], v[1], v[2]}; }

// The camera the renderer draws with, refused (naming the field) when it
// cannot be one.
render::Camera checked_camera(const brownout_camera& c, int width, int height,
                              const char* function) {
  const Eigen::Vector3d eye = vector3(c.position), target = vector3(c.look_at);
  require_argument(eye.allFinite() && eye.cwiseAbs().maxCoeff() <= tools::kMaxCoordinate, function,
                   "camera->position: must be finite and within " +
                       tools::format_number(tools::kMaxCoordinate) + " m of the origin");
  require_argument(target.allFinite() && target.cwiseAbs().maxCoeff() <= tools::kMaxCoordinate,
                   function,
                   "camera->look_at: must be finite and within " +
                       tools::format_number(tools::kMaxCoordinate) + " m of the origin");
  require_argument((target - eye).norm() > 1e-6, function,
                   "camera->look_at: must differ from camera->position");
  require_argument(c.vertical_fov_rad > 0 && c.vertical_fov_rad < std::numbers::pi, function,
                   "camera->vertical_fov_rad: must be between 0 and pi (got " +
                       tools::format_number(c.vertical_fov_rad) + ")");
  render::Camera camera = render::look_at(eye, target);
  camera.vertical_fov_rad = c.vertical_fov_rad;
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace

extern "C" {

brownout_status brownout_renderer_create(const brownout_model* model, int width, int height,
                                         const char* gl_backend, brownout_renderer** renderer) {
  static const char* kFunction = "brownout_renderer_create";
  return capi::guarded(kFunction, [&] {
    require_pointer(renderer, kFunction, "renderer");
    *renderer = nullptr;
    require_pointer(model, kFunction, "model");
    // The scene file's image limits (tools/scene/scene.h): beyond them the render
    // targets alone would need gigabytes.
    require_argument(
        width >= 1 && height >= 1 && width <= tools::kMaxImageSide &&
            height <= tools::kMaxImageSide && (long long)width * height <= tools::kMaxImagePixels,
        kFunction,
        "width x height: must be 1 to " + std::to_string(tools::kMaxImageSide) +
            " each and at most " + std::to_string(tools::kMaxImagePixels) + " pixels (got " +
            std::to_string(width) + " x " + std::to_string(height) + ")");
    render::GlBackend backend = render::GlBackend::kOsmesa;
    require_argument(!gl_backend || render::parse_gl_backend(gl_backend, &backend), kFunction,
                     "gl_backend: must be \"osmesa\", \"egl\" or NULL (got \"" +
                         std::string(gl_backend ? gl_backend : "") + "\")");
    auto r = std::make_unique<brownout_renderer>();
    r->model = model->data;
    r->width = width;
    r->height = height;
    const tools::Scene* scene = r->model->scene.get();
    const render::RenderSettings settings = scene ? scene->settings : render::RenderSettings{};
    const long long bytes = tools::render_target_bytes(width, height, settings);
    require_argument(bytes <= tools::kMaxRenderBytes, kFunction,
                     "width x height: " + std::to_string(width) + " x " + std::to_string(height) +
                         " would need about " + std::to_string(bytes >> 20) + " MiB of render targets (limit " +
                         std::to_string(tools::kMaxRenderBytes >> 20) + " MiB; the scene's image.samples: 1 " +
                         "takes the least)");
    // The renderer's resources are made in its own context; a shader folder
    // without the shaders is the host's installation problem (SystemError).
    r->context = render::create_gl_context(backend);
    std::filesystem::path shaders;
    try {
      shaders = tools::resolve_shader_dir("");
    } catch (const InputError& e) {
      throw SystemError(e.what());
    }
    r->frames = std::make_unique<render::FrameRenderer>(
        *r->context, shaders, width, height,
        scene ? tools::drawn_terrain(*scene).get() : nullptr);  // with its ground objects, as `render` draws it
    if (scene) r->frames->set_terrain_relief(tools::shadow_relief(*scene));  // its hills' shadow
    r->frames->prepare(settings);  // a GL short of image.samples fails here, not at the first frame
    r->aircraft_id = r->frames->add_aircraft(
        r->model->aircraft, r->model->airframe, scene && scene->flow ? scene->flow->model.get() : nullptr);
    *renderer = r.release();
  });
}

brownout_status brownout_renderer_destroy(brownout_renderer* renderer) {
  return capi::guarded("brownout_renderer_destroy", [&] {
    // Its GL objects are deleted in its own context, whichever is current
    // (and the handle is freed even when the context cannot be made current).
    const std::unique_ptr<brownout_renderer> owned(renderer);
    if (owned) owned->context->make_current();
  });
}

brownout_status brownout_render(brownout_renderer* renderer, const brownout_state* state,
                                const brownout_pose* aircraft, const brownout_camera* camera,
                                unsigned char* rgba, size_t rgba_size) {
  static const char* kFunction = "brownout_render";
  return capi::guarded(kFunction, [&] {
    require_pointer(renderer, kFunction, "renderer");
    require_pointer(camera, kFunction, "camera");
    require_pointer(rgba, kFunction, "rgba");
    const size_t needed = size_t(renderer->width) * size_t(renderer->height) * 4;
    if (rgba_size < needed)
      throw capi::ArgumentError{BROWNOUT_ERROR_BUFFER_TOO_SMALL,
                                std::string(kFunction) + ": rgba_size " +
                                    std::to_string(rgba_size) + " bytes is less than the " +
                                    std::to_string(needed) + " of a " +
                                    std::to_string(renderer->width) + " x " +
                                    std::to_string(renderer->height) + " RGBA frame"};
    const render::Camera view =
        checked_camera(*camera, renderer->width, renderer->height, kFunction);
    // The dust: the state's clusters and the scene's own.
    const tools::Scene* scene = renderer->model->scene.get();
    std::vector<physics::Cluster> clusters;
    if (state) clusters = state->simulation.render_clusters();
    if (scene) clusters.insert(clusters.end(), scene->clusters.begin(), scene->clusters.end());
    std::vector<render::AircraftPose> poses;
    if (aircraft) {
      physics::AircraftState s;
      s.position = vector3(aircraft->position);
      s.heading = aircraft->heading_rad;
      s.pitch = aircraft->pitch_rad;
      s.roll = aircraft->roll_rad;
      require_argument(
          s.position.allFinite() && s.position.cwiseAbs().maxCoeff() <= tools::kMaxCoordinate &&
              std::isfinite(s.heading) && std::isfinite(s.pitch) && std::isfinite(s.roll),
          kFunction,
          "aircraft: position and attitude must be finite, within " +
              tools::format_number(tools::kMaxCoordinate) + " m of the origin");
      // The blades where they are at the state's time (none: at t = 0).
      poses.push_back({renderer->aircraft_id, s, state ? state->simulation.time() : 0.0});
    }
    renderer->context->make_current();
    const render::RenderSettings settings = scene ? scene->settings : render::RenderSettings{};
    const render::Image image = renderer->frames->render(view, settings, clusters, poses);
    std::memcpy(rgba, image.rgba.data(), needed);
  });
}

}  // extern "C"
