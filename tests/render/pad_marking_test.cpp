// The landing marking (render_settings.h, terrain.frag): paint where the H
// and the ring are, the ground unchanged between them, along the approach
// it is given; unlit frames never show it.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.h"

namespace brownout::render {
namespace {

double grey_at(const Image& im, const Camera& camera, const Eigen::Vector2d& xy) {
  const Eigen::Vector2i p = testing::pixel_of(camera, Eigen::Vector3d(xy.x(), xy.y(), 0.0));
  const size_t k = (size_t(p.y()) * size_t(im.width) + size_t(p.x())) * 4;
  return (im.rgba[k] + im.rgba[k + 1] + im.rgba[k + 2]) / 3.0;
}

TEST(PadMarking, PaintsTheHAndTheRingAlongTheApproachAndNothingBetween) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.4f, 0.35f, 0.3f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 320, &ground);
  // Straight down from 25 m: 5 cm a pixel, the paint's edges sharp.
  Camera camera = testing::framed_camera(Eigen::Vector3d(0, -0.01, 25), Eigen::Vector3d(0, 0, 0),
                                         320, 320, 35.0);
  RenderSettings s;
  s.dither = false;
  const Image plain = renderer.render(camera, s, {});
  s.pad_marking = true;
  s.pad_centre = {2.0f, -1.0f};
  // Approach towards the east: the H's long strokes run along x.
  s.pad_forward = {1.0f, 0.0f};
  const Image marked = renderer.render(camera, s, {});
  const Eigen::Vector2d c(2.0, -1.0), along(1.0, 0.0), across(0.0, -1.0);  // across: right of the approach
  auto brighter = [&](const Eigen::Vector2d& p) { return grey_at(marked, camera, p) - grey_at(plain, camera, p); };
  // Paint: the crossbar's centre, a long stroke's middle and end, the ring.
  EXPECT_GT(brighter(c), 60.0);
  EXPECT_GT(brighter(c + 1.125 * across + 1.5 * along), 60.0);
  EXPECT_GT(brighter(c - 1.125 * across - 1.8 * along), 60.0);
  EXPECT_GT(brighter(c + 5.5 * across), 60.0);
  EXPECT_GT(brighter(c - 5.5 * along), 60.0);
  // Ground: between the long strokes past the crossbar, beyond the H's
  // ends (where a marking turned the other way would have its strokes),
  // inside and outside the ring.
  EXPECT_NEAR(brighter(c + 1.2 * along), 0.0, 1.0);
  EXPECT_NEAR(brighter(c + 1.125 * across + 2.6 * along), 0.0, 1.0);
  EXPECT_NEAR(brighter(c + 1.8 * across + 1.125 * along), 0.0, 1.0);
  EXPECT_NEAR(brighter(c + 4.0 * across), 0.0, 1.0);
  EXPECT_NEAR(brighter(c + 7.0 * along), 0.0, 1.0);
  // Unlit: the albedo alone, no paint.
  RenderSettings unlit = testing::unlit_settings();
  unlit.pad_marking = true;
  unlit.pad_centre = s.pad_centre;
  EXPECT_EQ(grey_at(renderer.render(camera, unlit, {}), camera, c),
            grey_at(renderer.render(camera, testing::unlit_settings(), {}), camera, c));
}

}  // namespace
}  // namespace brownout::render
