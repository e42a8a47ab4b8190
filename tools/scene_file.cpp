// Scene file parsing and validation (docs/scene-format.md).
#include <cmath>
#include <numbers>

#include "tools/cluster_csv.h"
#include "tools/scene.h"
#include "tools/yaml_reader.h"

namespace brownout::tools {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void read_image(YamlMap& root, Scene& scene) {
  YamlMap image = root.map("image");
  const long width = image.integer("width");
  const long height = image.integer("height");
  validate_image_size(width, height, image.loc("width"), image.name("width"));
  image.finish();
  scene.camera.width = int(width);
  scene.camera.height = int(height);
}

void read_camera(YamlMap& root, Scene& scene) {
  YamlMap cam = root.map("camera");
  render::Camera& c = scene.camera;
  const Eigen::Vector3d position = cam.vector3("position");
  const bool by_target = cam.has("look_at");
  const bool by_attitude = cam.has("heading_deg") || cam.has("pitch_deg") || cam.has("roll_deg");
  if (by_target && by_attitude)
    cam.fail("look_at", "give either look_at or heading_deg/pitch_deg/roll_deg, not both");
  const int width = c.width, height = c.height;
  if (by_target) {
    const Eigen::Vector3d target = cam.vector3("look_at");
    if ((target - position).norm() < 1e-9) cam.fail("look_at", "must differ from position");
    c = render::look_at(position, target);
  } else {
    const double heading = cam.number("heading_deg", 0.0);
    const double pitch = cam.number("pitch_deg", 0.0);
    const double roll = cam.number("roll_deg", 0.0);
    cam.require_range("pitch_deg", pitch, -90.0, 90.0);
    c = render::from_attitude(position, heading * kDegree, pitch * kDegree, roll * kDegree);
  }
  c.width = width;
  c.height = height;
  const double fov = cam.number("vertical_fov_deg", 50.0);
  if (!(fov > 0.0 && fov < 179.0)) cam.fail("vertical_fov_deg", "must be in (0, 179) (got " + format_number(fov) + ")");
  c.vertical_fov_rad = fov * kDegree;
  c.near_m = cam.length_m("near", 0.25);
  c.far_m = cam.length_m("far", 20000.0);
  cam.require_positive("near", c.near_m);
  if (!(c.far_m > c.near_m))
    cam.fail("far", "must be greater than near (" + format_number(c.near_m) + " m)");
  cam.finish();
}

Eigen::Vector3f direction_from(double azimuth_deg, double elevation_deg) {
  // Azimuth clockwise from north, like headings.
  const double az = azimuth_deg * kDegree, el = elevation_deg * kDegree;
  return Eigen::Vector3d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el))
      .cast<float>();
}

void read_lighting(YamlMap& root, Scene& scene) {
  render::RenderSettings& s = scene.settings;
  const std::string mode = root.string("lighting", "lit");
  if (mode != "lit" && mode != "unlit") root.fail("lighting", "must be lit or unlit (got '" + mode + "')");
  s.lit = mode == "lit";
  if (root.has("sky")) {
    YamlMap sky = root.map("sky");
    s.background = sky.color("background", s.background);
    s.sky_zenith = sky.color("zenith", s.sky_zenith);
    s.sky_horizon = sky.color("horizon", s.sky_horizon);
    s.ambient = sky.color("ambient", s.ambient);
    s.haze_visual_range_m = float(sky.length_m("haze_visual_range", s.haze_visual_range_m));
    sky.require_positive("haze_visual_range", s.haze_visual_range_m);
    sky.finish();
  }
  if (root.has("sun")) {
    YamlMap sun = root.map("sun");
    const double azimuth = sun.number("azimuth_deg", 180.0);
    const double elevation = sun.number("elevation_deg", 60.0);
    sun.require_range("elevation_deg", elevation, -90.0, 90.0);
    s.sun_direction = direction_from(azimuth, elevation);
    s.sun_color = sun.color("color", s.sun_color);
    s.sun_disc = sun.boolean("disc", s.sun_disc);
    sun.finish();
  }
}

void read_terrain(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("terrain")) return;
  YamlMap t = root.map("terrain");
  TerrainSpec spec;
  spec.mesh = dir / t.string("mesh");
  spec.mesh_loc = t.loc("mesh");
  spec.options.up_axis = render::default_up_axis(spec.mesh);
  if (t.has("up_axis")) {
    const std::string axis = t.string("up_axis");
    if (axis != "z" && axis != "y") t.fail("up_axis", "must be z or y (got '" + axis + "')");
    spec.options.up_axis = axis == "y" ? render::UpAxis::kY : render::UpAxis::kZ;
  }
  spec.options.default_color = t.color("color", spec.options.default_color);
  t.finish();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.mesh, ec))
    t.fail("mesh", (std::filesystem::exists(spec.mesh, ec) ? "not a regular file: " : "file not found: ") +
                       spec.mesh.string());
  scene.terrain = spec;
}

void read_dust(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("dust")) return;
  YamlMap d = root.map("dust");
  render::RenderSettings& s = scene.settings;
  s.epsilon = float(d.number("epsilon", s.epsilon));
  if (!(s.epsilon > 0.0f && s.epsilon < 1.0f))
    d.fail("epsilon", "must be in (0, 1) (got " + format_number(s.epsilon) + ")");
  s.phase_g = float(d.number("phase_g", s.phase_g));
  if (!(s.phase_g > -1.0f && s.phase_g < 1.0f))
    d.fail("phase_g", "must be in (-1, 1) (got " + format_number(s.phase_g) + ")");
  const Eigen::Vector3f color = d.color("color", Eigen::Vector3f(0.62f, 0.52f, 0.40f));
  if (d.has("clusters")) {
    const std::filesystem::path csv = dir / d.string("clusters");
    std::error_code ec;
    if (!std::filesystem::exists(csv, ec)) d.fail("clusters", "file not found: " + csv.string());
    scene.clusters = read_cluster_csv(csv, color);
  }
  d.finish();
}

Scene build_scene(const YAML::Node& root_node, const std::string& label,
                  const std::filesystem::path& dir) {
  Scene scene;
  scene.file = label;
  YamlMap root(root_node, label, "");
  read_image(root, scene);
  if (root.has("frames")) {
    YamlMap f = root.map("frames");
    const long count = f.integer("count", 1);
    if (count < 1 || count > 10'000'000)
      f.fail("count", "must be in [1, 10000000] (got " + std::to_string(count) + ")");
    scene.frame_count = int(count);
    scene.fps = f.number("fps", 30.0);
    f.require_range("fps", scene.fps, 0.01, 1000.0);
    f.finish();
  }
  read_camera(root, scene);
  read_lighting(root, scene);
  read_terrain(root, scene, dir);
  read_dust(root, scene, dir);
  root.finish();
  return scene;
}

}  // namespace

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

Scene load_scene(const std::filesystem::path& file) {
  const YAML::Node root = YamlMap::load_file(file);
  return build_scene(root, file.string(), file.parent_path());
}

Scene parse_scene(const std::string& text, const std::string& file_label,
                  const std::filesystem::path& dir) {
  return build_scene(YamlMap::parse_text(text, file_label), file_label, dir);
}

}  // namespace brownout::tools
