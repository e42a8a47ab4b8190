// Frame time inside the demo's cloud against clear air, in one run: the
// demo (scenes/demo.yaml, 1280x720, cockpit view) simulated to t = 3 s
// (clear air) and to t = 20 s (the eye inside the cloud), each frame drawn
// repeatedly (sky, terrain, aircraft, dust, resolve, read-back, overlay;
// no physics, no PNG), with the dust's detail and smooth, and at one
// sample a pixel against the default's multisampled surfaces. Prints the
// medians, their ratios, the exact pass at t = 20 s, and the fast frame
// against the exact one (golden metric).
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
  const render::CompareTolerance tolerance;
  std::printf("demo, %dx%d, cockpit, median of %d (physics and PNG excluded)\n", scene.camera.width,
              scene.camera.height, repetitions);
  // Each frame with the dust's detail (the default) and smooth (dust.detail
  // off), in turn, so the two see the same machine.
  const render::DustDetail modes[2] = {render::DustDetail::kLit, render::DustDetail::kOff};
  const char* names[2] = {"detail", "smooth"};
  double clear_ms[2], fast_ms[2], exact_ms[2], one_sample_ms[2];
  const int samples = scene.settings.samples;
  job.render_frame(clear);  // simulates to 3 s
  for (int m = 0; m < 2; ++m) {
    scene.settings.detail = modes[m];
    clear_ms[m] = median_ms(job, clear, repetitions, &image);
  }
  // One sample a pixel, detail on, in turn with the default.
  scene.settings.detail = modes[0];
  scene.settings.samples = 1;
  one_sample_ms[0] = median_ms(job, clear, repetitions, &image);
  scene.settings.samples = samples;
  const size_t clear_clusters = job.renderer().last_dust_stats().drawn;
  job.render_frame(inside);  // simulates to 20 s
  scene.settings.samples = 1;
  one_sample_ms[1] = median_ms(job, inside, repetitions, &image);
  scene.settings.samples = samples;
  for (int m = 0; m < 2; ++m) {
    scene.settings.detail = modes[m];
    scene.settings.exact_dust = false;
    fast_ms[m] = median_ms(job, inside, repetitions, &fast);
    const render::DustDrawStats stats = job.renderer().last_dust_stats();
    scene.settings.exact_dust = true;
    exact_ms[m] = median_ms(job, inside, std::min(repetitions, 2), &exact);
    const render::CompareResult r = render::compare_images(exact, fast, tolerance);
    std::printf("%s:\n", names[m]);
    std::printf("  clear air, t = 3 s:     %8.1f ms a frame (%zu clusters drawn)\n", clear_ms[m], clear_clusters);
    std::printf("  inside cloud, t = 20 s: %8.1f ms fast, %8.1f ms exact (%zu clusters drawn)\n", fast_ms[m],
                exact_ms[m], stats.drawn);
    std::printf("  instances per level at t = 20 s (%zu clusters' lumps again at finer cells):", stats.detail_increments);
    for (size_t l = 0; l < stats.per_level.size(); ++l) std::printf(" %zu", stats.per_level[l]);
    std::printf("\n  ratio inside / clear: %.2f fast, %.1f exact\n", fast_ms[m] / clear_ms[m],
                exact_ms[m] / clear_ms[m]);
    std::printf("  fast vs exact at t = 20 s: %s\n", r.summary(tolerance).c_str());
  }
  std::printf("detail / smooth: clear air %.2f, inside %.2f fast, %.2f exact\n", clear_ms[0] / clear_ms[1],
              fast_ms[0] / fast_ms[1], exact_ms[0] / exact_ms[1]);
  std::printf("%d samples / 1 (detail): clear air %.1f / %.1f ms (%.2f), inside %.1f / %.1f ms (%.2f)\n", samples,
              clear_ms[0], one_sample_ms[0], clear_ms[0] / one_sample_ms[0], fast_ms[0], one_sample_ms[1],
              fast_ms[0] / one_sample_ms[1]);
  return 0;
}
