// An example host: what a flight simulator does with the brownout physics
// (physics/simulation.h). It flies a UH-60M approach to landing over fine
// dust through the API at 60 Hz and prints, every simulated second, the
// cluster count and how many clusters per second of wall time it handed out.
//
// usage: host_example [ASSETS_DIR]
#include <chrono>
#include <cstdio>

#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

int main(int argc, char** argv) {
  using namespace brownout;
  const std::filesystem::path assets = argc > 1 ? argv[1] : tools::default_assets_dir();
  // init: aircraft, ground cover, options.
  const physics::AircraftSpec aircraft =
      tools::load_aircraft_preset("UH-60M", assets, {"host_example", 0}, "aircraft");
  physics::GroundCover cover;
  physics::ground_cover_preset("fine_dust", &cover);
  physics::Simulation sim(aircraft, 22000 * 0.45359237, cover, physics::SimulationOptions{});
  // The host's own flight path: 30 s from 40 m up and 150 m out to the pad.
  const physics::Trajectory path({{0, {0, -150, 40}}, {12, {0, -40, 15}}, {24, {0, 0, 0}}, {30, {0, 0, 0}}});
  const auto start = std::chrono::steady_clock::now();
  double handed_out = 0;
  for (int frame = 1; frame <= 30 * 60; ++frame) {
    const physics::AircraftState state = path.state_at(frame / 60.0);
    // update: state, height above terrain (flat ground here), dt.
    sim.update(state, state.position.z(), 1.0 / 60.0);
    // clusters: what the image generator draws this frame.
    const std::vector<physics::ClusterView> clusters = sim.clusters();
    handed_out += clusters.size();
    if (frame % 60 == 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("t %4.1f s  altitude %5.1f m  clusters %6zu  %9.0f clusters/s of wall time\n",
                  frame / 60.0, state.position.z(), clusters.size(), handed_out / wall);
    }
  }
  return 0;
}
