// The fast (multi-resolution) dust pass against the exact one on frames
// that stress it: the eye inside the cloud, a big cluster 1-2 b_max away,
// terrain and aircraft silhouettes through dust, a distant cloud, and a
// comparison frame (golden_test.cpp). Each must stay within the golden tolerance of the exact
// frame (max d <= 8, <= 0.5% of pixels with d > 2, mean d <= 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "physics/obscuration.h"
#include "render/image_compare.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/cluster_csv.h"
#include "tools/scene/data_dirs.h"
#include "tools/scene/scene.h"

namespace brownout::render {
namespace {

using physics::Cluster;
using testing::shader_dir;
using testing::shared_context;

const Eigen::Vector3f kDustColor(0.55f, 0.45f, 0.33f);

Cluster cluster(Eigen::Vector3d position, double sigma, double tau0) {
  return testing::cluster_with_depth(position, sigma, tau0, kDustColor);
}

size_t coarse_clusters(const DustDrawStats& s) {
  size_t n = 0;
  for (size_t l = 1; l < s.per_level.size(); ++l) n += s.per_level[l];
  return n;
}

// On a silhouette a coarse cell spans two distances; blind to them, the
// upsampling mixes the far side's dust into the near side (3 and 7 levels
// on the two silhouette frames below). With it, the error must stay what
// interpolation leaves anywhere: the bound of docs/model.md (0.73 level)
// and the rounding of both frames.
constexpr int kSilhouetteMaxDifference = 2;

// Renders fast and exact with one renderer; expects the golden tolerance
// and at most `max_difference`. Returns how many clusters the fast pass
// shaded at a coarse level.
size_t expect_fast_matches_exact(FrameRenderer& renderer, const Camera& cam, RenderSettings s,
                                 const std::vector<Cluster>& clusters,
                                 std::span<const AircraftPose> aircraft = {}, int max_difference = 8) {
  // The smooth Gaussians: the lumps of the detail (dust_detail.h) are
  // filtered at coarse levels, by design (tests/render/dust_detail_test.cpp).
  s.detail = DustDetail::kOff;
  s.exact_dust = true;
  const Image exact = renderer.render(cam, s, clusters, aircraft);
  s.exact_dust = false;
  const Image fast = renderer.render(cam, s, clusters, aircraft);
  const size_t coarse = coarse_clusters(renderer.last_dust_stats());
  const CompareTolerance tolerance;
  const CompareResult r = compare_images(exact, fast, tolerance);
  std::cout << "fast vs exact: " << r.summary(tolerance) << ", " << coarse << " of "
            << renderer.last_dust_stats().drawn << " clusters coarse\n";
  EXPECT_TRUE(r.passed) << r.summary(tolerance);
  EXPECT_LE(r.max_difference, max_difference);
  return coarse;
}

const char* golden_scene(const char* name) {
  static std::string path;
  path = std::string(BROWNOUT_TEST_SOURCE_DIR "/tests/golden/") + name;
  return path.c_str();
}

TEST(MultiResolutionDust, LevelFollowsAngularSize) {
  // 4 cells across sigma at tau0 <= 1: sigma_px = 4 -> 0, 8 -> 1, 16 -> 2;
  // eye inside (L < sigma) counts a radian; capped at the coarsest level.
  EXPECT_EQ(dust_level(1.0, 0.5, 100.0, 400.0), 0);
  EXPECT_EQ(dust_level(1.0, 0.5, 100.0, 799.0), 0);
  EXPECT_EQ(dust_level(1.0, 0.5, 100.0, 800.0), 1);
  EXPECT_EQ(dust_level(1.0, 1.0, 100.0, 1600.0), 2);
  EXPECT_EQ(dust_level(5.0, 0.5, 2.0, 64.0), 4);
  EXPECT_EQ(dust_level(5.0, 0.5, 2.0, 1e6), kDustLevels - 1);
  // Thicker clusters get more samples: sqrt(1 + 2 ln 100) = 3.2 times.
  EXPECT_NEAR(dust_samples_per_sigma(100.0), 4.0 * std::sqrt(1.0 + 2.0 * std::log(100.0)), 1e-12);
  EXPECT_EQ(dust_level(1.0, 100.0, 100.0, 1600.0), 0);
  EXPECT_EQ(dust_level(1.0, 100.0, 100.0, 6400.0), 2);
}

// A golden scene's renderer on the shared context (a RenderJob would make
// its own context current), and its camera.
struct SceneFrame {
  tools::Scene scene;
  std::unique_ptr<FrameRenderer> renderer;
  explicit SceneFrame(const char* name) : scene(tools::load_scene(golden_scene(name))) {
    renderer = std::make_unique<FrameRenderer>(shared_context(), shader_dir(), scene.camera.width,
                                               scene.camera.height, scene.terrain->loaded.get());
  }
};

TEST(MultiResolutionDust, EyeInsideTheCloud) {
  // The eye-inside golden: 3 m up inside the demo cloud, over the terrain.
  SceneFrame f("eye_inside.yaml");
  Camera cam = f.scene.views.front().camera;
  cam.width = f.scene.camera.width;
  cam.height = f.scene.camera.height;
  EXPECT_GT(expect_fast_matches_exact(*f.renderer, cam, f.scene.settings, f.scene.clusters), 50u);
}

TEST(MultiResolutionDust, EyeNearABigCluster) {
  // A thick cluster 1.0-2.0 b_max from the eye over flat ground, with
  // smaller ones in front of and behind it, lit.
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.4f, 0.35f, 0.3f));
  FrameRenderer renderer(shared_context(), shader_dir(), 320, 180, &ground);
  const Cluster big = cluster({0, 0, 6}, 5.0, 3.0);
  const double b_max = physics::cutoff_impact_parameter(big, 1e-3);
  for (double d : {1.0, 1.35, 1.6, 2.0}) {
    std::vector<Cluster> clusters = {big};
    for (int i = 0; i < 12; ++i)
      clusters.push_back(cluster({-12.0 + 2.0 * i, 3.0 * std::sin(i), 1.0 + 0.3 * i}, 0.5 + 0.2 * i, 0.4));
    Camera cam = testing::framed_camera(big.position + Eigen::Vector3d(0.3, -d * b_max, 0.5),
                                        Eigen::Vector3d(4, 0, 4), 320, 180, 60.0);
    SCOPED_TRACE("eye at " + std::to_string(d) + " b_max");
    EXPECT_GT(expect_fast_matches_exact(renderer, cam, RenderSettings{}, clusters), 0u);
  }
}

