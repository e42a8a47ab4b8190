// The dust pass against the closed-form optical depth (docs/model.md, Obscuration, eqs. 3-5):
// in unlit mode over black, a white cluster's pixel is 255 (1 - T), so the
// transmittance can be read back from every pixel and compared with
// physics/obscuration.h evaluated on the pixel's exact ray.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "physics/obscuration.h"
#include "render/dust_pass.h"
#include "render/framebuffer.h"
#include "render/image_compare.h"
#include "render_test_support.h"

namespace brownout::render {
namespace {

using physics::Cluster;
using testing::shared_context;
using testing::shader_dir;

// Tolerance of the tests: 2/255, as the issue sets. The float shader's error
// is far smaller (A&S 7.1.26 is good to 1.5e-7; float b^2 and exp to ~1e-6),
// so what remains is the 8-bit rounding of the output (<= 0.5 level).
constexpr double kTolerance = 2.0;

Cluster white_cluster(Eigen::Vector3d position, double sigma, double tau0) {
  return testing::cluster_with_depth(position, sigma, tau0, Eigen::Vector3f::Ones());
}

// Expected 8-bit value of a white dust pixel over black for one pixel ray.
double expected_level(const std::vector<Cluster>& clusters, const Eigen::Vector3d& eye,
                      const Eigen::Vector3d& ray, double s_end) {
  return 255.0 * (1.0 - physics::transmittance_along_segment(clusters, eye, ray, 0.0, s_end));
}

struct Comparison {  // NOLINT
  double max_error = 0;     // over pixels that must be covered
  int checked = 0;
  int uncovered_beyond = 0;  // pixels past the cutoff that were not drawn
};

// Compares every pixel with the closed form. Pixels whose line optical depth
// is below `epsilon` x 1.05 (the cutoff, with margin for float rounding) may
// be left undrawn; all others must match.
Comparison compare_all_pixels(const Image& image, const Camera& cam,
                              const std::vector<Cluster>& clusters, double epsilon,
                              double ground_z = -std::numeric_limits<double>::infinity()) {
  Comparison cmp;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector3d d = cam.pixel_ray(x, y);
      double s_end = std::numeric_limits<double>::infinity();
      if (std::isfinite(ground_z) && d.z() < 0) s_end = (ground_z - cam.position.z()) / d.z();
      double line_tau = 0;
      for (const Cluster& c : clusters) {
        const Eigen::Vector3d co = c.position - cam.position;
        line_tau += physics::optical_depth_at_impact(c, co.cross(d).norm());
      }
      const double expected = expected_level(clusters, cam.position, d, s_end);
      const double actual = image.pixel(x, y)[0];
      if (line_tau < epsilon * 1.05) {
        if (actual == 0) ++cmp.uncovered_beyond;
        continue;
      }
      cmp.max_error = std::max(cmp.max_error, std::abs(actual - expected));
      ++cmp.checked;
    }
  return cmp;
}

Image render(const Camera& cam, const std::vector<Cluster>& clusters, const RenderSettings& s,
             const TriangleMesh* terrain = nullptr) {
  FrameRenderer renderer(shared_context(), shader_dir(), cam.width, cam.height, terrain);
  return renderer.render(cam, s, clusters);
}

// The pixel whose ray passes closest to impact parameter b of the cluster.
std::pair<int, int> pixel_at_impact(const Camera& cam, const Cluster& c, double b) {
  double best = 1e30;
  std::pair<int, int> at{0, 0};
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double bb = (c.position - cam.position).cross(cam.pixel_ray(x, y)).norm();
      if (std::abs(bb - b) < best) {
        best = std::abs(bb - b);
        at = {x, y};
      }
    }
  return at;
}

TEST(DustPass, DistantClusterMatchesClosedFormAtZeroOneTwoSigma) {
  const Cluster c = white_cluster({0, 0, 10}, 5.0, 4.0);
  Camera cam = look_at({0, -200, 10}, c.position);
  cam.width = 160;
  cam.height = 120;
  cam.vertical_fov_rad = 0.2;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  for (double b : {0.0, 5.0, 10.0}) {
    const auto [x, y] = pixel_at_impact(cam, c, b);
    const double expected =
        expected_level(clusters, cam.position, cam.pixel_ray(x, y), std::numeric_limits<double>::infinity());
    EXPECT_NEAR(image.pixel(x, y)[0], expected, kTolerance) << "b = " << b;
  }
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
  EXPECT_GT(cmp.checked, 1000);
  EXPECT_LE(cmp.max_error, kTolerance);
}

