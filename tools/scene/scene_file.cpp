// Scene file parsing and validation (docs/scene-format.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <variant>

#include "physics/entrainment.h"
#include "physics/manoeuvre.h"
#include "render/input_file.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/cluster_csv.h"
#include "tools/job/comparison_frame.h"
#include "tools/scene/data_dirs.h"
#include "tools/scene/ground_cover_file.h"
#include "tools/scene/trajectory_csv.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/wind_table.h"
#include "tools/scene/scene.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kMaxFlightSeconds = 86400.0;  // trajectories span at most a day

// A file named by `key` must be there and be a regular file.
void require_file(const YamlMap& m, const std::string& key, const std::filesystem::path& path) {
  if (const std::string why = render::unreadable_reason(path); !why.empty()) m.fail(key, why + ": " + path.string());
}

// `key`: z or y, else the default of the mesh's file type.
render::UpAxis read_up_axis(YamlMap& m, const std::string& key, const std::filesystem::path& mesh) {
  if (!m.has(key)) return render::default_up_axis(mesh);
  const std::string axis = m.string(key);
  if (axis != "z" && axis != "y") m.fail(key, "must be z or y (got '" + axis + "')");
  return axis == "y" ? render::UpAxis::kY : render::UpAxis::kZ;
}

// Reads the mesh `key` names; its own problems are reported at the key.
std::shared_ptr<const render::TriangleMesh> load_mesh_at(const YamlMap& m, const std::string& key,
                                                        const std::filesystem::path& path,
                                                        const render::MeshLoadOptions& options) {
  try {
    return std::make_shared<const render::TriangleMesh>(render::load_mesh(path, options));
  } catch (const InputError& e) {
    throw InputError(m.loc(key), m.name(key), e.what());
  }
}

void read_image(YamlMap& root, Scene& scene) {
  if (!root.has("image")) return;
  YamlMap image = root.map("image");
  const long width = image.integer("width");
  const long height = image.integer("height");
  validate_image_size(width, height, image.loc("width"), image.name("width"));
  image.finish();
  scene.camera.width = int(width);
  scene.camera.height = int(height);
}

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

void read_terrain(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("terrain")) return;
  YamlMap t = root.map("terrain");
  TerrainSpec spec;
  spec.mesh = dir / t.string("mesh");
  spec.options.up_axis = read_up_axis(t, "up_axis", spec.mesh);
  spec.options.default_color = t.color("color", spec.options.default_color);
  spec.pad_marking = t.boolean("pad_marking", spec.pad_marking);
  t.finish();
  require_file(t, "mesh", spec.mesh);
  // Read once here: the physics casts rays against it, the renderer draws it.
  spec.loaded = load_mesh_at(t, "mesh", spec.mesh, spec.options);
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
  s.exact_dust = d.boolean("exact", s.exact_dust);
  const Eigen::Vector3f color = d.color("color", Eigen::Vector3f(0.62f, 0.52f, 0.40f));
  if (d.has("clusters")) {
    const std::filesystem::path csv = dir / d.string("clusters");
    if (const std::string why = render::unreadable_reason(csv); !why.empty() && why != "not a regular file")
      d.fail("clusters", why + ": " + csv.string());
    try {
      scene.clusters = read_cluster_csv(csv, color);
    } catch (const InputError& err) {
      throw InputError(d.loc("clusters"), d.name("clusters"), err.what());
    }
  }
  d.finish();
}

// Why the aircraft at `s` is not above the ground (wheels below it by more
// than 1 cm, or a rotor hub at or below it), or null.
const char* below_ground(const FlowScene& flow, const physics::AircraftState& s) {
  if (flow.terrain && !flow.terrain->height_at(s.position.x(), s.position.y()))
    return "the aircraft is off the terrain mesh";
  if (s.position.z() < flow.ground_below(s.position) - 0.01) return "the aircraft is below the ground";
  const Eigen::Matrix3d w = s.world_from_body();
  for (const auto& r : flow.aircraft.rotors) {
    const Eigen::Vector3d hub = s.position + w * r.hub_body;
    if (hub.z() <= flow.ground_below(hub)) return "a rotor hub is at or below the ground";
  }
  return nullptr;
}

