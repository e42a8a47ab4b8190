// Frame time inside the demo's cloud against clear air, in one run: the
// demo (scenes/demo.yaml, 1280x720, cockpit view) simulated to t = 3 s
// (clear air) and to t = 20 s (the eye inside the cloud), each frame drawn
// repeatedly (sky, terrain, aircraft, dust, resolve, read-back, overlay;
// no physics, no PNG). Prints the medians, their ratio, the exact pass at
// t = 20 s, and the fast frame against the exact one (golden metric).
// Run: LP_NUM_THREADS=2 ./build/bench_cloud [repetitions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "render/image_compare.h"
#include "tools/job/render_job.h"
#include "tools/scene/scene.h"

namespace {

using namespace brownout;

double median_ms(tools::RenderJob& job, int k, int repetitions, render::Image* last) {
  std::vector<double> ms;
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    *last = job.render_frame(k);
    ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  tools::Scene scene = tools::load_scene(BROWNOUT_BENCH_SOURCE_DIR "/scenes/demo.yaml");
  tools::RenderJob job(scene, render::GlBackend::kOsmesa, BROWNOUT_BENCH_SOURCE_DIR "/shaders");
  const int clear = int(3.0 * scene.fps), inside = int(20.0 * scene.fps);
  render::Image image, fast, exact;
  job.render_frame(clear);  // simulates to 3 s
  const double clear_ms = median_ms(job, clear, repetitions, &image);
  const size_t clear_clusters = job.renderer().last_dust_stats().drawn;
  job.render_frame(inside);  // simulates to 20 s
  const double fast_ms = median_ms(job, inside, repetitions, &fast);
  const render::DustDrawStats stats = job.renderer().last_dust_stats();
  scene.settings.exact_dust = true;
  const double exact_ms = median_ms(job, inside, std::min(repetitions, 2), &exact);
  const render::CompareTolerance tolerance;
  const render::CompareResult r = render::compare_images(exact, fast, tolerance);
  std::printf("demo, %dx%d, cockpit, median of %d (physics and PNG excluded)\n", scene.camera.width,
              scene.camera.height, repetitions);
  std::printf("clear air, t = 3 s:     %8.1f ms a frame (%zu clusters drawn)\n", clear_ms, clear_clusters);
  std::printf("inside cloud, t = 20 s: %8.1f ms fast, %8.1f ms exact (%zu clusters drawn)\n", fast_ms,
              exact_ms, stats.drawn);
  std::printf("clusters per level at t = 20 s:");
  for (size_t l = 0; l < stats.per_level.size(); ++l) std::printf(" %zu", stats.per_level[l]);
  std::printf("\nratio inside / clear: %.2f fast, %.1f exact\n", fast_ms / clear_ms, exact_ms / clear_ms);
  std::printf("fast vs exact at t = 20 s: %s\n", r.summary(tolerance).c_str());
  return 0;
}