TEST(DustPass, ObliqueRaysNearTheBillboardEdgeAreCovered) {
  // Seen from 1.5 b_max, rays near the cone's edge meet the centroid plane
  // well outside b_max: a quad of half-size b_max would miss them. A coarse
  // epsilon makes the missed optical depth visible (tau ~ 0.1 at the edge).
  const double epsilon = 0.05;
  const Cluster c = white_cluster({3, 2, 8}, 2.0, 4.0);
  const double b_max = physics::cutoff_impact_parameter(c, epsilon);
  const Eigen::Vector3d view_dir = Eigen::Vector3d(0.3, 1, 0.2).normalized();
  Camera cam = look_at(c.position - 1.5 * b_max * view_dir, c.position);
  cam.width = 200;
  cam.height = 200;
  cam.vertical_fov_rad = 2.0;  // 115 deg: the whole cone (half-angle 41.8 deg) in view
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings(float(epsilon)));
  const Comparison cmp = compare_all_pixels(image, cam, clusters, epsilon);
  EXPECT_GT(cmp.checked, 10000);
  EXPECT_LE(cmp.max_error, kTolerance);
}

TEST(DustPass, LargeBillboardCloseToTheEyeMatchesClosedForm) {
  // A faint, wide cluster 1.3 b_max from the eye, off the view axis: its
  // billboard spans most of the screen with corners at very different
  // depths (this geometry once gave NaN through llvmpipe's noperspective
  // interpolation; see dust.vert).
  const Cluster c = white_cluster({22.362, 6.807, 1.182}, 2.514, 0.225);
  Camera cam = from_attitude({14, 0, 3}, 60.0 * M_PI / 180.0, -5.0 * M_PI / 180.0, 0.0);
  cam.width = 320;
  cam.height = 180;
  cam.vertical_fov_rad = 60.0 * M_PI / 180.0;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
  EXPECT_GT(cmp.checked, 5000);
  EXPECT_LE(cmp.max_error, kTolerance);
}

// Billboards seen from 1-2 b_max, the near-eye shader's range: the octagon
// then reaches far off screen. The issue-12 reproducer read 193 at pixel
// (600, 295) of a black cluster over a white sky where the closed form gives
// 81, with straight-edged seams along one of the octagon's triangles. These
// run against a tighter bound than the rest, one level: what is left is the
// 8-bit rounding (half a level) and the float shader's ~1e-6.
constexpr double kSeamTolerance = 1.0;

