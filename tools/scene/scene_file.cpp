// Scene file parsing and validation (docs/scene-format.md).
#include <cmath>

#include "tools/scene/value_limits.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools {
namespace {

using namespace scene_reader;

Scene build_scene(const YamlNode& root_node, const std::string& label,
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
    // The shutter as a film camera's rotary one: open for angle / 360 of
    // each frame (render/rotor_blur.h: what the blades turn through).
    const double shutter_angle = f.number("shutter_angle", 180.0);
    f.require_range("shutter_angle", shutter_angle, 0.0, 360.0);
    scene.settings.shutter_s = shutter_angle / 360.0 / scene.fps;
    f.finish();
  }
  read_camera(root, scene);
  read_lighting(root, scene);
  read_terrain(root, scene, dir);
  read_dust(root, scene, dir);
  read_flow(root, scene, dir);
  read_ground_cover(root, scene, dir);
  // The landing marking: at the landing point, along the aircraft's
  // heading where its flight ends (the approach's course).
  if (scene.terrain && scene.terrain->pad_marking && scene.dust) {
    render::RenderSettings& s = scene.settings;
    s.pad_marking = true;
    s.pad_centre = scene.dust->landing_point.head<2>().cast<float>();
    const double end = scene.flow->trajectory ? scene.flow->trajectory->end() : 0.0;
    const double heading = scene.flow->state_at(end).heading;  // clockwise from north (+y)
    s.pad_forward = Eigen::Vector2f(float(std::sin(heading)), float(std::cos(heading)));
  }
  // Frames far past the flight only re-simulate a parked aircraft (frame
  // 9,999,999 at 30 fps would re-run 333,333 s of physics).
  if (root.has("frames")) {
    const double last = (scene.frame_count - 1) / scene.fps;
    if (scene.flow && scene.flow->trajectory && last > scene.flow->trajectory->end() + kMaxFramesAfterFlight)
      root.fail("frames", "the last frame is at t = " + format_number(last) + " s, more than " +
                              format_number(kMaxFramesAfterFlight) + " s after the trajectory ends (t = " +
                              format_number(scene.flow->trajectory->end()) + " s)");
    if (scene.dust && scene.flow && last > kMaxFlightSeconds)
      root.fail("frames", "the last frame is at t = " + format_number(last) +
                              " s; the dust physics simulates at most 86400 s (a day)");
  }
  if (root.has("simulation") && !scene.dust) root.fail("simulation", "needs a ground_cover section");
  for (const ViewSpec& v : scene.views)
    if (v.kind != ViewKind::kFixed && !scene.flow)
      root.fail(scene.views_in_folders ? "views" : "camera", "an attached camera needs an aircraft section");
  if (!scene.compare.empty() && !scene.dust)
    root.fail("compare", "a comparison flies over ground cover: give a ground_cover section");
  if (root.has("overlay")) {
    YamlMap o = root.map("overlay");
    OverlayOptions opt;
    opt.time = o.boolean("time", opt.time);
    opt.radar_altitude = o.boolean("radar_altitude", opt.radar_altitude);
    opt.ground_speed = o.boolean("ground_speed", opt.ground_speed);
    opt.visibility = o.boolean("visibility", opt.visibility);
    opt.scale = o.number("scale", opt.scale);
    o.require_range("scale", opt.scale, 0.25, 4.0);
    o.finish();
    if (!scene.flow) root.fail("overlay", "needs an aircraft section (it reads the aircraft's altitude and speed)");
    scene.overlay = opt;
  }
  root.finish();
  if (scene.has_view)
    validate_render_memory(scene, root.loc(scene.views_in_folders ? "views" : "image"),
                           scene.views_in_folders ? "views" : "image");
  return scene;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file) {
  return build_scene(YamlMap::load_file(file), file.string(), file.parent_path());
}

Scene scene_from_yaml(const YamlNode& root, const std::string& label, const std::filesystem::path& dir) {
  return build_scene(root, label, dir);
}

Scene parse_scene(const std::string& text, const std::string& file_label,
                  const std::filesystem::path& dir) {
  return build_scene(YamlMap::parse_text(text, file_label), file_label, dir);
}

}  // namespace brownout::tools
