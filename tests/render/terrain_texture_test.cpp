// The ground's metre-scale texture (shaders/terrain.frag, `terrain.texture`):
// near the eye it gives flat ground structure a pilot reads drift and
// height from, and over a wide view it keeps the ground's mean brightness;
// off, the ground is the mesh's own colour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_test_support.h"

namespace brownout::render {
namespace {

// Over the lower half of the frame (the ground near the eye).
testing::BlockStats look_of(const Image& im) { return testing::block_stats(im, im.height / 2); }

TEST(TerrainTexture, NearTheEyeFlatGroundGainsStructureAndKeepsItsMeanBrightness) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.45f, 0.33f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  // A pilot's eye 3 m up at touchdown, looking 30 degrees down.
  const Camera camera = testing::framed_camera({0, 0, 3}, {0, 5.2, 0}, 320, 180, 60.0);
  RenderSettings s;
  s.dither = false;
  const testing::BlockStats on = look_of(renderer.render(camera, s, {}));
  s.terrain_texture = false;
  const testing::BlockStats off = look_of(renderer.render(camera, s, {}));
  std::printf("ground near the eye: mean %.2f / %.2f levels, median 16-pixel block deviation %.2f / %.2f (texture "
              "on / off)\n", on.mean, off.mean, on.median_deviation, off.median_deviation);
  EXPECT_LT(off.median_deviation, 0.5);  // the mesh's one colour, lit evenly
  EXPECT_GT(on.median_deviation, 2.0);   // several levels within a block: texture
  // The noise is centred, so over many of its coarsest cells (8 m) the
  // ground keeps the mesh's brightness: from 200 m up, straight down, the
  // frame's lower half is 230 x 115 m, 400 of those cells (near the eye a
  // few cells are in view, and their mean strays: 4.6% here).
  Camera above = camera;
  above.position = {0, 0, 200};
  above.forward = -Eigen::Vector3d::UnitZ();
  above.up = Eigen::Vector3d::UnitY();
  s.terrain_texture = true;
  const testing::BlockStats wide_on = look_of(renderer.render(above, s, {}));
  s.terrain_texture = false;
  const testing::BlockStats wide_off = look_of(renderer.render(above, s, {}));
  std::printf("from 200 m: mean %.2f / %.2f levels\n", wide_on.mean, wide_off.mean);
  EXPECT_NEAR(wide_on.mean, wide_off.mean, 0.01 * wide_off.mean);
}

}  // namespace
}  // namespace brownout::render
