// Wake benchmarks (issue: rotor wake). Reports, in one run:
//   - Biot-Savart segment-point evaluations per second on one core (the
//     kernel the CPU picked: AVX-512, AVX2 or SSE2);
//   - simulated seconds per wall second for UH-60M and CH-47F hovering in
//     ground effect (hub at z/R = 1) at the default wake (15 deg, the age
//     it needs to reach the ground and hand off), on all cores (threads:0)
//     and on one (threads:1).
// Run: ./build/bench_wake --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "physics/biot_savart.h"
#include "physics/free_wake.h"
#include "tools/scene/aircraft_file.h"

namespace {

using namespace brownout;

void BM_BiotSavartKernelOneCore(benchmark::State& state) {
  const bool images = state.range(0) != 0;
  physics::SegmentSet segments;
  for (int i = 0; i < 2000; ++i) {
    const double a = 0.05 * i;
    segments.add({8 * std::cos(a), 8 * std::sin(a), 8 - 0.01 * i},
                 {8 * std::cos(a + 0.05), 8 * std::sin(a + 0.05), 8 - 0.01 * (i + 1)}, 20.0, 0.3);
  }
  physics::PointSet points, u;
  const size_t n = 4096;
  points.resize(n);
  u.resize(n);
  for (size_t k = 0; k < n; ++k) {
    points.x[k] = float(k % 64) - 32.0f;
    points.y[k] = float(k / 64) - 32.0f;
    points.z[k] = 1.0f;
    u.x[k] = u.y[k] = u.z[k] = 0.0f;
  }
  for (auto _ : state) {
    physics::add_induced_velocity(segments, images, points, 0, n, u);
    benchmark::DoNotOptimize(u.x.data());
  }
  const double evaluations = double(n) * segments.size() * (images ? 2 : 1);
  state.counters["Mevaluations_per_s"] =
      benchmark::Counter(evaluations * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(physics::induced_velocity_isa());
}

// Arg: threads (0: all cores; 1: one core, the measure).
void hover(benchmark::State& state, const char* preset, double mass_lb) {
  const physics::AircraftSpec a = tools::load_aircraft_preset(
      preset, BROWNOUT_BENCH_SOURCE_DIR "/assets", {"bench", 0}, "aircraft");
  physics::WakeOptions options;
  options.threads = unsigned(state.range(0));
  physics::FreeWake wake(a, mass_lb * 0.45359237, physics::Atmosphere{}, options,
                         physics::Wind{});
  physics::AircraftState s;
  double hub = 0;
  for (const auto& r : a.rotors) hub += -r.hub_body.z() / a.rotors.size();
  s.position = {0, 0, a.rotors[0].radius - hub};
  wake.reset(s, s.position.z(), 0.0);
  // A developed wake first (4 revolutions and more), then timed steps.
  while (wake.time() < 2.0) wake.step(s, s.position.z());
  double simulated = 0;
  for (auto _ : state) {
    wake.step(s, s.position.z());
    simulated += wake.time_step();
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["markers"] = double(wake.marker_count());
  state.counters["segments_with_images"] = 2.0 * wake.segment_count();
}

void BM_Uh60mHoverInGroundEffect(benchmark::State& state) { hover(state, "UH-60M", 22000); }
void BM_Ch47fHoverInGroundEffect(benchmark::State& state) { hover(state, "CH-47F", 50000); }

BENCHMARK(BM_BiotSavartKernelOneCore)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Uh60mHoverInGroundEffect)->ArgName("threads")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_Ch47fHoverInGroundEffect)->ArgName("threads")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
