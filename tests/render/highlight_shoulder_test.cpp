// The film's shoulder of lit frames (shaders/resolve.frag): radiance below
// the knee is written as it is, radiance above it is compressed toward 1
// with the slope kept at the knee, so bright dust keeps its levels instead
// of clipping at white.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render_test_support.h"

namespace brownout::render {
namespace {

// The 8-bit level of an sRGB-encoded linear value (resolve.frag's encoding).
double srgb_level(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return 255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

// The shoulder's model: identity to the knee, then an exponential with the
// same slope there, tending to 1.
double shoulder(double c) {
  const double knee = 0.8;
  return c <= knee ? c : knee + (1.0 - knee) * (1.0 - std::exp(-(c - knee) / (1.0 - knee)));
}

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
    std::printf("radiance %.2f: level %.0f (the model %.2f, a clip %.2f)\n", c, level, srgb_level(shoulder(c)),
                srgb_level(c));
    EXPECT_NEAR(level, srgb_level(shoulder(c)), 0.6) << c;
    if (c < 0.8) {
      EXPECT_NEAR(level, srgb_level(c), 0.6) << c;  // untouched
    }
    EXPECT_GT(level, previous) << c;                             // brighter stays brighter
    EXPECT_LT(level, 255.0) << c;                                // no white up to 1.5 (a clip: 1)
    previous = level;
  }
}

}  // namespace
}  // namespace brownout::render
