#include "tools/scene/aircraft_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "tools/scene/value_limits.h"

namespace brownout::tools {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// A cockpit frame's bars lie within this of the pilot's eye (the canopy of
// the largest cabin; more is a typo or a unit error).
constexpr double kMaxCockpitReach = 5.0;  // m

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

physics::RotorSpec read_rotor(YamlMap& m, size_t index) {
  physics::RotorSpec r;
  r.name = m.string("name", "rotor " + std::to_string(index + 1));
  r.radius = m.length_m("radius");
  m.require_positive("radius", r.radius);
  if (r.radius > kMaxRotorRadius)
    m.fail("radius", "must be at most " + format_number(kMaxRotorRadius) + " m (got " + format_number(r.radius) + ")");
  const long blades = m.integer("blades");
  if (blades < 1 || blades > 12) m.fail("blades", "must be 1 to 12 (got " + std::to_string(blades) + ")");
  r.blades = int(blades);
  r.rpm = m.number("rpm");
  m.require_positive("rpm", r.rpm);
  // The tip speed Omega R below the speed of sound: the wake model is
  // incompressible, and no rotor runs supersonic tips.
  const double tip_speed = r.rpm * 2.0 * std::numbers::pi / 60.0 * r.radius;
  if (tip_speed >= kSpeedOfSound)
    m.fail("rpm", "the blade tips would move at " + format_number(tip_speed) + " m/s, beyond the speed of sound (" +
                      format_number(kSpeedOfSound) + " m/s); at most " +
                      format_number(kSpeedOfSound * 60.0 / (2.0 * std::numbers::pi * r.radius)) + " rpm for R = " +
                      format_number(r.radius) + " m");
  const std::string dir = lower(m.string("direction", "ccw"));
  if (dir != "ccw" && dir != "cw") m.fail("direction", "must be ccw or cw (seen from above; got '" + dir + "')");
  r.direction = dir == "ccw" ? 1 : -1;
  r.hub_body = m.length_vector3("hub", r.hub_body);
  if (!(r.hub_body.cwiseAbs().maxCoeff() <= kMaxBodyOffset))
    m.fail("hub", "must lie within " + format_number(kMaxBodyOffset) + " m of the body origin");
  r.shaft_tilt_forward = m.number("shaft_tilt_forward_deg", 0.0) * kDegree;
  r.shaft_tilt_right = m.number("shaft_tilt_right_deg", 0.0) * kDegree;
  m.require_range("shaft_tilt_forward_deg", r.shaft_tilt_forward / kDegree, -30, 30);
  m.require_range("shaft_tilt_right_deg", r.shaft_tilt_right / kDegree, -30, 30);
  r.chord = m.length_m("chord", 0.0645 * r.radius);  // UH-60's chord-to-radius ratio when unknown
  m.require_positive("chord", r.chord);
  if (r.chord > r.radius) m.fail("chord", "must be at most the radius (" + format_number(r.radius) + " m)");
  // Not given: -1, an equal share of what the others leave.
  r.thrust_share = -1.0;
  if (m.has("thrust_share")) {
    r.thrust_share = m.number("thrust_share");
    m.require_range("thrust_share", r.thrust_share, 0.0, 1.0);
  }
  m.finish();
  return r;
}

}  // namespace

