// Dust pass benchmark (issue: foundation). 1280x720, 20,000 clusters over
// the default terrain at overdraw >= 10. Reports, in one run:
//   - ms per frame of the dust pass (dust.frag),
//   - the same billboards with a constant-colour shader into the same
//     target: the fill bound of llvmpipe on this machine,
//   - fragments shaded per frame, and fragments whose optical depth is
//     above epsilon (the least any exact method must shade),
//   - a whole frame (sky, terrain, dust, resolve, read-back).
// Run: ./build/bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>

#include "common/splitmix64.h"
#include "physics/obscuration.h"
#include "render/dust_pass.h"
#include "render/frame_renderer.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "render/sky_pass.h"
#include "render/terrain_pass.h"
#include "render/terrain_sun_shadow.h"

namespace {

using namespace brownout;

constexpr int kWidth = 1280, kHeight = 720, kClusters = 20000;
const char* kShaders = BROWNOUT_BENCH_SOURCE_DIR "/shaders";

double uniform(std::uint64_t i) {  // SplitMix64's output function to [0, 1)
  return unit_interval(splitmix64_mix(i * kSplitMix64Step + 12345));
}

// A cloud in a slab in front of the camera: 20k clusters of sigma 0.3-0.9 m,
// tau0 0.05-1, between 60 and 160 m away, sized so each covers a few
// hundred pixels and the whole overdraws the screen more than 10 times.
std::vector<physics::Cluster> make_cloud() {
  std::vector<physics::Cluster> clusters(kClusters);
  for (int i = 0; i < kClusters; ++i) {
    physics::Cluster& c = clusters[i];
    const double along = 60.0 + 100.0 * uniform(5 * i);
    c.position = {(uniform(5 * i + 1) - 0.5) * 1.1 * along, along, 0.5 + 0.35 * along * uniform(5 * i + 2)};
    c.origin = c.position;  // still clusters: their detail lumps fixed in the world
    c.sigma = 0.3 + 0.6 * uniform(5 * i + 3);
    const double tau0 = 0.05 + 0.95 * uniform(5 * i + 4);
    const double a = 5e-6;
    c.diameter = 2 * a;
    c.count = tau0 * 2.0 * c.sigma * c.sigma / (physics::kExtinctionEfficiency * a * a);
  }
  return clusters;
}

struct Fixture {
  std::unique_ptr<render::GlContext> context = render::create_gl_context(render::GlBackend::kOsmesa);
  render::TriangleMesh terrain = render::load_mesh(
      BROWNOUT_BENCH_SOURCE_DIR "/assets/terrain/landing_zone.ply", {});
  render::Camera camera;
  render::RenderSettings settings;
  std::vector<physics::Cluster> clusters = make_cloud();
  std::unique_ptr<render::Framebuffer> scene, accumulation;

  Fixture() {
    camera = render::look_at({0, -10, 12}, {0, 100, 10});
    camera.width = kWidth;
    camera.height = kHeight;
    camera.vertical_fov_rad = 55.0 * std::numbers::pi / 180.0;
    const render::Gl& gl = context->gl();
    scene = std::make_unique<render::Framebuffer>(
        gl, kWidth, kHeight,
        std::vector<render::ColorFormat>{render::ColorFormat::kRgba32f, render::ColorFormat::kR32f},
        true);
    // The frame's dust target: the sums and the colour's weights (dust.frag).
    accumulation = std::make_unique<render::Framebuffer>(
        gl, kWidth, kHeight,
        std::vector<render::ColorFormat>{render::ColorFormat::kRgba32f, render::ColorFormat::kR32f}, false);
    // The terrain's distances, once: the dust pass clips to them.
    render::SkyPass sky(gl, kShaders);
    render::TerrainPass terrain_pass(gl, kShaders, terrain);
    scene->bind();
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    sky.draw(camera, settings);
    terrain_pass.draw(camera, settings);
    gl.Finish();
  }

  // `whole_frame`: as the frame renderer draws the exact pass, with the
  // terrain's nearest distances read first (DustPass::read_terrain_nearest).
  render::DustDrawStats draw(render::DustPass& pass, bool count, bool whole_frame = false) {
    const render::TerrainNearest nearest =
        whole_frame ? pass.read_terrain_nearest(camera, scene->color_texture(1)) : render::TerrainNearest{};
    accumulation->bind();
    render::clear_accumulation(context->gl());
    const render::DustDrawStats s =
        pass.draw(camera, settings, clusters, scene->color_texture(1), count, {}, whole_frame ? &nearest : nullptr);
    context->gl().Finish();
    return s;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void run_billboards(benchmark::State& state, const char* fragment_shader, bool whole_frame) {
  Fixture& f = fixture();
  render::DustPass pass(f.context->gl(), kShaders, fragment_shader);
  const render::DustDrawStats counted = f.draw(pass, true, whole_frame);
  for (auto _ : state) f.draw(pass, false, whole_frame);
  state.counters["fragments"] = double(counted.fragments);
  state.counters["overdraw"] = double(counted.fragments) / (kWidth * kHeight);
  state.counters["Mfragments_per_s"] =
      benchmark::Counter(double(counted.fragments) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DustPass(benchmark::State& state) {
  // The exact pass as a frame draws it: its cost includes reading where the
  // terrain lies.
  run_billboards(state, "dust.frag", true);
  // Fragments a perfect cover would shade: those with tau(b) > epsilon.
  Fixture& f = fixture();
  render::DustPass count_pass(f.context->gl(), kShaders, "dust_count.frag");
  const double needed = double(f.draw(count_pass, true).fragments);
  state.counters["fragments_tau_above_eps"] = needed;
  state.counters["shaded_over_needed"] = state.counters["fragments"] / needed;
}

// The same billboards at the cheapest fragment, nothing read first.
void BM_FillBoundConstantShader(benchmark::State& state) {
  run_billboards(state, "fill_constant.frag", false);
}

void BM_WholeFrame(benchmark::State& state) {
  Fixture& f = fixture();
  render::FrameRenderer renderer(*f.context, kShaders, kWidth, kHeight, &f.terrain);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(f.camera, f.settings, f.clusters));
}

// The terrain's shadow map (render/terrain_sun_shadow.h) baked for the
// default 2 km terrain at the default 1024 cells, with the sun at
// state.range(0) degrees (from the west-south-west, across the dunes): the
// march from each cell lengthens as 1 / tan(elevation).
void BM_TerrainShadowBake(benchmark::State& state) {
  Fixture& f = fixture();
  static const physics::TerrainRaycast relief(f.terrain.positions, f.terrain.indices);
  const double e = double(state.range(0)) * std::numbers::pi / 180, az = 250.0 * std::numbers::pi / 180;
  const Eigen::Vector3d sun(std::sin(az) * std::cos(e), std::cos(az) * std::cos(e), std::sin(e));
  for (auto _ : state) benchmark::DoNotOptimize(render::bake_terrain_sun_shadow(relief, sun));
}

BENCHMARK(BM_TerrainShadowBake)->Arg(60)->Arg(35)->Arg(10)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_DustPass)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FillBoundConstantShader)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_WholeFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