TEST(MultiResolutionDust, TerrainSilhouetteAgainstTheSkyThroughDust) {
  // A ridge (a wall 10 m high, 30 m away) across the view with big clusters
  // straddling its crest: coarse cells there span rock and sky.
  TriangleMesh ridge = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.4f, 0.35f, 0.3f));
  const uint32_t base = uint32_t(ridge.positions.size());
  ridge.positions.insert(ridge.positions.end(), {{-200, 30, 0}, {200, 30, 0}, {200, 30, 10}, {-200, 30, 10}});
  ridge.normals.insert(ridge.normals.end(), 4, -Eigen::Vector3f::UnitY());
  ridge.colors.insert(ridge.colors.end(), 4, Eigen::Vector3f(0.3f, 0.28f, 0.25f));
  ridge.indices.insert(ridge.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  FrameRenderer renderer(shared_context(), shader_dir(), 320, 180, &ridge);
  std::vector<Cluster> clusters;
  for (int i = 0; i < 7; ++i)
    clusters.push_back(
        cluster({-15.0 + 5.0 * i, 28.0 + 1.5 * (i % 3), 9.0 + 0.5 * (i % 2)}, 4.0, 0.8));
  Camera cam = testing::framed_camera(Eigen::Vector3d(0, 0, 4), Eigen::Vector3d(0, 30, 8), 320, 180, 60.0);
  EXPECT_GT(expect_fast_matches_exact(renderer, cam, RenderSettings{}, clusters, {}, kSilhouetteMaxDifference), 0u);
}