physics::Manoeuvre read_manoeuvre(YamlMap& m, const FlowScene& flow) {
  const std::string kind = m.string("manoeuvre");
  if (kind == "approach") {
    physics::Approach a;
    const Eigen::Vector3d td = m.length_vector3("touchdown");
    require_coordinates(m, "touchdown", td);
    a.touchdown = td;
    // The touchdown point is on the ground: its height is the terrain's.
    a.touchdown.z() = flow.terrain ? flow.terrain->height_at(td.x(), td.y()).value_or(flow.ground_height)
                                   : flow.ground_height;
    if (flow.terrain && !flow.terrain->height_at(td.x(), td.y()))
      m.fail("touchdown", "is off the terrain mesh");
    a.course = m.number("course_deg", 0.0) * kDegree;
    require_angle(m, "course_deg", a.course / kDegree);
    a.glide_slope = m.number("glide_slope_deg", a.glide_slope / kDegree) * kDegree;
    m.require_range("glide_slope_deg", a.glide_slope / kDegree, 1.0, 45.0);
    a.initial_speed = m.speed_mps("initial_speed", a.initial_speed);
    m.require_positive("initial_speed", a.initial_speed);
    m.require_range("initial_speed", a.initial_speed, 0.0, kMaxFlightSpeed);
    a.initial_height = m.length_m("initial_height", a.initial_height);
    m.require_range("initial_height", a.initial_height, 0.0, kMaxHeight);
    a.deceleration = m.number("deceleration", 0.0);
    if (!(a.deceleration >= 0)) m.fail("deceleration", "must be >= 0 m/s^2 (0: constant all the way)");
    if (a.deceleration > kMaxAcceleration)
      m.fail("deceleration", "must be at most " + format_number(kMaxAcceleration) + " m/s^2 (got " +
                                 format_number(a.deceleration) + ")");
    a.flare_height = m.length_m("flare_height", a.flare_height);
    if (!(a.flare_height >= 0)) m.fail("flare_height", "must be >= 0");
    if (!(a.initial_height > a.flare_height)) m.fail("initial_height", "must be above flare_height");
    a.hover_time = m.number("hover_time", a.hover_time);
    if (!(a.hover_time >= 0)) m.fail("hover_time", "must be >= 0 s");
    m.require_range("hover_time", a.hover_time, 0.0, kMaxFlightSeconds);
    a.descent_rate = m.speed_mps("descent_rate", a.descent_rate);
    m.require_positive("descent_rate", a.descent_rate);
    m.require_range("descent_rate", a.descent_rate, 0.0, kMaxVerticalSpeed);
    const double length = (a.initial_height - a.flare_height) / std::sin(a.glide_slope);
    if (a.deceleration > 0 && a.initial_speed * a.initial_speed / (2 * a.deceleration) > length)
      m.fail("deceleration", "cannot stop from " + format_number(a.initial_speed) + " m/s on the " +
                                 format_number(length) + " m glide path (needs at least " +
                                 format_number(a.initial_speed * a.initial_speed / (2 * length)) + " m/s^2)");
    m.finish();
    return a;
  }
  if (kind == "vertical_descent") {
    physics::VerticalDescent d;
    d.to_height = m.length_m("to_height", 0.0);
    if (!(d.to_height >= 0)) m.fail("to_height", "must be >= 0");
    m.require_range("to_height", d.to_height, 0.0, kMaxHeight);
    d.rate = m.speed_mps("rate", d.rate);
    m.require_positive("rate", d.rate);
    m.require_range("rate", d.rate, 0.0, kMaxVerticalSpeed);
    m.finish();
    return d;
  }
  if (kind == "hover") {
    physics::Hover h;
    h.duration = m.number("duration");
    m.require_range("duration", h.duration, 1e-3, kMaxFlightSeconds);
    m.finish();
    return h;
  }
  if (kind == "hover_taxi") {
    physics::HoverTaxi x;
    const Eigen::Vector3d to = m.length_vector3("to");
    require_coordinates(m, "to", to);
    x.to = to.head<2>();
    x.speed = m.speed_mps("speed", x.speed);
    m.require_positive("speed", x.speed);
    m.require_range("speed", x.speed, 0.0, kMaxFlightSpeed);
    m.finish();
    return x;
  }
  if (kind == "take_off") {
    physics::TakeOff o;
    o.hover_height = m.length_m("hover_height", o.hover_height);
    m.require_positive("hover_height", o.hover_height);
    m.require_range("hover_height", o.hover_height, 0.0, kMaxHeight);
    o.climb_rate = m.speed_mps("climb_rate", o.climb_rate);
    m.require_positive("climb_rate", o.climb_rate);
    m.require_range("climb_rate", o.climb_rate, 0.0, kMaxVerticalSpeed);
    o.speed = m.speed_mps("speed", o.speed);
    m.require_positive("speed", o.speed);
    m.require_range("speed", o.speed, 0.0, kMaxFlightSpeed);
    o.acceleration = m.number("acceleration", o.acceleration);
    m.require_range("acceleration", o.acceleration, 0.05, 5.0);
    o.climb_angle = m.number("climb_angle_deg", o.climb_angle / kDegree) * kDegree;
    m.require_range("climb_angle_deg", o.climb_angle / kDegree, 0.0, 80.0);
    m.finish();
    return o;
  }
  m.fail("manoeuvre", "unknown manoeuvre '" + kind +
                          "' (known: approach, vertical_descent, hover, hover_taxi, take_off)");
}

