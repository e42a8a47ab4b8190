// An example host: what a flight simulator does with the brownout physics
// (physics/simulation.h). It flies a UH-60M approach to landing over fine
// dust through the API at 60 Hz and prints, every simulated second, the
// cluster count and how many clusters per second of wall time it handed out;
// at the end, the wall time of a step (update and clusters) at its median
// and 99th percentile, over all steps and over those with the cloud at its
// fullest (at least 90% of the peak cluster count; a host at 60 Hz has
// 16.7 ms a frame for everything). Then the same flight again with each
// ground cell releasing twice as often, which fills the 20,000-cluster
// budget.
//
// usage: host_example [ASSETS_DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace {

using namespace brownout;

// Nearest-rank percentile.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p / 100.0 * double(v.size())))];
}

// Flies the approach through the API; prints the cluster count every
// simulated second (if `verbose`) and the step-time percentiles.
void fly(const physics::AircraftSpec& aircraft, const physics::SimulationOptions& options, const char* label,
         bool verbose) {
  // init: aircraft, ground cover, options.
  physics::GroundCover cover;
  physics::ground_cover_preset("fine_dust", &cover);
  physics::Simulation sim(aircraft, 22000 * 0.45359237, cover, options);
  // The host's own flight path: 30 s from 40 m up and 150 m out to the pad.
  const physics::Trajectory path({{0, {0, -150, 40}}, {12, {0, -40, 15}}, {24, {0, 0, 0}}, {30, {0, 0, 0}}});
  const auto start = std::chrono::steady_clock::now();
  double handed_out = 0;
  std::vector<double> step_ms;  // every step
  std::vector<size_t> counts;   // clusters after it
  std::vector<physics::StageTimes> split;  // each step's stages
  std::vector<double> hand_ms;             // each step's clusters() call
  for (int frame = 1; frame <= 30 * 60; ++frame) {
    const physics::AircraftState state = path.state_at(frame / 60.0);
    const auto step_start = std::chrono::steady_clock::now();
    // update: state, height above terrain (flat ground here), dt.
    const physics::StageTimes before = sim.stage_times();
    sim.update(state, state.position.z(), 1.0 / 60.0);
    const auto update_end = std::chrono::steady_clock::now();
    const physics::StageTimes& after = sim.stage_times();
    split.push_back({after.wake - before.wake, after.flow - before.flow, after.entrainment - before.entrainment,
                     after.transport - before.transport});
    // clusters: what the image generator draws this frame.
    const std::vector<physics::ClusterView> clusters = sim.clusters();
    const auto step_end = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(step_end - step_start).count();
    hand_ms.push_back(std::chrono::duration<double, std::milli>(step_end - update_end).count());
    step_ms.push_back(ms);
    counts.push_back(clusters.size());
    handed_out += clusters.size();
    if (verbose && frame % 60 == 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("t %4.1f s  altitude %5.1f m  clusters %6zu  %9.0f clusters/s of wall time\n",
                  frame / 60.0, state.position.z(), clusters.size(), handed_out / wall);
    }
  }
  const size_t peak = *std::max_element(counts.begin(), counts.end());
  std::vector<double> full_ms, wake, flow, entrainment, transport, hand;
  for (size_t k = 0; k < counts.size(); ++k)
    if (10 * counts[k] >= 9 * peak) {
      full_ms.push_back(step_ms[k]);
      wake.push_back(1e3 * split[k].wake);
      flow.push_back(1e3 * split[k].flow);
      entrainment.push_back(1e3 * split[k].entrainment);
      transport.push_back(1e3 * split[k].transport);
      hand.push_back(hand_ms[k]);
    }
  std::printf("%s: step time (update + clusters): all %zu steps p50 %.2f ms p99 %.2f ms; "
              "%zu steps with %zu-%zu clusters (budget %zu) p50 %.2f ms p99 %.2f ms\n",
              label, step_ms.size(), percentile(step_ms, 50), percentile(step_ms, 99), full_ms.size(),
              (9 * peak + 9) / 10, peak, options.cluster_budget, percentile(full_ms, 50), percentile(full_ms, 99));
  std::printf("%s: at the fullest, stage medians: wake %.2f ms, air at the dust %.2f ms, entrainment %.2f ms, "
              "transport %.2f ms, clusters() %.2f ms\n",
              label, percentile(wake, 50), percentile(flow, 50), percentile(entrainment, 50),
              percentile(transport, 50), percentile(hand, 50));
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path assets = argc > 1 ? argv[1] : tools::default_assets_dir();
  const physics::AircraftSpec aircraft =
      tools::load_aircraft_preset("UH-60M", assets, {"host_example", 0}, "aircraft");
  physics::SimulationOptions options;
  fly(aircraft, options, "defaults", true);
  // The same flight with each ground cell releasing twice as often: the
  // cloud fills the 20,000-cluster budget (at the defaults it levels off
  // near 12,000, where emission and recycling balance).
  options.emission_interval = 0.125;
  fly(aircraft, options, "emission every 0.125 s", false);
  return 0;
}
