// The light reaching each dust cluster (render/cluster_lighting.h): the
// voxel grid's optical depth against the exact sum, converging as it is
// refined; thin dust keeps single scattering; a thick layer is lit on top
// and shadowed underneath; and the picture it makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "render/cluster_lighting.h"
#include "render/image_compare.h"
#include "render_test_support.h"
#include "tools/scene/cluster_csv.h"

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
  // No ground given: none under the dust, no ground's light.
  EXPECT_EQ(l.ground, 0.0f);
  // The ground 10 m below sees the whole sky and sun, and the cluster all
  // of it.
  LightingGrid grid;
  grid.ground_height = [](double, double) { return 0.0; };
  const ClusterLight over_ground = light_clusters(one, kSun, {0, -50, 20}, grid)[0];
  EXPECT_NEAR(over_ground.ground, 1.0, 0.01);
  EXPECT_NEAR(over_ground.ground_sun, 1.0, 0.01);
  // No grid: single scattering, no ground's light.
  grid.cells = 0;
  EXPECT_EQ(light_clusters(one, kSun, {0, -50, 20}, grid)[0].ground, 0.0f);
}

TEST(ClusterLighting, TheGroundUnderAThickLayerIsInItsShadowAndLightsItsUnderside) {
  // The ground's light (docs/model.md, Rendering, step 4): the ground under
  // the layer sees the sun through the whole column of dust above it, the
  // layer's bottom sees the ground close by, its top through the layer.
  // A slab 40 m across and 8 m deep, of clusters small beside its depth.
  std::vector<Cluster> dust;
  std::mt19937 g(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1500; ++i)
    dust.push_back(testing::cluster_with_depth({40 * u(g) - 20, 40 * u(g) - 20, 1.0 + 8.0 * u(g)}, 1.0, 0.4, kDust));
  LightingGrid grid;
  grid.ground_height = [](double, double) { return 0.0; };
  const std::vector<ClusterLight> light = light_clusters(dust, kSun, {0, 0, 60}, grid);
  // And ground farther down, under the grid's floor (the Gaussians' tails
  // reach 3.5 sigma, to z = -2.5): the sun marched in from below it.
  grid.ground_height = [](double, double) { return -6.0; };
  const std::vector<ClusterLight> deep = light_clusters(dust, kSun, {0, 0, 60}, grid);
  double top = 0, bottom = 0, error = 0, deep_error = 0, worst_column = 1;
  int n_top = 0, n_bottom = 0, n = 0;
  for (size_t i = 0; i < dust.size(); ++i) {
    const Eigen::Vector3d p = dust[i].position;
    if (p.head<2>().norm() > 8) continue;  // the slab's middle
    // The reference: the exact column's transmittance from that ground
    // toward the sun.
    const double column = std::exp(-exact_optical_depth(dust, {p.x(), p.y(), 0.0}, kSun));
    error += std::abs(light[i].ground_sun - column);
    deep_error += std::abs(deep[i].ground_sun - std::exp(-exact_optical_depth(dust, {p.x(), p.y(), -6.0}, kSun)));
    worst_column = std::min(worst_column, column);
    ++n;
    if (p.z() > 7.0) {
      top += light[i].ground;
      ++n_top;
    } else if (p.z() < 2.0) {
      bottom += light[i].ground;
      ++n_bottom;
    }
  }
  top /= n_top, bottom /= n_bottom, error /= n, deep_error /= n;
  std::printf("ground light's weight: the slab's bottom %.3f, its top %.3f; the ground's sun against the exact "
              "column: mean error %.4f (column transmittance down to %.4f), %.4f from 6 m down\n",
              bottom, top, error, worst_column, deep_error);
  EXPECT_LT(worst_column, 0.05);  // the slab is thick along the sun
  EXPECT_LT(error, 0.02);
  EXPECT_LT(deep_error, 0.02);
  // The grid's cells, the numerical parameter: the ground's sun converges
  // on the exact column as they are refined, and refining the default (32)
  // moves it by less than the 0.02 tolerance.
  auto ground_sun_error = [&](int cells) {
    LightingGrid refined;
    refined.cells = cells;
    refined.ground_height = [](double, double) { return 0.0; };
    const std::vector<ClusterLight> l = light_clusters(dust, kSun, {0, 0, 60}, refined);
    double e = 0, moved = 0;
    int m = 0;
    for (size_t i = 0; i < dust.size(); ++i) {
      const Eigen::Vector3d p = dust[i].position;
      if (p.head<2>().norm() > 8) continue;
      e += std::abs(l[i].ground_sun - std::exp(-exact_optical_depth(dust, {p.x(), p.y(), 0.0}, kSun)));
      moved += std::abs(l[i].ground_sun - light[i].ground_sun);
      ++m;
    }
    return std::array<double, 2>{e / m, moved / m};
  };
  const auto e16 = ground_sun_error(16), e64 = ground_sun_error(64);
  std::printf("the ground's sun, mean error at 16 / 32 / 64 cells: %.4f / %.4f / %.4f; 64 moves the default's by %.4f\n",
              e16[0], error, e64[0], e64[1]);
  EXPECT_LT(e64[0], error);
  EXPECT_LT(error, e16[0]);
  EXPECT_LT(e64[1], 0.02);
  EXPECT_GT(bottom, 1.5 * top);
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
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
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

TEST(ClusterLighting, AThickCloudSeenFromTheSunSideIsBrighterThanTheGroundBesideIt) {
  // The look check: dust of the ground's own colour, tau(0) = 4
  // through each cluster's centre, seen from the sun's side; the sunlit
  // cloud must stand out brighter than the sunlit ground beside it (single
  // scattering alone made it darker: mineral dust scatters forward).
  const Eigen::Vector3f soil(0.55f, 0.47f, 0.36f);
  const TriangleMesh ground = testing::flat_ground(400, 0.0, soil);
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  RenderSettings s;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  std::vector<Cluster> cloud;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) cloud.push_back(testing::cluster_with_depth({3.0 * i, 3.0 * j, 6}, 3.0, 4.0, soil));
  // From the sun's side, 45 degrees round from it, 40 m out.
  const Eigen::Vector3d target(0, 0, 6);
  const Eigen::Vector3d from = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()) * sun;
  Camera camera =
      testing::framed_camera(target + 40.0 * Eigen::Vector3d(from.x(), from.y(), 0.6).normalized(),
                             target, 320, 180, 50.0);
  // The mean over 11 x 11 pixels about a point: with the dust's detail
  // (its lumps, each lit on its sunward side) one pixel is one lump's face.
  auto grey = [&](const Image& im, const Eigen::Vector3d& world) {
    const Eigen::Vector2i p = testing::pixel_of(camera, world);
    double sum = 0;
    for (int y = p.y() - 5; y <= p.y() + 5; ++y)
      for (int x = p.x() - 5; x <= p.x() + 5; ++x) {
        const size_t k = (size_t(y) * 320 + size_t(x)) * 4;
        sum += (im.rgba[k] + im.rgba[k + 1] + im.rgba[k + 2]) / 3.0;
      }
    return sum / 121.0;
  };
  // The ground beside the cloud, off its shadow (which falls away from the sun).
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(from.x(), from.y(), 0).normalized());
  for (const DustDetail detail : {DustDetail::kLit, DustDetail::kOff}) {
    s.detail = detail;
    const Image im = renderer.render(camera, s, cloud);
    const double cloud_grey = grey(im, target), ground_grey = grey(im, 20.0 * across);
    std::printf("sunlit cloud of the ground's colour, tau(0) = 4%s: grey %.1f; the ground beside it %.1f\n",
                detail == DustDetail::kOff ? ", smooth" : ", detail", cloud_grey, ground_grey);
    EXPECT_GT(cloud_grey, ground_grey);
  }
}