TEST(DustPass, NearEyeBillboardHasNoSeam) {
  Cluster c;
  c.position = {0, 0, 20};
  c.sigma = 5;
  c.count = 1.875e11;
  c.diameter = 4e-5;
  c.color = Eigen::Vector3f::Ones();
  Camera cam = look_at({-9.238218, -25.381796, 20}, {-9.238218, 0, 20});
  cam.width = 640;
  cam.height = 360;
  cam.vertical_fov_rad = 40.0 * M_PI / 180.0;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  // White dust over black reads 255 (1 - T): 174 there, not 62.
  const double expected =
      expected_level(clusters, cam.position, cam.pixel_ray(600, 295), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(expected, 255.0 - 81.0, 1.0);
  EXPECT_NEAR(image.pixel(600, 295)[0], expected, kSeamTolerance);
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
  EXPECT_GT(cmp.checked, 100000);
  EXPECT_LE(cmp.max_error, kSeamTolerance);
}

TEST(DustPass, NearEyeBillboardSweepMatchesClosedForm) {
  // Eye 1.0-2.0 b_max from the centroid, the centroid 0-60 deg off the view
  // axis, in two directions of offset (sideways, and sideways and down).
  const Cluster c = white_cluster({0, 0, 20}, 5.0, 3.0);
  const double b_max = physics::cutoff_impact_parameter(c, 1e-3);
  const std::vector<Cluster> clusters = {c};
  for (double d : {1.0, 1.1, 1.25, 1.35, 1.45, 1.6, 1.8, 2.0})
    for (double angle_deg : {0.0, 20.0, 40.0, 60.0})
      for (double tilt_deg : {0.0, 35.0}) {
        if (angle_deg == 0.0 && tilt_deg > 0.0) continue;
        const double a = angle_deg * M_PI / 180.0, t = tilt_deg * M_PI / 180.0;
        // Eye at distance d b_max; the view axis turned by `a` from the
        // direction to the centroid, about an axis tilted by `t` from z
        // towards x.
        const Eigen::Vector3d eye = c.position - d * b_max * Eigen::Vector3d(0, 1, 0);
        const Eigen::Vector3d to_c = (c.position - eye).normalized();
        const Eigen::Vector3d ahead = Eigen::AngleAxisd(a, Eigen::Vector3d(std::sin(t), 0, std::cos(t))) * to_c;
        Camera cam = look_at(eye, eye + ahead);
        cam.width = 160;
        cam.height = 90;
        cam.vertical_fov_rad = 40.0 * M_PI / 180.0;
        const Image image = render(cam, clusters, testing::unlit_settings());
        const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
        EXPECT_LE(cmp.max_error, kSeamTolerance)
            << "eye at " << d << " b_max, " << angle_deg << " deg off axis, tilt " << tilt_deg;
      }
}

TEST(DustPass, EyeAtCentreSeesHalfTheLineDepthEverywhere) {
  const Cluster c = white_cluster({0, 0, 20}, 6.0, 3.0);
  Camera cam = look_at(c.position, c.position + Eigen::Vector3d(1, 1, -0.2));
  cam.width = 96;
  cam.height = 64;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  // Half space: tau = tau0 [Phi(inf) - Phi(0)] = tau0 / 2 on every ray.
  const double expected = 255.0 * (1.0 - std::exp(-1.5));
  for (int y = 0; y < cam.height; y += 7)
    for (int x = 0; x < cam.width; x += 5)
      EXPECT_NEAR(image.pixel(x, y)[0], expected, kTolerance) << x << "," << y;
}

TEST(DustPass, EyeInsideOffCentreMatchesPhiFactor) {
  const Cluster c = white_cluster({0, 0, 20}, 6.0, 3.0);
  Camera cam = look_at(c.position + Eigen::Vector3d(4, -3, 2), c.position + Eigen::Vector3d(0, 10, 0));
  cam.width = 128;
  cam.height = 96;
  cam.vertical_fov_rad = 1.6;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
  EXPECT_EQ(cmp.checked, cam.width * cam.height);
  EXPECT_LE(cmp.max_error, kTolerance);
}

TEST(DustPass, ClusterOnTheGroundIsHalfHidden) {
  const Cluster c = white_cluster({0, 0, 0}, 4.0, 3.0);
  const TriangleMesh ground = testing::flat_ground(500, 0.0, Eigen::Vector3f::Zero());
  Camera cam = look_at({0, -60, 25}, c.position);
  cam.width = 160;
  cam.height = 120;
  cam.vertical_fov_rad = 0.5;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings(), &ground);
  // The ray through the centroid ends on the ground right there: it sees
  // Phi(0) - Phi(-s/sigma) ~ 1/2 of its line optical depth. A pixel's ray
  // misses the centroid by up to half a pixel (0.14 m across, 0.3 m along
  // the ground here), so the visible share lies within 0.5 +- 0.05.
  const auto [x, y] = pixel_at_impact(cam, c, 0.0);
  const double visible_tau = -std::log(1.0 - image.pixel(x, y)[0] / 255.0);
  EXPECT_NEAR(visible_tau / 3.0, 0.5, 0.05);
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3, 0.0);
  EXPECT_GT(cmp.checked, 5000);
  EXPECT_LE(cmp.max_error, kTolerance);
}

TEST(DustPass, OnlyClustersWhollyInFrontOfTheTerrainSkipReadingIt) {
  // A column of clusters from the ground up, seen obliquely over flat
  // ground and against the sky: those whose every ray meets the ground (or
  // nothing) past 5.5 sigma beyond their closest approach are drawn without
  // reading the terrain's distance; the ones the ground cuts are clipped.
  // Either way every pixel matches the closed form with the ground.
  const TriangleMesh ground = testing::flat_ground(500, 0.0, Eigen::Vector3f::Zero());
  std::vector<Cluster> clusters;
  for (int k = 0; k < 6; ++k) clusters.push_back(white_cluster({6.0 * k - 15, 0, 0.5 + 4.0 * k}, 1.0, 0.6));
  Camera cam = look_at({0, -70, 12}, {0, 0, 8});
  cam.width = 320;
  cam.height = 240;
  cam.vertical_fov_rad = 0.6;
  FrameRenderer renderer(shared_context(), shader_dir(), cam.width, cam.height, &ground);
  const Image image = renderer.render(cam, testing::unlit_settings(), clusters);
  const DustDrawStats& stats = renderer.last_dust_stats();
  EXPECT_EQ(stats.drawn, clusters.size());
  // The ground cuts the lowest (0.5 m up, sigma 1 m): clipped. The top ones
  // stand against the ground 60 m or more behind them, or the sky.
  EXPECT_GE(stats.unclipped, 3u);
  EXPECT_LT(stats.unclipped, clusters.size());
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3, 0.0);
  EXPECT_GT(cmp.checked, 2000);
  EXPECT_LE(cmp.max_error, kTolerance);
  std::printf("unclipped %zu of %zu, max error %.2f levels over %d pixels\n", stats.unclipped, stats.drawn,
              cmp.max_error, cmp.checked);
}

