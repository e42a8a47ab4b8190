// The light reaching each dust cluster (render/cluster_lighting.h): the
// voxel grid's optical depth against the exact sum, converging as it is
// refined; thin dust keeps single scattering; a thick layer is lit on top
// and shadowed underneath; and the picture it makes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "render/cluster_lighting.h"
#include "render/image_compare.h"
#include "render_test_support.h"
#include "tools/cluster_csv.h"

namespace brownout::render {
namespace {

using physics::Cluster;

const Eigen::Vector3f kDust(0.8f, 0.7f, 0.55f);
const Eigen::Vector3d kSun = Eigen::Vector3d(0.53, -0.63, 0.57).normalized();

// A dust layer 60 m across hugging the ground, optically thick sideways
// and upward (the demo's hover ring, simplified).
std::vector<Cluster> layer() {
  std::vector<Cluster> out;
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 600; ++i)
    out.push_back(testing::cluster_with_depth({30 * u(g), 30 * u(g), 1.5 + 0.8 * u(g)}, 2.5, 0.4, kDust));
  return out;
}

// Transmittance towards the sun, grid against exact, at the demo cloud's
// clusters: RMS over 200 of them.
double transmittance_error(const std::vector<Cluster>& cloud, int cells) {
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < cloud.size(); i += cloud.size() / 200 + 1) points.push_back(cloud[i].position);
  const std::vector<double> grid = grid_optical_depth(cloud, points, kSun, LightingGrid{cells});
  double sum = 0;
  for (size_t k = 0; k < points.size(); ++k)
    sum += std::pow(std::exp(-grid[k]) - std::exp(-exact_optical_depth(cloud, points[k], kSun)), 2);
  return std::sqrt(sum / double(points.size()));
}

TEST(ClusterLighting, GridOpticalDepthConvergesToTheExactSum) {
  const std::vector<Cluster> cloud =
      tools::read_cluster_csv(BROWNOUT_TEST_SOURCE_DIR "/scenes/data/demo_cloud.csv", kDust);
  const int cells = LightingGrid{}.cells;
  const double e16 = transmittance_error(cloud, cells / 2), e = transmittance_error(cloud, cells),
               e2 = transmittance_error(cloud, 2 * cells), e4 = transmittance_error(cloud, 4 * cells);
  std::printf("sun transmittance RMS error: %.4f (%d cells), %.4f (%d, default), %.4f (%d), %.4f (%d)\n", e16,
              cells / 2, e, cells, e2, 2 * cells, e4, 4 * cells);
  // The default is within 0.02 of the exact transmittance (5 of 255 grey
  // levels at full sun), refining it changes that by less, and every
  // refinement brings it closer.
  EXPECT_LT(e, 0.02);
  EXPECT_LT(std::abs(e - e2), 0.02);
  EXPECT_LT(e, e16);
  EXPECT_LT(e2, e);
  EXPECT_LT(e4, e2);
}

TEST(ClusterLighting, ThinDustIsSingleScatteringInFullSun) {
  const std::vector<Cluster> one = {testing::cluster_with_depth({0, 0, 10}, 3.0, 0.01, kDust)};
  const ClusterLight l = light_clusters(one, kSun, {0, -50, 20})[0];
  EXPECT_NEAR(l.sun[0], 1.0, 0.01);
  for (int o = 1; o < kPhaseSlots; ++o) EXPECT_LT(l.sun[size_t(o)], 0.01);
  EXPECT_NEAR(l.sky, 1.0, 0.01);
}

TEST(ClusterLighting, ThickLayerIsLitOnTopAndDarkBelow) {
  const std::vector<Cluster> dust = layer();
  // Seen from above on the sun's side, and from below the layer's middle
  // (an eye at the ground under it looking up).
  const std::vector<ClusterLight> above = light_clusters(dust, kSun, {0, 0, 60});
  const std::vector<ClusterLight> below = light_clusters(dust, kSun, {0, 0, 0.1});
  double top = 0, bottom = 0, multiple = 0;
  int n = 0;
  for (size_t i = 0; i < dust.size(); ++i) {
    if (dust[i].position.head<2>().norm() > 15) continue;  // the layer's middle
    top += above[i].sun[0];
    bottom += below[i].sun[0];
    multiple += above[i].sun[1];
    ++n;
  }
  top /= n, bottom /= n, multiple /= n;
  std::printf("layer's middle: sun weight seen from above %.3f, from below %.3f; second order %.3f\n", top,
              bottom, multiple);
  EXPECT_GT(top, 2.0 * bottom);
  EXPECT_LT(bottom, 0.2);
  // Thick: light scattered once scatters again. The second order's weight
  // b P exp(-a tau_sun) is 0.5 x P x 0.5 at the top's tau_sun ~ 1.4 for P
  // near 1 (thin dust: below 0.01, the test above).
  EXPECT_GT(multiple, 0.15);
}

TEST(ClusterLighting, ThickDustSeenFromTheSunIsBrighterThanSingleScatteringMakesIt) {
  // The complaint it answers: from above on the sun's side a thick cloud
  // came out darker than the ground. With the octaves and the skin it is
  // brighter than single scattering alone made it, and its underside seen
  // from below darker than its top seen from above.
  const TerrainMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 160, 90, &ground);
  const std::vector<Cluster> dust = layer();
  RenderSettings s;
  s.sun_direction = kSun.cast<float>();
  Camera from_sun = look_at(Eigen::Vector3d(0, 0, 1.5) + 70.0 * kSun, {0, 0, 1.5});
  from_sun.width = 160;
  from_sun.height = 90;
  from_sun.vertical_fov_rad = 20.0 * M_PI / 180.0;  // all layer
  auto mean_grey = [](const Image& im) {
    double sum = 0;
    for (size_t k = 0; k < im.rgba.size(); k += 4) sum += im.rgba[k] + im.rgba[k + 1] + im.rgba[k + 2];
    return sum / (3.0 * im.rgba.size() / 4);
  };
  const double lit = mean_grey(renderer.render(from_sun, s, dust));
  RenderSettings single = s;
  single.lighting_cells = 0;
  const double flat = mean_grey(renderer.render(from_sun, single, dust));
  std::printf("layer from the sun: mean grey %.1f with the octaves, %.1f single scattering\n", lit, flat);
  EXPECT_GT(lit, flat + 5.0);
}

}  // namespace
}  // namespace brownout::render