void read_trajectory(YamlMap& root, YamlMap& aircraft, FlowScene& flow, const std::filesystem::path& dir,
                     double trim_pitch, bool heading_given) {
  YamlMap tr = root.map("trajectory");
  std::vector<physics::Keyframe> frames;
  const int sources = int(tr.has("csv")) + int(tr.has("keyframes")) + int(tr.has("manoeuvres"));
  if (sources != 1) tr.fail("keyframes", "give one of keyframes, csv or manoeuvres");
  const std::string source = tr.has("csv") ? "csv" : tr.has("keyframes") ? "keyframes" : "manoeuvres";
  physics::AttitudeOptions attitude;
  attitude.trim_pitch = trim_pitch;
  if (heading_given) attitude.initial_heading = flow.state.heading;
  if (tr.has("csv")) {
    const std::filesystem::path csv = dir / tr.string("csv");
    require_file(tr, "csv", csv);
    try {
      frames = read_trajectory_csv(csv);
    } catch (const InputError& err) {
      throw InputError(tr.loc("csv"), tr.name("csv"), err.what());
    }
  } else if (tr.has("keyframes")) {
    std::vector<YamlMap> keys = tr.list_of_maps("keyframes");
    if (keys.size() < 2) tr.fail("keyframes", "needs at least two keyframes");
    for (size_t i = 0; i < keys.size(); ++i) {
      physics::Keyframe k;
      k.t = keys[i].number("t");
      if (!frames.empty() && !(k.t > frames.back().t))
        keys[i].fail("t", "keyframe times must increase strictly (" + format_number(k.t) +
                              " after " + format_number(frames.back().t) + ")");
      k.position = keys[i].length_vector3("position");
      require_coordinates(keys[i], "position", k.position);
      if (!frames.empty()) {
        const double speed = (k.position - frames.back().position).norm() / (k.t - frames.back().t);
        if (!(speed <= kMaxFlightSpeed))
          keys[i].fail("position", "the aircraft would fly " + format_number(speed) +
                                       " m/s from the keyframe before; at most " + format_number(kMaxFlightSpeed) +
                                       " m/s");
      }
      if (keys[i].has("heading_deg")) k.heading = keys[i].number("heading_deg") * kDegree;
      if (keys[i].has("heading_deg")) require_angle(keys[i], "heading_deg", *k.heading / kDegree);
      if (keys[i].has("pitch_deg")) k.pitch = keys[i].number("pitch_deg") * kDegree;
      if (keys[i].has("roll_deg")) k.roll = keys[i].number("roll_deg") * kDegree;
      if (keys[i].has("pitch_deg")) keys[i].require_range("pitch_deg", *k.pitch / kDegree, -60, 60);
      if (keys[i].has("roll_deg")) keys[i].require_range("roll_deg", *k.roll / kDegree, -60, 60);
      // The trajectory may not go through the ground at a keyframe.
      physics::AircraftState at;
      at.position = k.position;
      at.heading = k.heading.value_or(0.0);
      at.pitch = k.pitch.value_or(trim_pitch);
      at.roll = k.roll.value_or(0.0);
      if (const char* why = below_ground(flow, at))
        keys[i].fail("position", std::string(why) + " here (ground at " +
                                     format_number(flow.ground_below(k.position)) + " m)");
      keys[i].finish();
      frames.push_back(k);
    }
  } else {
    std::vector<YamlMap> items = tr.list_of_maps("manoeuvres");
    if (items.empty()) tr.fail("manoeuvres", "needs at least one manoeuvre");
    std::vector<physics::Manoeuvre> list;
    for (size_t i = 0; i < items.size(); ++i) {
      list.push_back(read_manoeuvre(items[i], flow));
      if (i > 0 && std::holds_alternative<physics::Approach>(list.back()))
        items[i].fail("manoeuvre", "an approach starts the flight (it sets its own start point); put it first");
    }
    const bool approach_first = std::holds_alternative<physics::Approach>(list.front());
    if (approach_first && aircraft.has("position"))
      aircraft.fail("position", "the approach sets where the flight starts; remove this key");
    if (!approach_first && !aircraft.has("position"))
      aircraft.fail("position", "required: where the manoeuvres start");
    physics::FlightStart start{flow.state.position, flow.state.heading, flow.ground_below(flow.state.position)};
    try {
      physics::ManoeuvreFlight f = physics::fly_manoeuvres(list, start);
      frames = std::move(f.keys);
      if (!heading_given) attitude.initial_heading = f.initial_heading;
    } catch (const std::invalid_argument& e) {
      tr.fail("manoeuvres", e.what());
    }
  }
  if ((tr.has("keyframes") || tr.has("csv")) && aircraft.has("position"))
    aircraft.fail("position", "the trajectory sets where the aircraft is; remove this key");
  tr.finish();
  // A day at most: longer is surely a unit slip (ms for s), and the checks
  // below sample every 0.1 s.
  if (frames.back().t - frames.front().t > kMaxFlightSeconds || std::abs(frames.front().t) > kMaxFlightSeconds)
    tr.fail(source, "the flight spans t = " + format_number(frames.front().t) + " to " +
                        format_number(frames.back().t) + " s; at most 86400 s (a day), starting within a day of 0");
  flow.trajectory.emplace(std::move(frames), attitude);
  flow.state = flow.trajectory->state_at(flow.trajectory->start());
  // Fly it through at 10 Hz (and every keyframe): never below the ground,
  // never off the terrain mesh.
  const physics::Trajectory& path = *flow.trajectory;
  std::vector<double> times;
  for (double t = path.start(); t < path.end(); t += 0.1) times.push_back(t);
  for (const physics::Keyframe& k : path.keyframes()) times.push_back(k.t);
  std::sort(times.begin(), times.end());
  for (double t : times)
    if (const char* why = below_ground(flow, path.state_at(t)))
      throw InputError(tr.loc(source), tr.name(source),
                       std::string(why) + " at t = " + format_number(t) + " s");
}