// The clouds' shadow (SunShadow): its optical depth at ground points under
// the demo cloud against the exact column, converging as the grid is refined.
double shadow_transmittance_error(const std::vector<Cluster>& cloud, int cells) {
  SunShadow shadow;
  light_clusters(cloud, kSun, {0, -80, 20}, LightingGrid{cells}, &shadow);
  double sum = 0;
  int n = 0;
  for (double x = -40; x <= 40; x += 4)
    for (double y = -40; y <= 60; y += 4) {
      const Eigen::Vector3d p(x, y, 0.0);
      sum += std::pow(std::exp(-shadow.optical_depth(p)) - std::exp(-exact_optical_depth(cloud, p, kSun)), 2);
      ++n;
    }
  return std::sqrt(sum / n);
}

TEST(ClusterLighting, ShadowOnTheGroundConvergesToTheExactColumn) {
  const std::vector<Cluster> cloud =
      tools::read_cluster_csv(BROWNOUT_TEST_SOURCE_DIR "/scenes/data/demo_cloud.csv", kDust);
  const int cells = LightingGrid{}.cells;
  const double e16 = shadow_transmittance_error(cloud, cells / 2), e = shadow_transmittance_error(cloud, cells),
               e2 = shadow_transmittance_error(cloud, 2 * cells), e4 = shadow_transmittance_error(cloud, 4 * cells);
  std::printf("ground shadow transmittance RMS error: %.4f (%d cells), %.4f (%d, default), %.4f (%d), %.4f (%d)\n",
              e16, cells / 2, e, cells, e2, 2 * cells, e4, 4 * cells);
  EXPECT_LT(e, 0.02);
  EXPECT_LT(std::abs(e - e2), 0.02);
  EXPECT_LT(e2, e);
  EXPECT_LT(e4, e2);
  // Beside the cloud and above it there is no shadow; below it, all of it.
  SunShadow shadow;
  light_clusters(cloud, kSun, {0, -80, 20}, LightingGrid{}, &shadow);
  EXPECT_EQ(shadow.optical_depth({500, 500, 0}), 0.0);
  EXPECT_EQ(shadow.optical_depth(Eigen::Vector3d(0, 0, 2) + 300.0 * kSun), 0.0);
  // Far below, the whole column, however far (a line through the cloud's
  // densest part: exact tau 8.3, the grid's cells 2.5 m across make it 9.6;
  // both leave less than 3e-4 of the sun).
  const Eigen::Vector3d deep = Eigen::Vector3d(0, 0, 2) - 300.0 * kSun;
  EXPECT_DOUBLE_EQ(shadow.optical_depth(deep), shadow.optical_depth(deep - 300.0 * kSun));
  EXPECT_NEAR(std::exp(-shadow.optical_depth(deep)), std::exp(-exact_optical_depth(cloud, deep, kSun)), 0.02);
  EXPECT_GT(exact_optical_depth(cloud, deep, kSun), 4.0);
}

