// Full dust physics benchmark: a 30 s UH-60M approach to landing over fine
// dust at 60 Hz, 20,000-cluster budget, flown twice in one run: without the
// overlay's visibility metrics (the ratio of simulated to wall time and the
// split by stage: wake, air at the clusters and ground cells by the tree
// code, entrainment, transport), then with them after every step (their
// cost per step), and once more without the wall jet's gusts (their cost).
// Run: ./build/bench_dust
#include <chrono>
#include <cstdio>

#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "tools/scene/aircraft_file.h"

namespace {

using namespace brownout;

struct Run {
  double wall = 0, metrics = 0;  // s
  size_t peak = 0;
  physics::StageTimes stages;
};

// The approach, with the overlay's visibility metrics computed after every
// step or not at all, with the wall jet's gusts or without.
Run fly(const physics::AircraftSpec& a, bool with_metrics, bool gusts = true) {
  physics::GroundCover cover;
  physics::ground_cover_preset("fine_dust", &cover);
  physics::SimulationOptions options;
  if (!gusts) options.wake.gust_intensity = 0;
  physics::Simulation sim(a, 22000 * 0.45359237, cover, options);
  const physics::Trajectory path({{0, {0, -150, 40}}, {12, {0, -40, 15}}, {24, {0, 0, 0}}, {30, {0, 0, 0}}});
  using clock = std::chrono::steady_clock;
  Run r;
  const auto start = clock::now();
  for (int frame = 1; frame <= 30 * 60; ++frame) {
    const physics::AircraftState s = path.state_at(frame / 60.0);
    sim.update(s, s.position.z(), 1.0 / 60.0);
    r.peak = std::max(r.peak, sim.dust().size());
    if (!with_metrics) continue;
    const auto m0 = clock::now();
    const physics::VisibilityMetrics m = sim.metrics(a.pilot_eye_body, {0, 0, 0});
    r.metrics += std::chrono::duration<double>(clock::now() - m0).count();
    r.peak = std::max(r.peak, m.cluster_count);
  }
  r.wall = std::chrono::duration<double>(clock::now() - start).count();
  r.stages = sim.stage_times();
  return r;
}

}  // namespace

int main() {
  const physics::AircraftSpec a = tools::load_aircraft_preset(
      "UH-60M", BROWNOUT_BENCH_SOURCE_DIR "/assets", {"bench", 0}, "aircraft");
  const int steps = 30 * 60;
  // The physics alone (what a host simulator pays), then again with the
  // metrics after every step (what the overlay pays on top).
  const Run bare = fly(a, false), metered = fly(a, true), steady = fly(a, false, false);
  const physics::StageTimes& t = bare.stages;
  std::printf("30 s approach without the per-frame metrics: %.2f s wall, %.2fx real time, peak %zu clusters\n",
              bare.wall, 30.0 / bare.wall, bare.peak);
  std::printf("per step (ms): wake %.2f, air at the dust %.2f, entrainment %.2f, transport %.2f\n",
              1e3 * t.wake / steps, 1e3 * t.flow / steps, 1e3 * t.entrainment / steps, 1e3 * t.transport / steps);
  std::printf("with the metrics after every step: %.2f s wall, %.2fx real time, metrics %.2f ms per step\n",
              metered.wall, 30.0 / metered.wall, 1e3 * metered.metrics / steps);
  std::printf("without the wall jet's gusts: %.2f s wall, %.2fx real time, peak %zu clusters, air at the dust %.2f ms per step\n",
              steady.wall, 30.0 / steady.wall, steady.peak, 1e3 * steady.stages.flow / steps);
  return 0;
}
