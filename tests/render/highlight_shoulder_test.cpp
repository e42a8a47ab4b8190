// The film's shoulder of lit frames (shaders/resolve.frag): radiance below
// the knee is written as it is, radiance above it is compressed toward 1
// with the slope kept at the knee, so bright dust keeps its levels instead
// of clipping at white.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/display_transfer.h"
#include "render_test_support.h"

namespace brownout::render {
namespace {

// A clip's 8-bit level: sRGB of the radiance clamped to [0, 1].
double clipped_level(double c) { return 255.0 * srgb_encode(c); }

TEST(HighlightShoulder, BelowTheKneeNothingChangesAboveItBrightnessIsKeptBelowWhite) {
  // A sky of one radiance and nothing else: each frame is that radiance.
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 32, 32, nullptr);
  const Camera camera = testing::framed_camera({0, 0, 10}, {0, 10, 12}, 32, 32, 30.0);
  RenderSettings s;
  s.sun_disc = false;
  s.dither = false;
  double previous = -1;
  for (const double c : {0.5, 0.79, 0.9, 1.0, 1.3, 1.5}) {
    s.sky_zenith = s.sky_horizon = Eigen::Vector3f::Constant(float(c));
    const Image im = renderer.render(camera, s, {});
    const double level = im.rgba[(16 * 32 + 16) * 4];
    std::printf("radiance %.2f: level %.0f (the model %.2f, a clip %.2f)\n", c, level, display_level(c),
                clipped_level(c));
    EXPECT_NEAR(level, display_level(c), 0.6) << c;
    if (c < 0.8) {
      EXPECT_NEAR(level, clipped_level(c), 0.6) << c;  // untouched
    }
    EXPECT_GT(level, previous) << c;                             // brighter stays brighter
    EXPECT_LT(level, 255.0) << c;                                // no white up to 1.5 (a clip: 1)
    previous = level;
  }
}

TEST(HighlightShoulder, TheDisplaysContrastIsTheSlopeOfItsLevelOnALogScale) {
  // display_contrast(L) = L d(level)/dL: a central difference in log L.
  for (const double L : {0.001, 0.01, 0.1, 0.5, 0.79, 0.81, 1.3, 2.0}) {
    const double h = 1e-4;
    const double numeric = (display_level(L * std::exp(h)) - display_level(L * std::exp(-h))) / (2.0 * h);
    EXPECT_NEAR(display_contrast(L), numeric, 1e-3 * numeric + 1e-6) << L;
  }
  EXPECT_EQ(display_contrast(0.0), 0.0);
  // Bright dust under the shoulder shows a relative change less than dark.
  EXPECT_LT(display_contrast(1.3), 0.3 * display_contrast(0.3));
}

}  // namespace
}  // namespace brownout::render