AircraftDefinition read_aircraft(YamlMap& m) {
  AircraftDefinition definition;
  physics::AircraftSpec& a = definition.spec;
  a.name = m.string("name", "aircraft");
  a.max_gross_weight_kg = m.mass_kg("max_gross_weight");
  m.require_positive("max_gross_weight", a.max_gross_weight_kg);
  if (a.max_gross_weight_kg > kMaxMassKg)
    m.fail("max_gross_weight", "must be at most " + format_number(kMaxMassKg) + " kg (got " +
                                   format_number(a.max_gross_weight_kg) + ")");
  a.pilot_eye_body = m.length_vector3("pilot_eye", a.pilot_eye_body);
  if (!(a.pilot_eye_body.cwiseAbs().maxCoeff() <= kMaxBodyOffset))
    m.fail("pilot_eye", "must lie within " + format_number(kMaxBodyOffset) + " m of the body origin");
  if (m.has("airframe")) {
    YamlMap f = m.map("airframe");
    render::Airframe& s = definition.airframe;
    s.cabin_length = f.length_m("cabin_length", s.cabin_length);
    f.require_range("cabin_length", s.cabin_length, 0.5, 100.0);
    s.cabin_width = f.length_m("cabin_width", s.cabin_width);
    f.require_range("cabin_width", s.cabin_width, 0.3, 30.0);
    s.cabin_height = f.length_m("cabin_height", s.cabin_height);
    f.require_range("cabin_height", s.cabin_height, 0.3, 30.0);
    s.cabin_x = f.length_m("cabin_x", s.cabin_x);
    f.require_range("cabin_x", s.cabin_x, -50.0, 50.0);
    s.cabin_floor = f.length_m("cabin_floor", s.cabin_floor);
    f.require_range("cabin_floor", s.cabin_floor, 0.0, 10.0);
    s.tail_length = f.length_m("tail_length", s.tail_length);
    f.require_range("tail_length", s.tail_length, 0.0, 100.0);
    s.cabin_squareness = f.number("cabin_squareness", s.cabin_squareness);
    f.require_range("cabin_squareness", s.cabin_squareness, 2.0, 20.0);
    s.cabin_bluntness = f.number("cabin_bluntness", s.cabin_bluntness);
    f.require_range("cabin_bluntness", s.cabin_bluntness, 1.5, 20.0);
    s.pylons = f.boolean("pylons", s.pylons);
    s.color = f.color("color", s.color);
    f.finish();
  }
  if (m.has("cockpit")) {
    // The frame the pilot sees: bars about the eye, in the body frame.
    YamlMap f = m.map("cockpit");
    render::Airframe& s = definition.airframe;
    s.cockpit_color = f.color("color", s.cockpit_color);
    for (YamlMap& b : f.list_of_maps("bars")) {
      auto end = [&b](const char* key) {
        const Eigen::Vector3d p = b.length_vector3(key);
        if (!(p.cwiseAbs().maxCoeff() <= kMaxCockpitReach))
          b.fail(key, "must lie within " + format_number(kMaxCockpitReach) + " m of the pilot's eye");
        return p;
      };
      render::CockpitBar bar;
      bar.from = end("from");
      bar.to = end("to");
      if (!((bar.to - bar.from).norm() >= 0.01)) b.fail("to", "must be at least 1 cm from `from`");
      bar.width = b.length_m("width", bar.width);
      b.require_range("width", bar.width, 0.005, 1.0);
      b.finish();
      s.cockpit.push_back(bar);
    }
    f.finish();
  }
  // Rotors: a list of mappings.
  std::vector<YamlMap> maps = m.list_of_maps("rotors");
  if (maps.empty()) m.fail("rotors", "must list at least one rotor");
  for (size_t i = 0; i < maps.size(); ++i) a.rotors.push_back(read_rotor(maps[i], i));
  // Thrust shares: equal unless given; given ones must sum to 1.
  double given = 0;
  int unset = 0;
  for (const auto& r : a.rotors) r.thrust_share < 0 ? ++unset : (given += r.thrust_share, 0);
  for (auto& r : a.rotors)
    if (r.thrust_share < 0) r.thrust_share = unset ? (1.0 - given) / unset : 0.0;
  double sum = 0;
  for (const auto& r : a.rotors) sum += r.thrust_share;
  if (std::abs(sum - 1.0) > 1e-6 || given > 1.0 + 1e-9)
    m.fail("rotors", "thrust_share values must be >= 0 and sum to 1 (sum " + format_number(sum) + ")");
  m.finish();
  return definition;
}

AircraftDefinition load_aircraft_definition(const std::string& name,
                                           const std::filesystem::path& assets_dir,
                                           const FileLoc& where, const std::string& key) {
  // Preset names and the files that hold them.
  static const std::vector<std::pair<std::string, std::string>> kPresets = {
      {"uh-60m", "uh60m.yaml"}, {"ch-47f", "ch47f.yaml"}, {"bell-407", "bell407.yaml"},
      {"arh-70", "bell407.yaml"}};
  const std::string wanted = lower(name);
  for (const auto& [preset, file] : kPresets)
    if (wanted == preset) {
      const std::filesystem::path path = assets_dir / "aircraft" / file;
      YamlMap m(YamlMap::load_file(path), path.string(), "");
      AircraftDefinition a = read_aircraft(m);
      if (wanted == "arh-70") a.spec.name = "ARH-70";
      return a;
    }
  throw InputError(where, key, "unknown aircraft preset '" + name +
                                   "' (known: UH-60M, CH-47F, Bell-407, ARH-70)");
}

physics::AircraftSpec load_aircraft_preset(const std::string& name, const std::filesystem::path& assets_dir,
                                           const FileLoc& where, const std::string& key) {
  return load_aircraft_definition(name, assets_dir, where, key).spec;
}

}  // namespace brownout::tools
