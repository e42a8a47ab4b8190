// The aircraft's trajectory: keyframes, a CSV file or manoeuvres (docs/scene-format.md).
#include <algorithm>
#include <cmath>
#include <variant>

#include "physics/manoeuvre.h"
#include "tools/scene/trajectory_csv.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools::scene_reader {
namespace {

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

}  // namespace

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

}  // namespace brownout::tools::scene_reader