TEST(DustPass, OverlappingClustersMultiplyInEitherOrder) {
  const Cluster a = white_cluster({0, 0, 10}, 5.0, 1.5);
  Cluster b = white_cluster({3, 4, 11}, 3.0, 2.0);
  Camera cam = look_at({0, -80, 10}, {1.5, 2, 10.5});
  cam.width = 160;
  cam.height = 120;
  cam.vertical_fov_rad = 0.5;
  const RenderSettings s = testing::unlit_settings();
  const Image ab = render(cam, {a, b}, s), ba = render(cam, {b, a}, s);
  const Image only_a = render(cam, {a}, s), only_b = render(cam, {b}, s);
  double worst = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double t_a = 1.0 - only_a.pixel(x, y)[0] / 255.0;
      const double t_b = 1.0 - only_b.pixel(x, y)[0] / 255.0;
      const double product = 255.0 * (1.0 - t_a * t_b);
      worst = std::max(worst, std::abs(ab.pixel(x, y)[0] - product));
      EXPECT_EQ(ab.pixel(x, y)[0], ba.pixel(x, y)[0]);
    }
  // Each single-cluster read-back carries up to half a level of rounding.
  EXPECT_LE(worst, kTolerance);
  EXPECT_LE(compare_all_pixels(ab, cam, {a, b}, 1e-3).max_error, kTolerance);
}

TEST(DustPass, ColouredDustOverBackgroundIsLinearMix) {
  // pixel = background T + dust colour (1 - T), exactly, in linear 8-bit.
  Cluster c = white_cluster({0, 0, 0}, 5.0, 1.0);
  c.color = {1.0f, 0.5f, 0.0f};
  Camera cam = look_at({0, -100, 0}, c.position);
  cam.width = 64;
  cam.height = 64;
  cam.vertical_fov_rad = 0.05;
  RenderSettings s = testing::unlit_settings();
  s.background = {0.0f, 0.2f, 1.0f};
  const Image image = render(cam, {c}, s);
  const double t = physics::transmittance_along_segment(std::vector<Cluster>{c}, cam.position,
                                                        cam.pixel_ray(32, 32), 0.0,
                                                        std::numeric_limits<double>::infinity());
  const std::uint8_t* p = image.pixel(32, 32);
  EXPECT_NEAR(p[0], 255 * (0.0 * t + 1.0 * (1 - t)), kTolerance);
  EXPECT_NEAR(p[1], 255 * (0.2 * t + 0.5 * (1 - t)), kTolerance);
  EXPECT_NEAR(p[2], 255 * (1.0 * t + 0.0 * (1 - t)), kTolerance);
}

TEST(DustPass, ClusterJustBehindTheEyeShowsOnlyItsForwardTail) {
  // Centroid 2 sigma behind the eye, on the view axis: not culled, drawn
  // over the whole screen, and every forward ray sees tau(b) Phi(-s_c/sigma)
  // of it, the part of its density in front of the eye.
  const Cluster c = white_cluster({0, -102, 10}, 2.0, 3.0);
  Camera cam = look_at({0, -100, 10}, {0, 0, 10});
  cam.width = 64;
  cam.height = 48;
  const std::vector<Cluster> clusters = {c};
  const Image image = render(cam, clusters, testing::unlit_settings());
  const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
  EXPECT_GT(cmp.checked, 1000);
  EXPECT_LE(cmp.max_error, kTolerance);
  EXPECT_GT(image.pixel(32, 24)[0], 5);  // the forward tail is visible
}

TEST(DustPass, FaintClustersAreSkippedAndBehindTheEyeInvisible) {
  const Cluster faint = white_cluster({0, 0, 10}, 5.0, 1e-4);
  const Cluster behind = white_cluster({0, -300, 10}, 5.0, 4.0);
  Camera cam = look_at({0, -100, 10}, {0, 0, 10});
  cam.width = 64;
  cam.height = 48;
  FrameRenderer renderer(shared_context(), shader_dir(), cam.width, cam.height, nullptr);
  const Image image = renderer.render(cam, testing::unlit_settings(), std::vector<Cluster>{faint, behind});
  EXPECT_EQ(renderer.last_dust_stats().skipped, 2u);
  EXPECT_EQ(renderer.last_dust_stats().drawn, 0u);
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) ASSERT_EQ(image.pixel(x, y)[0], 0);
}

