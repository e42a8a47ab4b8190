// Golden images (docs/model.md, Tests): each tests/golden/NAME.yaml is rendered
// (its last frame)
// and compared with NAME.png under the metric, tolerance from NAME.json.
// A failure writes the actual and diff images to the build's golden-output/
// and prints one summary line. A missing golden writes the actual image and
// fails; UPDATE_GOLDENS=1 (or --update-goldens) rewrites goldens on purpose.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include "render/image_compare.h"
#include "render/png_writer.h"
#include "tools/job/render_job.h"
#include "tools/scene/scene.h"

namespace brownout {
namespace {

namespace fs = std::filesystem;

bool g_update = false;

const fs::path kGoldenDir = BROWNOUT_TEST_SOURCE_DIR "/tests/golden";
const fs::path kOutputDir = fs::path(BROWNOUT_TEST_BINARY_DIR) / "golden-output";

std::vector<std::string> golden_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kGoldenDir))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

render::CompareTolerance read_tolerance(const fs::path& sidecar) {
  render::CompareTolerance t;
  if (!fs::exists(sidecar)) return t;
  const YAML::Node n = YAML::LoadFile(sidecar.string());  // JSON is YAML
  if (const YAML::Node tol = n["tolerance"]) {
    if (tol["max_difference"]) t.max_difference = tol["max_difference"].as<int>();
    if (tol["max_fraction_above_2"]) t.max_fraction_above_2 = tol["max_fraction_above_2"].as<double>();
    if (tol["max_mean_difference"]) t.max_mean_difference = tol["max_mean_difference"].as<double>();
  }
  return t;
}

void write_sidecar(const fs::path& sidecar, const render::CompareTolerance& t,
                   const render::GlContext& context) {
  std::ofstream out(sidecar);
  out << "{\n  \"tolerance\": {\"max_difference\": " << t.max_difference
      << ", \"max_fraction_above_2\": " << t.max_fraction_above_2
      << ", \"max_mean_difference\": " << t.max_mean_difference << "},\n"
      << "  \"gl_renderer\": \"" << context.renderer() << "\",\n"
      << "  \"gl_version\": \"" << context.version() << "\"\n}\n";
}

render::Image render_golden_scene(const std::string& name, render::GlBackend backend,
                                  std::string* renderer_out = nullptr) {
  const tools::Scene scene = tools::load_scene(kGoldenDir / (name + ".yaml"));
  tools::RenderJob job(scene, backend, BROWNOUT_TEST_SOURCE_DIR "/shaders");
  if (renderer_out) *renderer_out = job.context().renderer();
  return job.render_frame(scene.frame_count - 1);
}

// Compares with the golden; on failure writes actual and diff images.
void check_against_golden(const std::string& name, const render::Image& actual,
                          const std::string& label) {
  const fs::path golden = kGoldenDir / (name + ".png");
  fs::create_directories(kOutputDir);
  const fs::path actual_path = kOutputDir / (name + label + ".actual.png");
  if (!fs::exists(golden)) {
    render::write_png_atomic(actual_path, actual);
    FAIL() << "golden " << golden << " is missing; the actual image is at " << actual_path
           << " (run with UPDATE_GOLDENS=1 to accept it)";
  }
  const render::CompareTolerance tolerance = read_tolerance(kGoldenDir / (name + ".json"));
  const render::Image expected = render::read_png(golden);
  const render::CompareResult r = render::compare_images(expected, actual, tolerance);
  std::cout << "golden " << name << label << ": " << r.summary(tolerance) << "\n";
  if (!r.passed) {
    render::write_png_atomic(actual_path, actual);
    render::write_png_atomic(kOutputDir / (name + label + ".diff.png"),
                             render::difference_image(expected, actual));
    ADD_FAILURE() << "golden " << name << label << " differs: " << r.summary(tolerance)
                  << "; actual and diff in " << kOutputDir;
  }
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, OsmesaMatchesGolden) {
  const std::string name = GetParam();
  const tools::Scene scene = tools::load_scene(kGoldenDir / (name + ".yaml"));
  tools::RenderJob job(scene, render::GlBackend::kOsmesa, BROWNOUT_TEST_SOURCE_DIR "/shaders");
  // The scene's last frame (a physics golden flies up to it).
  const render::Image actual = job.render_frame(scene.frame_count - 1);
  if (g_update) {
    const fs::path sidecar = kGoldenDir / (name + ".json");
    render::write_png_atomic(kGoldenDir / (name + ".png"), actual);
    write_sidecar(sidecar, read_tolerance(sidecar), job.context());
    std::cout << "updated golden " << name << "\n";
    return;
  }
  check_against_golden(name, actual, "");
}

TEST_P(Golden, EglMatchesTheSameGolden) {
  if (g_update) GTEST_SKIP() << "goldens are written from OSMesa";
  check_against_golden(GetParam(), render_golden_scene(GetParam(), render::GlBackend::kEgl),
                       ".egl");
}

TEST_P(Golden, RenderingTwiceIsBitIdentical) {
  const tools::Scene scene = tools::load_scene(kGoldenDir / (GetParam() + ".yaml"));
  tools::RenderJob job(scene, render::GlBackend::kOsmesa, BROWNOUT_TEST_SOURCE_DIR "/shaders");
  const render::Image first = job.render_frame(scene.frame_count - 1);
  const render::Image second = job.render_frame(scene.frame_count - 1);
  EXPECT_TRUE(first.rgba == second.rgba);
  // And through a fresh renderer, as a second run of the program would.
  EXPECT_TRUE(first.rgba == render_golden_scene(GetParam(), render::GlBackend::kOsmesa).rgba);
}

// The multi-resolution dust pass against the exact one on a comparison
// frame (two panels and the strip, compare_small at 2 s), within the golden
// tolerance; the other frames are in tests/render/multiresolution_dust_test.cpp.
TEST(FastDustPass, ComparisonFrameMatchesTheExactPass) {
  tools::Scene scene = tools::load_scene(kGoldenDir / "compare_small.yaml");
  tools::RenderJob job(scene, render::GlBackend::kOsmesa, BROWNOUT_TEST_SOURCE_DIR "/shaders");
  const int k = 60;
  scene.settings.detail = render::DustDetail::kOff;  // the smooth Gaussians: exactness
  scene.settings.exact_dust = true;
  const render::Image exact = job.render_frame(k);
  scene.settings.exact_dust = false;
  const render::Image fast = job.render_frame(k);
  const render::CompareTolerance tolerance;
  const render::CompareResult r = render::compare_images(exact, fast, tolerance);
  std::cout << "fast vs exact: " << r.summary(tolerance) << "\n";
  EXPECT_TRUE(r.passed) << r.summary(tolerance);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(golden_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace brownout

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* env = std::getenv("UPDATE_GOLDENS");
  brownout::g_update = env && std::strcmp(env, "0") != 0 && *env;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--update-goldens")) brownout::g_update = true;
  return RUN_ALL_TESTS();
}
