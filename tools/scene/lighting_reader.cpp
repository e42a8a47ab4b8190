// The scene's lighting and sun (docs/scene-format.md).
#include <cmath>

#include "tools/scene/section_readers.h"
#include "tools/scene/value_limits.h"

namespace brownout::tools::scene_reader {
namespace {

Eigen::Vector3f direction_from(double azimuth_deg, double elevation_deg) {
  // Azimuth clockwise from north, like headings.
  const double az = azimuth_deg * kDegree, el = elevation_deg * kDegree;
  return Eigen::Vector3d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el))
      .cast<float>();
}

}  // namespace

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
    // Visual ranges on Earth reach a few hundred km (Rayleigh limit ~300 km).
    sky.require_range("haze_visual_range", s.haze_visual_range_m, 1.0, 1e6);
    sky.finish();
  }
  if (root.has("sun")) {
    YamlMap sun = root.map("sun");
    const double azimuth = sun.number("azimuth_deg", 180.0);
    const double elevation = sun.number("elevation_deg", 60.0);
    sun.require_range("elevation_deg", elevation, -90.0, 90.0);
    require_angle(sun, "azimuth_deg", azimuth);
    s.sun_direction = direction_from(azimuth, elevation);
    s.sun_color = sun.color("color", s.sun_color);
    s.sun_disc = sun.boolean("disc", s.sun_disc);
    sun.finish();
  }
}

}  // namespace brownout::tools::scene_reader
