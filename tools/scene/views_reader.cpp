// The scene's image size and its views: camera, or views (docs/scene-format.md).
#include <algorithm>
#include <cctype>
#include <cmath>

#include "tools/job/comparison_frame.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools::scene_reader {
namespace {

ViewSpec read_view(YamlMap& cam, const Scene& scene) {
  ViewSpec view;
  render::Camera& c = view.camera;
  if (cam.has("attach")) {
    const std::string attach = cam.string("attach");
    if (attach == "cockpit") view.kind = ViewKind::kCockpit;
    else if (attach == "chase") view.kind = ViewKind::kChase;
    else if (attach == "observer") view.kind = ViewKind::kObserver;
    else cam.fail("attach", "must be cockpit, chase or observer (got '" + attach + "')");
  }
  const bool fixed = view.kind == ViewKind::kFixed;
  const bool by_target = cam.has("look_at");
  const bool by_attitude = cam.has("heading_deg") || cam.has("roll_deg") || (fixed && cam.has("pitch_deg"));
  if (!fixed && (by_target || cam.has("heading_deg") || cam.has("roll_deg")))
    cam.fail(by_target ? "look_at" : cam.has("heading_deg") ? "heading_deg" : "roll_deg",
             "an attached camera points itself (at the aircraft, or along its nose)");
  if ((fixed || view.kind == ViewKind::kObserver) && !cam.has("position"))
    cam.fail("position", "required key is missing");
  if ((view.kind == ViewKind::kCockpit || view.kind == ViewKind::kChase) && cam.has("position"))
    cam.fail("position", "a " + cam.string("attach") + " camera rides with the aircraft; remove this key");
  const Eigen::Vector3d position = cam.has("position") ? cam.length_vector3("position") : Eigen::Vector3d::Zero();
  require_coordinates(cam, "position", position);
  if (by_target && by_attitude)
    cam.fail("look_at", "give either look_at or heading_deg/pitch_deg/roll_deg, not both");
  if (fixed && by_target) {
    const Eigen::Vector3d target = cam.vector3("look_at");
    require_coordinates(cam, "look_at", target);
    if ((target - position).norm() < 1e-9) cam.fail("look_at", "must differ from position");
    c = render::look_at(position, target);
  } else if (fixed) {
    const double heading = cam.number("heading_deg", 0.0);
    const double pitch = cam.number("pitch_deg", 0.0);
    const double roll = cam.number("roll_deg", 0.0);
    cam.require_range("pitch_deg", pitch, -90.0, 90.0);
    require_angle(cam, "heading_deg", heading);
    require_angle(cam, "roll_deg", roll);
    c = render::from_attitude(position, heading * kDegree, pitch * kDegree, roll * kDegree);
  } else if (view.kind == ViewKind::kCockpit) {
    view.pitch = cam.number("pitch_deg", 0.0) * kDegree;
    cam.require_range("pitch_deg", view.pitch / kDegree, -90.0, 90.0);
  } else if (cam.has("pitch_deg")) {
    cam.fail("pitch_deg", "only a cockpit or fixed camera takes pitch_deg");
  }
  if (view.kind == ViewKind::kChase) {
    view.chase_distance = cam.length_m("distance", view.chase_distance);
    cam.require_range("distance", view.chase_distance, 1.0, 5000.0);
    view.chase_height = cam.length_m("height", view.chase_height);
    cam.require_range("height", view.chase_height, -100.0, 5000.0);
  }
  view.observer = position;
  view.show_aircraft = cam.boolean("show_aircraft", view.kind != ViewKind::kCockpit);
  view.cockpit_frame = cam.boolean("cockpit_frame", view.kind == ViewKind::kCockpit);
  if (view.cockpit_frame && view.kind != ViewKind::kCockpit)
    cam.fail("cockpit_frame", "only a cockpit view (attach: cockpit) has a cockpit frame");
  // Another view's aircraft casts its shadow when drawn (show_aircraft).
  if (cam.has("own_shadow") && view.kind != ViewKind::kCockpit)
    cam.fail("own_shadow", "only a cockpit view (attach: cockpit) has an own shadow; elsewhere show_aircraft says it");
  view.own_shadow = cam.boolean("own_shadow", true);
  c.width = scene.camera.width;
  c.height = scene.camera.height;
  // Default 100 degrees across in the cockpit (an over-nose view), else 50 up and down.
  const double aspect = double(c.width) / double(c.height);
  const double cockpit_vfov = 2 * std::atan(std::tan(50 * kDegree) / aspect) / kDegree;
  const double fov = cam.number("vertical_fov_deg", view.kind == ViewKind::kCockpit ? cockpit_vfov : 50.0);
  if (!(fov > 0.0 && fov < 179.0)) cam.fail("vertical_fov_deg", "must be in (0, 179) (got " + format_number(fov) + ")");
  c.vertical_fov_rad = fov * kDegree;
  c.near_m = cam.length_m("near", 0.25);
  c.far_m = cam.length_m("far", 20000.0);
  cam.require_positive("near", c.near_m);
  // Float depth: near at most 10 km, far at most 10,000 km.
  if (c.near_m > 1e4) cam.fail("near", "must be at most 10 km (got " + format_number(c.near_m) + " m)");
  if (!(c.far_m > c.near_m))
    cam.fail("far", "must be greater than near (" + format_number(c.near_m) + " m)");
  if (c.far_m > 1e7) cam.fail("far", "must be at most 10,000 km (got " + format_number(c.far_m) + " m)");
  return view;
}

}  // namespace

