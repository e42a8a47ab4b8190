// Ordered dithering before the 8-bit write (shaders/resolve.frag): a smooth
// sky gradient keeps, in each 4 x 4 block's mean, the fraction of a level
// that rounding drops, so it has no contour bands; unlit frames (the
// measurement mode) are never dithered.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render_test_support.h"

namespace brownout::render {
namespace {

// Mean red level of each aligned 4 x 4 block of column block `bx`, top to bottom.
std::vector<double> block_means(const Image& im, int bx) {
  std::vector<double> out;
  for (int by = 0; by + 4 <= im.height; by += 4) {
    double sum = 0;
    for (int y = by; y < by + 4; ++y)
      for (int x = 4 * bx; x < 4 * bx + 4; ++x) sum += im.rgba[(size_t(y) * size_t(im.width) + size_t(x)) * 4];
    out.push_back(sum / 16.0);
  }
  return out;
}

TEST(Dither, ASmoothSkyKeepsItsFractionsAndShowsNoBands) {
  // The sky from 10 to 30 degrees up: its red falls about 30 levels over
  // 720 rows, a fifth of a level a block.
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 64, 720, nullptr);
  const double up = 20.0 * M_PI / 180.0;
  Camera camera = testing::framed_camera(
      Eigen::Vector3d(0, 0, 10),
      Eigen::Vector3d(0, 0, 10) + Eigen::Vector3d(0, std::cos(up), std::sin(up)), 64, 720, 20.0);
  RenderSettings s;
  s.sun_disc = false;
  const Image dithered = renderer.render(camera, s, {});
  RenderSettings plain = s;
  plain.dither = false;
  const Image rounded = renderer.render(camera, plain, {});
  double worst_mean = 0, step_dithered = 0, step_rounded = 0;
  for (int bx = 0; bx < 16; ++bx) {
    const std::vector<double> d = block_means(dithered, bx), r = block_means(rounded, bx);
    for (size_t k = 0; k < d.size(); ++k) {
      // Each rounded pixel is within half a level of the true value, a
      // dithered block's mean within a small part of one.
      worst_mean = std::max(worst_mean, std::abs(d[k] - r[k]));
      if (k > 0) {
        step_dithered = std::max(step_dithered, std::abs(d[k] - d[k - 1]));
        step_rounded = std::max(step_rounded, std::abs(r[k] - r[k - 1]));
      }
    }
  }
  std::printf("largest step between 4 x 4 blocks: %.3f levels dithered, %.3f rounded; block means differ by %.3f\n",
              step_dithered, step_rounded, worst_mean);
  EXPECT_LT(worst_mean, 0.6);      // the mean is kept
  EXPECT_GE(step_rounded, 1.0);    // without: bands, one level at a time
  EXPECT_LT(step_dithered, 0.6);   // with: the gradient's own small steps

  // Unlit: never dithered (pixel = background T + dust (1 - T) exactly).
  const RenderSettings unlit = testing::unlit_settings();
  const Image flat = renderer.render(camera, unlit, {});
  for (size_t k = 0; k < flat.rgba.size(); k += 4) ASSERT_EQ(flat.rgba[k], flat.rgba[0]);
}

}  // namespace
}  // namespace brownout::render