TEST(ClusterLighting, TheGroundUnderAThickCloudIsInItsShadow) {
  // One cluster 25 m up in the default sun (60 degrees up); the eye low on
  // the far side of its shadow, so that no ray to the ground it compares
  // passes near the dust. The same pixels are compared with and without the
  // cluster: the check, ground under a cloud with sun optical depth
  // >= 1 at most 0.6 x as bright as outside its shadow, follows from the
  // sun's share of the light (0.866 of 1.2 here: exp(-1) leaves 0.54).
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  RenderSettings s;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  const Eigen::Vector3d centre(0, 0, 25);
  const Eigen::Vector3d under = centre - (centre.z() / sun.z()) * sun;  // the shadow's centre
  const Eigen::Vector3d away = -Eigen::Vector3d(sun.x(), sun.y(), 0).normalized();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(away);
  Camera camera = testing::framed_camera(under + 40.0 * away + Eigen::Vector3d(0, 0, 8), under, 320, 180, 60.0);
  const Image clear = renderer.render(camera, s, {});
  for (const double tau : {1.0, 3.0}) {
    const std::vector<Cluster> cloud = {testing::cluster_with_depth(centre, 3.0, tau, kDust)};
    const Image shaded = renderer.render(camera, s, cloud);
    const double in_shadow = testing::row_brightness(shaded, camera, under) / testing::row_brightness(clear, camera, under);
    const double beside = testing::row_brightness(shaded, camera, under + 15.0 * side) / testing::row_brightness(clear, camera, under + 15.0 * side);
    const double expected = (s.ambient.mean() + s.sun_color.mean() * sun.z() * std::exp(-tau)) /
                            (s.ambient.mean() + s.sun_color.mean() * sun.z());
    std::printf("sun optical depth %.0f: ground in the shadow %.3f as bright as clear (expected %.3f), beside it %.3f\n", tau,
                in_shadow, expected, beside);
    EXPECT_LE(in_shadow, 0.6);
    EXPECT_NEAR(in_shadow, expected, 0.03);
    EXPECT_NEAR(beside, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace brownout::render