// aircraft.model: a mesh file (any assimp format), axes x forward, y left,
// z up (y up for glTF unless model_up_axis says), origin at the wheels.
std::shared_ptr<const render::TriangleMesh> read_aircraft_model(YamlMap& a, const std::filesystem::path& dir) {
  if (!a.has("model")) {
    if (a.has("model_up_axis")) a.fail("model_up_axis", "needs a model");
    return nullptr;
  }
  const std::filesystem::path path = dir / a.string("model");
  render::MeshLoadOptions options;
  options.up_axis = read_up_axis(a, "model_up_axis", path);
  options.default_color = Eigen::Vector3f(0.13f, 0.15f, 0.10f);
  require_file(a, "model", path);
  return load_mesh_at(a, "model", path, options);
}

// The aircraft itself (preset or definition) and its weight.
void read_aircraft_identity(YamlMap& a, physics::AircraftSpec* spec, double* mass_kg) {
  if (a.has("preset") == a.has("definition"))
    a.fail("preset", "give either preset (a name) or definition (inline), not both or neither");
  if (a.has("preset")) {
    *spec = load_aircraft_preset(a.string("preset"), default_assets_dir(), a.loc("preset"), a.name("preset"));
  } else {
    YamlMap d = a.map("definition");
    *spec = read_aircraft(d);
  }
  *mass_kg = a.mass_kg("weight", spec->max_gross_weight_kg);
  a.require_positive("weight", *mass_kg);
  if (*mass_kg > kMaxMassKg)
    a.fail("weight", "must be at most " + format_number(kMaxMassKg) + " kg (got " + format_number(*mass_kg) + ")");
}