TEST(MultiResolutionDust, AircraftInTheCloud) {
  // The UH-60M hovering inside the demo cloud, seen from 17 m, with thick
  // clusters just beyond it: coarse cells on its outline span the airframe
  // (in front of them) and what lies behind.
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.4f, 0.35f, 0.3f));
  FrameRenderer renderer(shared_context(), shader_dir(), 320, 180, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe);
  std::vector<Cluster> clusters =
      tools::read_cluster_csv(BROWNOUT_TEST_SOURCE_DIR "/scenes/data/demo_cloud.csv", kDustColor);
  for (int i = 0; i < 6; ++i)
    clusters.push_back(cluster({-4.0 + 2.5 * i, 6.0 + 1.5 * (i % 2), 2.0 + 1.2 * (i % 3)}, 2.0, 3.0));
  physics::AircraftState pose;
  pose.position = {0, 0, 4};
  const AircraftPose poses[] = {{id, pose}};
  Camera cam = testing::framed_camera(Eigen::Vector3d(-6, -15, 6), Eigen::Vector3d(0, 0, 3), 320, 180, 50.0);
  // One radiance for every cluster (no self-shadowing): this checks the
  // geometry of the silhouette upsampling. With each cluster lit through
  // the others (cluster_lighting.h), neighbouring cells' radiances differ
  // and a few silhouette pixels (0.03%) differ by up to 13 levels.
  RenderSettings s;
  s.lighting_cells = 0;
  // One level more: the tail rotor's hub, where its blades overlap and the
  // disc is opaque (rotor_blur.h), shows the dust in front of it wholly,
  // and that pass's silhouette error with it (3 levels at one pixel of the
  // frame), which a disc of 35% everywhere used to hide.
  EXPECT_GT(expect_fast_matches_exact(renderer, cam, s, clusters, poses, kSilhouetteMaxDifference + 1), 0u);
}

TEST(MultiResolutionDust, RotorDiscsInBigDust) {
  // A chase view of the UH-60M with big clusters (shaded three to five
  // levels down) in front of, around and behind its disc: the second dust
  // pass, to the disc's distance, is scissored to the disc's rectangle at
  // every level, so the rim's coarse cells must still see the disc's
  // distances only (frame_renderer.cpp, dust_pass.cpp). The airframe is a
  // speck (a model of one small triangle), so that the silhouette
  // upsampling of the main pass, whose error through dust this big is up
  // to 4 levels on the airframe's outline, does not hide the discs'.
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.4f, 0.35f, 0.3f));
  FrameRenderer renderer(shared_context(), shader_dir(), 320, 180, &ground);
  const TriangleMesh speck = testing::speck_mesh(Eigen::Vector3f::Constant(0.2f));
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe, &speck);
  physics::AircraftState pose;
  pose.position = {0, 0, 5};
  const AircraftPose poses[] = {{id, pose}};
  std::vector<Cluster> clusters;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      clusters.push_back(cluster({-16.0 + 8.0 * i, -12.0 + 8.0 * j, 3.0 + 3.0 * ((i + j) % 3)}, 6.0 + i % 3, 0.8));
  Camera cam = testing::framed_camera(Eigen::Vector3d(-4, -28, 12), Eigen::Vector3d(0, 0, 7), 320, 180, 50.0);
  RenderSettings s;
  s.lighting_cells = 0;  // one radiance: this checks the geometry
  EXPECT_GT(expect_fast_matches_exact(renderer, cam, s, clusters, poses, kSilhouetteMaxDifference), 0u);
  size_t deep = 0;
  for (size_t l = 3; l < renderer.last_dust_stats().per_level.size(); ++l) deep += renderer.last_dust_stats().per_level[l];
  EXPECT_GT(deep, 0u) << "no cluster three levels down: the test would not reach the range pyramid";
}

TEST(MultiResolutionDust, DistantCloud) {
  // The demo cloud from 300 m: nearly every cluster stays at full resolution.
  SceneFrame f("terrain_cloud.yaml");
  Camera cam = look_at({40, -290, 40}, {0, 0, 3});
  cam.width = f.scene.camera.width;
  cam.height = f.scene.camera.height;
  cam.vertical_fov_rad = 30.0 * M_PI / 180.0;
  expect_fast_matches_exact(*f.renderer, cam, f.scene.settings, f.scene.clusters);
}

// The comparison frame is in tests/golden/golden_test.cpp: it needs a
// RenderJob, whose own context would leave the shared one not current.

}  // namespace
}  // namespace brownout::render
