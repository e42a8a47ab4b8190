// Full dust physics benchmark (issue: dust): a 30 s UH-60M approach to
// landing over fine dust at 60 Hz, 20,000-cluster budget. Reports the ratio
// of simulated to wall time and the split of wall time by stage (wake, flow
// = velocity at clusters and ground cells by the tree code, entrainment,
// transport) and
// the visibility metrics, in one run.
// Run: ./build/bench_dust
#include <chrono>
#include <cstdio>

#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "tools/scene/aircraft_file.h"

int main() {
  using namespace brownout;
  const physics::AircraftSpec a = tools::load_aircraft_preset(
      "UH-60M", BROWNOUT_BENCH_SOURCE_DIR "/assets", {"bench", 0}, "aircraft");
  physics::GroundCover cover;
  physics::ground_cover_preset("fine_dust", &cover);
  physics::Simulation sim(a, 22000 * 0.45359237, cover, physics::SimulationOptions{});
  const physics::Trajectory path({{0, {0, -150, 40}}, {12, {0, -40, 15}}, {24, {0, 0, 0}}, {30, {0, 0, 0}}});
  using clock = std::chrono::steady_clock;
  double metrics_s = 0;
  const auto start = clock::now();
  size_t peak = 0;
  for (int frame = 1; frame <= 30 * 60; ++frame) {
    const physics::AircraftState s = path.state_at(frame / 60.0);
    sim.update(s, s.position.z(), 1.0 / 60.0);
    const auto m0 = clock::now();
    const physics::VisibilityMetrics m = sim.metrics(a.pilot_eye_body, {0, 0, 0});
    metrics_s += std::chrono::duration<double>(clock::now() - m0).count();
    peak = std::max(peak, m.cluster_count);
  }
  const double wall = std::chrono::duration<double>(clock::now() - start).count();
  const physics::StageTimes& t = sim.stage_times();
  const int steps = 30 * 60;
  std::printf("30 s approach: %.2f s wall, %.2fx real time, peak %zu clusters\n", wall, 30.0 / wall, peak);
  std::printf("per step (ms): wake %.2f, air at the dust %.2f, entrainment %.2f, transport %.2f, metrics %.2f\n",
              1e3 * t.wake / steps, 1e3 * t.flow / steps, 1e3 * t.entrainment / steps,
              1e3 * t.transport / steps, 1e3 * metrics_s / steps);
  std::printf("without the per-frame metrics: %.2fx real time\n", 30.0 / (wall - metrics_s));
  return 0;
}