void read_flow(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  const bool comparing = root.has("compare");
  if (comparing && root.has("aircraft"))
    root.fail("compare", "give either aircraft or compare (two aircraft), not both");
  if (!root.has("aircraft") && !comparing) {
    for (const char* key : {"wind", "wake", "external_flow", "ground", "trajectory"})
      if (root.has(key)) root.fail(key, "needs an aircraft section");
    return;
  }
  FlowScene flow;
  std::vector<YamlMap> entries;
  if (comparing) {
    entries = root.list_of_maps("compare");
    if (entries.size() != 2) root.fail("compare", "name exactly two aircraft (got " + std::to_string(entries.size()) + ")");
    if (!root.has("trajectory")) root.fail("compare", "a comparison flies both aircraft along one trajectory: give a trajectory");
  } else {
    entries.push_back(root.map("aircraft"));
  }
  YamlMap& a = entries.front();
  read_aircraft_identity(a, &flow.aircraft, &flow.mass_kg);
  flow.model = read_aircraft_model(a, dir);
  if (comparing) {
    // The second aircraft: who and how heavy; it flies the first's trajectory.
    YamlMap& b = entries[1];
    CompareEntry second;
    read_aircraft_identity(b, &second.aircraft, &second.mass_kg);
    second.model = read_aircraft_model(b, dir);
    second.label = b.string("label", second.aircraft.name);
    if (b.has("offset")) {
      second.offset = b.length_vector3("offset");
      require_coordinates(b, "offset", second.offset);
      if (second.offset.z() != 0.0)
        b.fail("offset", "moves the flight sideways: its z must be 0 (the terrain sets the height)");
    }
    b.finish();
    CompareEntry first{flow.aircraft, flow.mass_kg, a.string("label", flow.aircraft.name), flow.model};
    scene.compare = {first, second};
  }
  const bool has_trajectory = root.has("trajectory");
  if (!has_trajectory || a.has("position")) flow.state.position = a.length_vector3("position");
  require_coordinates(a, "position", flow.state.position);
  flow.state.heading = a.number("heading_deg", 0.0) * kDegree;
  require_angle(a, "heading_deg", flow.state.heading / kDegree);
  const bool heading_given = a.has("heading_deg");
  // Hover trim: by default the nose comes up by the shaft's forward tilt so
  // the disk is level.
  double tilt = 0;
  for (const auto& r : flow.aircraft.rotors) tilt += r.shaft_tilt_forward / flow.aircraft.rotors.size();
  flow.state.pitch = a.number("pitch_deg", tilt / kDegree) * kDegree;
  flow.state.roll = a.number("roll_deg", 0.0) * kDegree;
  a.require_range("pitch_deg", flow.state.pitch / kDegree, -60, 60);
  a.require_range("roll_deg", flow.state.roll / kDegree, -60, 60);

  if (root.has("ground")) {
    YamlMap g = root.map("ground");
    flow.ground_height = g.length_m("height", 0.0);
    g.require_range("height", flow.ground_height, -kMaxCoordinate, kMaxCoordinate);
    g.finish();
  }
  if (scene.terrain)
    flow.terrain = std::make_shared<const physics::TerrainRaycast>(scene.terrain->loaded->positions,
                                                                   scene.terrain->loaded->indices);
  // No rotor may start at or below the ground.
  if (!has_trajectory) {
    if (const char* why = below_ground(flow, flow.state))
      a.fail("position", std::string(why) + " (ground at " +
                             format_number(flow.ground_below(flow.state.position)) + " m)");
  }

  if (root.has("wind")) {
    YamlMap wnd = root.map("wind");
    flow.wind.speed = wnd.speed_mps("speed");
    if (flow.wind.speed < 0) wnd.fail("speed", "must be >= 0 (got " + format_number(flow.wind.speed) + ")");
    if (flow.wind.speed > kMaxWindSpeed)
      wnd.fail("speed", "must be at most " + format_number(kMaxWindSpeed) + " m/s (got " +
                            format_number(flow.wind.speed) + ")");
    flow.wind.from_rad = wnd.number("from_deg", 270.0) * kDegree;
    require_angle(wnd, "from_deg", flow.wind.from_rad / kDegree);
    flow.wind.reference_height = wnd.length_m("reference_height", 10.0);
    wnd.require_positive("reference_height", flow.wind.reference_height);
    wnd.require_range("reference_height", flow.wind.reference_height, 0.0, 1000.0);
    flow.wind.roughness = wnd.length_m("roughness", 0.03);
    wnd.require_positive("roughness", flow.wind.roughness);
    // The log law needs z_0 below z_r; 10 m is a city centre's roughness.
    wnd.require_range("roughness", flow.wind.roughness, 0.0, std::min(10.0, flow.wind.reference_height / 2));
    wnd.finish();
  }
  if (root.has("wake")) {
    YamlMap wk = root.map("wake");
    const double dpsi = wk.number("dpsi_deg", flow.wake.dpsi_rad / kDegree);
    wk.require_range("dpsi_deg", dpsi, 2.5, 15.0);
    flow.wake.dpsi_rad = dpsi * kDegree;
    flow.wake.age_revolutions = wk.number("age_revolutions", flow.wake.age_revolutions);
    wk.require_range("age_revolutions", flow.wake.age_revolutions, 0.5, 40.0);
    flow.wake.core_radius_chords = wk.number("core_radius_chords", flow.wake.core_radius_chords);
    wk.require_range("core_radius_chords", flow.wake.core_radius_chords, 0.05, 5.0);
    flow.wake.delta = wk.number("delta", flow.wake.delta);
    if (flow.wake.delta != 0.0) wk.require_range("delta", flow.wake.delta, 1.0, 1e4);
    flow.wake.taper_fraction = wk.number("taper_fraction", flow.wake.taper_fraction);
    wk.require_range("taper_fraction", flow.wake.taper_fraction, 0.0, 0.9);
    flow.wake.wall_jet = wk.boolean("wall_jet", flow.wake.wall_jet);
    flow.wake.handoff_radius = wk.number("handoff_radius", flow.wake.handoff_radius);
    wk.require_range("handoff_radius", flow.wake.handoff_radius, 1.0, 4.0);
    flow.wake.handoff_width = wk.number("handoff_width", flow.wake.handoff_width);
    wk.require_range("handoff_width", flow.wake.handoff_width, 0.25, 2.0);
    if (flow.wake.handoff_radius - 0.5 * flow.wake.handoff_width < 0.75)
      wk.fail("handoff_width", "the blend must start at least 0.75 R from the hub (handoff_radius - handoff_width / 2)");
    const long threads = wk.integer("threads", 0);
    if (threads < 0 || threads > 256) wk.fail("threads", "must be 0 (all cores) to 256");
    flow.wake.threads = unsigned(threads);
    flow.wake_given = true;
    wk.finish();
  }
  if (root.has("external_flow")) {
    YamlMap e = root.map("external_flow");
    const std::filesystem::path table = dir / e.string("table");
    require_file(e, "table", table);
    try {
      flow.external = read_wind_table(table);
    } catch (const InputError& err) {
      throw InputError(e.loc("table"), e.name("table"), err.what());
    }
    e.finish();
  }
  if (has_trajectory) read_trajectory(root, a, flow, dir, tilt, heading_given);
  // The second aircraft of a comparison flown elsewhere: over the ground
  // and on the mesh all the way, like the first.
  if (comparing && scene.compare[1].offset != Eigen::Vector3d::Zero()) {
    // Raised or lowered by the terrain's height difference where the flight
    // ends, so the moved one lands on the ground there too.
    Eigen::Vector3d& offset = scene.compare[1].offset;
    const Eigen::Vector3d end = flow.trajectory->state_at(flow.trajectory->end()).position;
    offset.z() = flow.ground_below(end + offset) - flow.ground_below(end);
    FlowScene moved = flow;
    moved.trajectory = flow.trajectory->shifted(scene.compare[1].offset);
    const physics::Trajectory& path = *moved.trajectory;
    for (double t = path.start(); t <= path.end() + 1e-9; t += 0.1)
      if (const char* why = below_ground(moved, path.state_at(t)))
        entries[1].fail("offset", std::string(why) + " at t = " + format_number(t) + " s on the moved flight");
  }
  a.finish();
  scene.flow = std::move(flow);
}

