// The dust's colour (shaders/dust.frag, resolve.frag): each cluster's light
// weighted by its transmittance from the eye, normalised so that the
// transmittance stays exact. Checked against the emission-absorption
// integral along a ray, and the CPU's mirror of the clusters' radiance
// (render/cluster_radiance.h) against what the GPU draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/cluster_lighting.h"
#include "render/cluster_radiance.h"
#include "render/display_transfer.h"
#include "render_test_support.h"

namespace brownout::render {
namespace {

using physics::Cluster;

RenderSettings colour_settings() {
  RenderSettings s;
  s.detail = DustDetail::kOff;
  s.dither = false;
  s.sun_disc = false;
  return s;
}

// The centre pixel of a 64 x 64 frame looking along +y from the origin.
struct AlongTheAxis {
  FrameRenderer renderer{testing::shared_context(), testing::shader_dir(), 64, 64, nullptr};
  Camera camera = testing::framed_camera({0, 0, 10}, {0, 50, 10}, 64, 64, 30.0);
  std::array<double, 3> centre(const RenderSettings& s, const std::vector<Cluster>& clusters) {
    const Image im = renderer.render(camera, s, clusters);
    // Even size: the four pixels round the centre see the axis alike.
    std::array<double, 3> out{};
    for (int c = 0; c < 3; ++c)
      out[size_t(c)] = 0.25 * (double(im.pixel(31, 31)[c]) + im.pixel(32, 31)[c] +
                               im.pixel(31, 32)[c] + im.pixel(32, 32)[c]);
    return out;
  }
};

TEST(DustColour, AnOpaqueClusterShowsTheRadianceTheCpuMirrorGives) {
  AlongTheAxis v;
  for (const double elevation_deg : {15.0, 60.0})
    for (const Eigen::Vector3f colour :
         {Eigen::Vector3f(0.55f, 0.45f, 0.33f), Eigen::Vector3f(0.2f, 0.5f, 0.8f)}) {
      RenderSettings s = colour_settings();
      const double e = elevation_deg * M_PI / 180.0;
      s.sun_direction =
          Eigen::Vector3f(float(0.6 * std::cos(e)), float(-0.8 * std::cos(e)), float(std::sin(e)));
      // tau(0) = 30: T = 1e-13 through the centre, the frame is the dust's.
      const std::vector<Cluster> one = {
          testing::cluster_with_depth({0, 30, 10}, 2.0, 30.0, colour)};
      const std::vector<ClusterLight> light =
          light_clusters(one, s.sun_direction.cast<double>(), v.camera.position,
                         LightingGrid{s.lighting_cells, s.epsilon});
      const Eigen::Vector3d L = cluster_radiance(one[0], light[0], s, v.camera.position);
      const std::array<double, 3> got = v.centre(s, one);
      for (int c = 0; c < 3; ++c) {
        std::printf("sun %.0f deg, channel %d: radiance %.3f, level %.1f (mirror %.1f)\n",
                    elevation_deg, c, L[c], got[size_t(c)], display_level(L[c]));
        EXPECT_NEAR(got[size_t(c)], display_level(L[c]), 1.0) << elevation_deg << " " << c;
      }
    }
}

TEST(DustColour, AThickCloudShowsItsNearSideAsTheRayIntegralDoes) {
  // Four clusters on the view axis, 6 m apart, opaque-ish (tau 3, 1, 2
  // and 4): the near two reddish, the far two bluish. Along the ray the
  // light is sum_c L_c int k_c(s) exp(-tau(0, s)) ds (emission and
  // absorption, T = e^-10 leaves the sky out), which the near clusters
  // dominate, each by its opacity and what lies in front of it; a mean
  // weighted by optical depth alone (every cluster alike, as before the
  // weights) gives the far ones the same say.
  AlongTheAxis v;
  RenderSettings s = colour_settings();
  std::vector<Cluster> cloud;
  const double depths[4] = {3.0, 1.0, 2.0, 4.0};
  for (int k = 0; k < 4; ++k)
    cloud.push_back(testing::cluster_with_depth(
        {0, 20.0 + 6.0 * k, 10}, 2.0, depths[k],
        k < 2 ? Eigen::Vector3f(0.8f, 0.35f, 0.2f) : Eigen::Vector3f(0.2f, 0.35f, 0.8f)));
  const std::vector<ClusterLight> light =
      light_clusters(cloud, s.sun_direction.cast<double>(), v.camera.position,
                     LightingGrid{s.lighting_cells, s.epsilon});
  std::vector<Eigen::Vector3d> L;
  for (size_t i = 0; i < cloud.size(); ++i)
    L.push_back(cluster_radiance(cloud[i], light[i], s, v.camera.position));
  // The integral, midpoint rule at 1 cm, and the unweighted mean.
  Eigen::Vector3d integral = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
  double tau = 0, total = 0;
  const double ds = 0.01;
  for (double y = 0.5 * ds; y < 60.0; y += ds) {
    double k_here = 0;
    Eigen::Vector3d emitted = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < cloud.size(); ++i) {
      const double sigma = cloud[i].sigma, dy = y - cloud[i].position.y();
      const double k = physics::central_optical_depth(cloud[i]) / (sigma * std::sqrt(2.0 * M_PI)) *
                       std::exp(-0.5 * dy * dy / (sigma * sigma));
      k_here += k;
      emitted += k * L[i];
    }
    integral += emitted * std::exp(-(tau + 0.5 * k_here * ds)) * ds;
    mean += emitted * ds;
    tau += k_here * ds;
    total += k_here * ds;
  }
  mean *= (1.0 - std::exp(-total)) / total;
  const std::array<double, 3> got = v.centre(s, cloud);
  double worst = 0, worst_unweighted = 0;
  for (int c = 0; c < 3; ++c) {
    const double want = display_level(integral[c]), unweighted = display_level(mean[c]);
    std::printf("channel %d: level %.1f, the ray's integral %.1f, the unweighted mean %.1f\n", c,
                got[size_t(c)], want, unweighted);
    worst = std::max(worst, std::abs(got[size_t(c)] - want));
    worst_unweighted = std::max(worst_unweighted, std::abs(unweighted - want));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_GE(worst_unweighted, 4.0 * worst);  // the weights are what the test sees
  // The weights come from the lighting grid: its cells, a numerical
  // parameter, move the frame by less than a level past the default 32.
  std::array<std::array<double, 3>, 3> by_cells{};
  const int cells[3] = {16, 32, 64};
  for (int k = 0; k < 3; ++k) {
    s.lighting_cells = cells[k];
    by_cells[size_t(k)] = v.centre(s, cloud);
    std::printf("lighting grid of %d cells: levels %.1f %.1f %.1f\n", cells[k], by_cells[size_t(k)][0],
                by_cells[size_t(k)][1], by_cells[size_t(k)][2]);
  }
  for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(by_cells[1][size_t(c)] - by_cells[2][size_t(c)]), 1.0) << c;
}

}  // namespace
}  // namespace brownout::render