// Fragments the exact pass shades for `clusters` over the sky, those a
// perfect cover would (line optical depth above epsilon: dust_count.frag),
// and how many clusters it drew (not culled on the CPU).
struct Coverage {  // NOLINT
  unsigned long long shaded = 0, needed = 0;
  size_t drawn = 0;
};
Coverage shaded_and_needed(const Camera& cam, const std::vector<Cluster>& clusters) {
  const Gl& gl = shared_context().gl();
  Framebuffer distance(gl, cam.width, cam.height, {ColorFormat::kR32f}, false);
  Framebuffer target(gl, cam.width, cam.height, {ColorFormat::kRgba32f}, false);
  distance.bind();
  const float sky[4] = {1e30f, 1e30f, 1e30f, 1e30f}, zero[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, sky);
  const RenderSettings s = testing::unlit_settings();
  DustPass exact(gl, shader_dir()), count(gl, shader_dir(), "dust_count.frag");
  target.bind();
  gl.ClearBufferfv(GL_COLOR, 0, zero);
  Coverage c;
  const DustDrawStats stats = exact.draw(cam, s, clusters, distance.color_texture(0), true);
  c.shaded = stats.fragments;
  c.drawn = stats.drawn;
  gl.ClearBufferfv(GL_COLOR, 0, zero);
  c.needed = count.draw(cam, s, clusters, distance.color_texture(0), true).fragments;
  return c;
}

TEST(DustPass, AClusterBesideTheEyeIsDrawnOnlyWhereItsConeMeetsTheScreen) {
  // Centroid beside or behind the eye, outside b_max, its cone of rays
  // straddling the eye's plane, in a wide view (100 deg across, the cockpit
  // default): drawn over the bounding box of its octagon's part in front of
  // the eye, not over the whole screen (what made the demo's in-cloud frame
  // three times slower: hundreds of clusters beside the cockpit), and
  // still exact wherever its depth is above the cutoff. The fast pass,
  // whose coarse levels reach a border cell past the screen, the same.
  const Cluster c = white_cluster({0, 0, 20}, 5.0, 3.0);
  const double b_max = physics::cutoff_impact_parameter(c, 1e-3);
  const std::vector<Cluster> clusters = {c};
  int wholly_off = 0, partly_on = 0;
  for (double d : {1.05, 1.5, 3.0, 6.0})
    for (double angle_deg : {50.0, 70.0, 90.0, 110.0, 130.0}) {
      const Eigen::Vector3d eye = c.position - d * b_max * Eigen::Vector3d(0, 1, 0);
      const Eigen::Vector3d ahead =
          Eigen::AngleAxisd(angle_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0, 1, 0);
      Camera cam = look_at(eye, eye + ahead);
      cam.width = 160;
      cam.height = 90;
      cam.vertical_fov_rad = 2.0 * std::atan(std::tan(50.0 * M_PI / 180.0) * 90.0 / 160.0);
      const std::string where = "eye at " + std::to_string(d) + " b_max, " + std::to_string(angle_deg) + " deg off axis";
      const Image image = render(cam, clusters, testing::unlit_settings());
      const Comparison cmp = compare_all_pixels(image, cam, clusters, 1e-3);
      EXPECT_LE(cmp.max_error, kSeamTolerance) << where;
      const Coverage cover = shaded_and_needed(cam, clusters);
      // The rectangle round the cone's trace, at most twice its area here.
      EXPECT_LE(double(cover.shaded), 2.0 * double(cover.needed) + 0.05 * cam.width * cam.height) << where;
      if (cover.drawn > 0 && cover.needed == 0) {
        ++wholly_off;
        EXPECT_EQ(cover.shaded, 0u) << where;
      } else if (cover.needed > 0) {
        ++partly_on;
      }
      // The fast pass at 640 x 360: levels 0-3 over these distances.
      Camera wide = cam;
      wide.width = 640;
      wide.height = 360;
      RenderSettings fast = testing::unlit_settings();
      fast.exact_dust = false;
      const Image exact_image = render(wide, clusters, testing::unlit_settings());
      const Image fast_image = render(wide, clusters, fast);
      const CompareResult r = compare_images(exact_image, fast_image, CompareTolerance{});
      EXPECT_LE(r.max_difference, 2) << where << ": " << r.summary(CompareTolerance{});
    }
  EXPECT_GT(wholly_off, 3);
  EXPECT_GT(partly_on, 3);
}

}  // namespace
}  // namespace brownout::render
