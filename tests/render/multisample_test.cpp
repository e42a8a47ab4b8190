// Multisampled surfaces (render/multisample_resolve.h): edges cover
// pixels in proportion. A convergence study in the samples a pixel against
// a reference of 64 (the frame at 4 x 4 the resolution, 4 samples, box-
// filtered in linear light), and the dust, which needs one distance a
// pixel, unchanged off the surfaces' edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/error.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

constexpr int kWidth = 160, kHeight = 90;

double linear(unsigned char level) { return testing::srgb_to_linear(level); }
double encoded(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return 255.0 * (v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

struct EdgeScene {
  TriangleMesh ground = testing::flat_ground(3000, 0.0, Eigen::Vector3f(0.45f, 0.38f, 0.3f));
  tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  physics::AircraftState pose;
  EdgeScene() {
    pose.position = {0, 0, 8};
    pose.heading = 0.6;
  }
  // The chase view, rolled 7 degrees so the horizon runs across pixels.
  Camera camera(int scale) const {
    Camera c = testing::framed_camera({-6, -26, 11}, {0, 0, 7}, kWidth * scale, kHeight * scale, 40.0);
    const double roll = 7.0 * M_PI / 180.0;
    c.up = (std::cos(roll) * c.up + std::sin(roll) * c.right()).normalized();
    return c;
  }
  Image render(int scale, int samples, const std::vector<physics::Cluster>& clusters = {}, bool exact = false) const {
    FrameRenderer r(testing::shared_context(), testing::shader_dir(), kWidth * scale, kHeight * scale, &ground);
    const int id = r.add_aircraft(uh60.spec, uh60.airframe);
    RenderSettings s;
    s.dither = false;  // its thresholds would be an error of their own
    s.samples = samples;
    s.exact_dust = exact;
    s.shutter_s = 0;   // frozen blades: an edge like any other
    const AircraftPose poses[] = {{id, pose, 0.1}};
    return r.render(camera(scale), s, clusters, poses);
  }
};

// The `scale` x `scale` box of a frame `scale` times the size, in linear
// light, re-encoded (unrounded).
std::vector<double> downsampled(const Image& big, int scale) {
  std::vector<double> out(size_t(kWidth) * kHeight * 3);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int j = 0; j < scale; ++j)
          for (int i = 0; i < scale; ++i)
            sum += linear(big.rgba[(size_t(scale * y + j) * size_t(big.width) + size_t(scale * x + i)) * 4 + size_t(c)]);
        out[(size_t(y) * kWidth + size_t(x)) * 3 + size_t(c)] = encoded(sum / double(scale * scale));
      }
  return out;
}

std::vector<double> levels(const Image& im) {
  std::vector<double> out(size_t(kWidth) * kHeight * 3);
  for (size_t p = 0; p < size_t(kWidth) * kHeight; ++p)
    for (size_t c = 0; c < 3; ++c) out[p * 3 + c] = im.rgba[p * 4 + c];
  return out;
}

int difference(const Image& a, const Image& b, size_t pixel) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[pixel * 4 + c]) - int(b.rgba[pixel * 4 + c])));
  return d;
}