void read_image(YamlMap& root, Scene& scene) {
  if (!root.has("image")) return;
  YamlMap image = root.map("image");
  const long width = image.integer("width");
  const long height = image.integer("height");
  validate_image_size(width, height, image.loc("width"), image.name("width"));
  // Surfaces' samples a pixel in lit frames (render/multisample_resolve.h).
  const long samples = image.integer("samples", scene.settings.samples);
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8)
    image.fail("samples", "must be 1, 2, 4 or 8 (got " + std::to_string(samples) + ")");
  scene.settings.samples = int(samples);
  image.finish();
  scene.camera.width = int(width);
  scene.camera.height = int(height);
}

void read_camera(YamlMap& root, Scene& scene) {
  if (!root.has("camera") && !root.has("views")) return;
  if (root.has("camera") && root.has("views")) root.fail("views", "give either camera or views, not both");
  const std::string key = root.has("camera") ? "camera" : "views";
  if (!root.has("image")) root.fail(key, "a camera needs an image section (width, height)");
  scene.has_view = true;
  if (root.has("camera")) {
    YamlMap cam = root.map("camera");
    scene.views.push_back(read_view(cam, scene));
    cam.finish();
  } else {
    std::vector<YamlMap> list = root.list_of_maps("views");
    if (list.empty() || list.size() > 16) root.fail("views", "give 1 to 16 views");
    scene.views_in_folders = true;
    for (YamlMap& v : list) {
      const std::string name = v.string("name");
      const bool plain = !name.empty() && name.size() <= 64 &&
                         std::all_of(name.begin(), name.end(), [](char ch) {
                           return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
                         });
      if (!plain) v.fail("name", "must be a folder name: letters, digits, _ and - (got '" + name + "')");
      for (const ViewSpec& other : scene.views)
        if (other.name == name) v.fail("name", "two views are called '" + name + "'");
      ViewSpec view = read_view(v, scene);
      view.name = name;
      v.finish();
      scene.views.push_back(view);
    }
  }
  scene.camera = scene.views.front().camera;
}

}  // namespace brownout::tools::scene_reader

namespace brownout::tools {

void validate_image_size(long width, long height, const FileLoc& where, const std::string& key) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError(where, key,
                     "image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " must be between 1 and " + std::to_string(kMaxImageSide) + " a side");
  if (width * height > kMaxImagePixels)
    throw InputError(where, key,
                     "image " + std::to_string(width) + "x" + std::to_string(height) +
                         " would need about " +
                         std::to_string(width * height * kBytesPerPixel >> 20) +
                         " MiB of render targets (limit " +
                         std::to_string(kMaxImagePixels * kBytesPerPixel >> 20) + " MiB)");
}

long long estimate_render_bytes(const Scene& scene) {
  const long long w = scene.camera.width, h = scene.camera.height;
  // The render targets (one set, reused by every view), then one finished
  // frame a view held until all views of the frame are written: a
  // comparison frame is two panels wide over the strip.
  const long long frame_pixels =
      scene.compare.empty() ? w * h : 2 * w * (h + comparison_strip_height(int(h)));
  const long long views = std::max<long long>(1, (long long)scene.views.size());
  return render_target_bytes(w, h, scene.settings) + views * frame_pixels * 4;
}

long long render_target_bytes(long long width, long long height, const render::RenderSettings& settings) {
  // Multisampled surfaces: colour, distance and depth at each sample; a
  // GL may give more than asked (llvmpipe gives 4 for 2).
  const long long samples = settings.lit && settings.samples > 1 ? std::max(settings.samples, 4) : 0;
  return width * height * (kBytesPerPixel + kBytesPerSample * samples);
}

void validate_render_memory(const Scene& scene, const FileLoc& where, const std::string& key) {
  const long long bytes = estimate_render_bytes(scene);
  if (bytes <= kMaxRenderBytes) return;
  const long long w = scene.camera.width, h = scene.camera.height;
  const long long samples_bytes = render_target_bytes(w, h, scene.settings) - w * h * kBytesPerPixel;
  throw InputError(where, key,
                   std::to_string(std::max<size_t>(1, scene.views.size())) + " view(s) of " + std::to_string(w) +
                       "x" + std::to_string(h) + (scene.compare.empty() ? "" : " compared side by side") +
                       " would need about " + std::to_string(bytes >> 20) +
                       " MiB of render targets and frames (limit " + std::to_string(kMaxRenderBytes >> 20) +
                       " MiB)" +
                       (samples_bytes > 0 ? "; image.samples: 1 would save " + std::to_string(samples_bytes >> 20) +
                                                " MiB"
                                          : std::string()));
}

}  // namespace brownout::tools
