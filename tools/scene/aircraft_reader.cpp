// The scene's aircraft (preset or definition, weight, model, wind) and what it flies (docs/scene-format.md).
#include <algorithm>

#include "physics/manoeuvre.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/wind_table.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools::scene_reader {
namespace {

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
void read_aircraft_identity(YamlMap& a, physics::AircraftSpec* spec, render::Airframe* airframe, double* mass_kg) {
  if (a.has("preset") == a.has("definition"))
    a.fail("preset", "give either preset (a name) or definition (inline), not both or neither");
  AircraftDefinition definition;
  if (a.has("preset")) {
    definition = load_aircraft_definition(a.string("preset"), default_assets_dir(), a.loc("preset"), a.name("preset"));
  } else {
    YamlMap d = a.map("definition");
    definition = read_aircraft(d);
  }
  *spec = definition.spec;
  *airframe = definition.airframe;
  *mass_kg = a.mass_kg("weight", spec->max_gross_weight_kg);
  a.require_positive("weight", *mass_kg);
  if (*mass_kg > kMaxMassKg)
    a.fail("weight", "must be at most " + format_number(kMaxMassKg) + " kg (got " + format_number(*mass_kg) + ")");
}

}  // namespace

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
  read_aircraft_identity(a, &flow.aircraft, &flow.airframe, &flow.mass_kg);
  flow.model = read_aircraft_model(a, dir);
  if (comparing) {
    // The second aircraft: who and how heavy; it flies the first's trajectory.
    YamlMap& b = entries[1];
    CompareEntry second;
    read_aircraft_identity(b, &second.aircraft, &second.airframe, &second.mass_kg);
    second.model = read_aircraft_model(b, dir);
    second.label = b.string("label", second.aircraft.name);
    if (b.has("offset")) {
      second.offset = b.length_vector3("offset");
      require_coordinates(b, "offset", second.offset);
      if (second.offset.z() != 0.0)
        b.fail("offset", "moves the flight sideways: its z must be 0 (the terrain sets the height)");
    }
    b.finish();
    CompareEntry first{flow.aircraft, flow.airframe, flow.mass_kg, a.string("label", flow.aircraft.name), flow.model};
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
    flow.wake.coarsen_revolutions = wk.number("coarsen_revolutions", flow.wake.coarsen_revolutions);
    if (flow.wake.coarsen_revolutions != 0.0 &&
        !(flow.wake.coarsen_revolutions >= 1.0 && flow.wake.coarsen_revolutions <= 40.0))
      wk.fail("coarsen_revolutions", "must be 0 (never) or in [1, 40] (got " +
                                         format_number(flow.wake.coarsen_revolutions) + ")");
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
    flow.wake.gust_intensity = wk.number("gusts", flow.wake.gust_intensity);
    wk.require_range("gusts", flow.wake.gust_intensity, 0.0, 0.5);
    const long threads = wk.integer("threads", 0);
    if (threads < 0 || threads > 256) wk.fail("threads", "must be 0 (all cores) to 256");
    flow.wake.threads = unsigned(threads);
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

}  // namespace brownout::tools::scene_reader