void read_ground_cover(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("ground_cover")) return;
  if (!scene.flow) root.fail("ground_cover", "needs an aircraft section");
  YamlMap g = root.map("ground_cover");
  DustScene dust;
  std::shared_ptr<const render::TriangleMesh> painted;
  dust.covers = read_cover_map(g, scene.terrain ? scene.terrain->mesh : std::filesystem::path(),
                               scene.terrain ? scene.terrain->loaded.get() : nullptr, scene.flow->terrain,
                               dir, &painted);
  // The terrain shows each material's cover where the file gives it no colour.
  if (painted) scene.terrain->loaded = painted;
  // The landing point defaults to the ground under the origin.
  const Eigen::Vector3d origin_on_ground(0, 0, scene.flow->ground_below({0, 0, 1e6}));
  if (root.has("simulation")) {
    YamlMap s = root.map("simulation");
    const long budget = s.integer("cluster_budget", long(dust.options.cluster_budget));
    if (budget < 1 || budget > 10'000'000)
      s.fail("cluster_budget", "must be 1 to 10,000,000 (got " + std::to_string(budget) + "; about " +
                                   std::to_string(std::max(budget, 0L) / 10'000'000 + 1) + " GB at 100 bytes a cluster)");
    dust.options.cluster_budget = size_t(budget);
    dust.landing_point = s.length_vector3("landing_point", origin_on_ground);
    require_coordinates(s, "landing_point", dust.landing_point);
    dust.options.active_radius = s.number("active_radius", dust.options.active_radius);
    s.require_range("active_radius", dust.options.active_radius, 1.0, 20.0);
    dust.options.recycle_radius = s.number("recycle_radius", dust.options.recycle_radius);
    s.require_range("recycle_radius", dust.options.recycle_radius, 2.0, 100.0);
    s.finish();
  } else {
    dust.landing_point = origin_on_ground;
  }
  scene.dust = std::move(dust);
}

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
  return w * h * kBytesPerPixel + views * frame_pixels * 4;
}

void validate_render_memory(const Scene& scene, const FileLoc& where, const std::string& key) {
  const long long bytes = estimate_render_bytes(scene);
  if (bytes > kMaxRenderBytes)
    throw InputError(where, key,
                     std::to_string(std::max<size_t>(1, scene.views.size())) + " view(s) of " +
                         std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height) +
                         (scene.compare.empty() ? "" : " compared side by side") + " would need about " +
                         std::to_string(bytes >> 20) + " MiB of render targets and frames (limit " +
                         std::to_string(kMaxRenderBytes >> 20) + " MiB)");
}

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