TEST(Multisample, EdgesConvergeOnTheSupersampledFrameAsSamplesGrow) {
  const EdgeScene scene;
  // 1 and 4 samples a pixel (llvmpipe's most; it gives 4 when asked 2),
  // 16 (twice the resolution at 4, box-filtered 2 x 2) against 64.
  const Image one = scene.render(1, 1), four = scene.render(1, 4);
  const std::vector<double> sixteen = downsampled(scene.render(2, 4), 2);
  const std::vector<double> reference = downsampled(scene.render(4, 4), 4);
  // The edges: where sampling changes the pixel. Elsewhere the surfaces
  // are shaded once a pixel at its centre whatever the samples, and
  // 4 x 4 pixels of the reference differ only by their texture's filtering.
  std::vector<size_t> edges;
  for (size_t p = 0; p < size_t(kWidth) * kHeight; ++p)
    if (difference(one, four, p) > 2) edges.push_back(p);
  ASSERT_GT(edges.size(), 150u) << "the horizon and the airframe must cross the frame";
  auto error = [&](const std::vector<double>& im) {
    double sum = 0;
    for (size_t p : edges)
      for (size_t c = 0; c < 3; ++c) sum += std::abs(im[p * 3 + c] - reference[p * 3 + c]);
    return sum / (3.0 * double(edges.size()));
  };
  const double e1 = error(levels(one)), e4 = error(levels(four)), e16 = error(sixteen);
  std::printf("%zu edge pixels; mean error against 64 samples: %.2f / %.2f / %.2f levels at 1 / 4 / 16 samples\n",
              edges.size(), e1, e4, e16);
  // Coverage error falls as 1/sqrt(n) for random edges, faster on a grid.
  EXPECT_LT(e4, 0.5 * e1);
  EXPECT_LT(e16, 0.75 * e4);
}

TEST(Multisample, TheDustIsUnchangedOffTheSurfacesEdges) {
  const EdgeScene scene;
  std::vector<physics::Cluster> clusters;
  for (int i = 0; i < 5; ++i)
    clusters.push_back(testing::cluster_with_depth({-8.0 + 4.0 * i, 6.0, 2.0 + i % 2}, 2.5, 1.5,
                                                   Eigen::Vector3f(0.6f, 0.5f, 0.4f)));
  const Image clear_one = scene.render(1, 1), clear_four = scene.render(1, 4);
  // The exact pass, a pixel's dust from its own distance (the fast one's
  // coarse cells take their neighbours' distances too).
  const Image dusty_one = scene.render(1, 1, clusters, true), dusty_four = scene.render(1, 4, clusters, true);
  // A pixel next to an edge of the clear frame may change: its farthest
  // sample's distance takes the dust to the far surface (multisample_resolve.frag).
  auto near_edge = [&](int x, int y) {
    for (int j = std::max(0, y - 1); j <= std::min(kHeight - 1, y + 1); ++j)
      for (int i = std::max(0, x - 1); i <= std::min(kWidth - 1, x + 1); ++i)
        if (difference(clear_one, clear_four, size_t(j) * kWidth + size_t(i)) > 0) return true;
    return false;
  };
  int changed = 0, dusty = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const size_t p = size_t(y) * kWidth + size_t(x);
      if (difference(dusty_one, clear_one, p) > 2) ++dusty;
      // More than a level: a cluster read as wholly in front of the
      // terrain (DustPass::read_terrain_nearest, from the farthest
      // samples) is drawn by the unclipped path, equal up to rounding.
      if (!near_edge(x, y) && difference(dusty_one, dusty_four, p) > 1) ++changed;
    }
  std::printf("%d dusty pixels; %d changed off the edges\n", dusty, changed);
  ASSERT_GT(dusty, 1000) << "the dust must cover part of the frame";
  EXPECT_EQ(changed, 0);
}

TEST(Multisample, MoreSamplesThanTheGlGivesFailBeforeAnyFrame) {
  const int most = max_texture_samples(testing::shared_context().gl());
  FrameRenderer r(testing::shared_context(), testing::shader_dir(), 16, 16, nullptr);
  RenderSettings s;
  s.samples = 2 * most;
  try {
    r.prepare(s);
    FAIL() << "prepare accepted " << s.samples << " samples";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("image.samples: " + std::to_string(2 * most)), std::string::npos) << e.what();
  }
  s.samples = most;
  EXPECT_NO_THROW(r.prepare(s));
  s.lit = false;  // unlit frames take one sample whatever is asked
  s.samples = 2 * most;
  EXPECT_NO_THROW(r.prepare(s));
}

}  // namespace
}  // namespace brownout::render
