// Comparison scenes: both aircraft fly the identical trajectory (equal
// poses every frame) over the same ground and lift different clouds.
#include <gtest/gtest.h>

#include "tools/job/render_job.h"
#include "tools/scene/scene.h"

namespace brownout::tools {
namespace {

TEST(Comparison, BothPanelsFlyIdenticalPosesAndDifferInClouds) {
  const Scene scene = load_scene(BROWNOUT_TEST_SOURCE_DIR "/tests/golden/compare_small.yaml");
  ASSERT_EQ(scene.compare.size(), 2u);
  RenderJob job(scene, render::GlBackend::kOsmesa, BROWNOUT_TEST_SOURCE_DIR "/shaders");
  render::Image last;
  for (int k = 0; k < scene.frame_count; k += 15) {
    last = job.render_views(k).front();
    ASSERT_NE(job.flight(0), nullptr);
    ASSERT_NE(job.flight(1), nullptr);
    const physics::AircraftState a = job.flight(0)->state(), b = job.flight(1)->state();
    EXPECT_EQ(a.position, b.position) << "frame " << k;
    EXPECT_EQ(a.velocity, b.velocity) << "frame " << k;
    EXPECT_EQ(a.heading, b.heading);
    EXPECT_EQ(a.pitch, b.pitch);
    EXPECT_EQ(a.roll, b.roll);
    EXPECT_EQ(job.flight(0)->time(), job.flight(1)->time());
  }
  // Different aircraft, different clouds: a 50,000 lb tandem lifts far more.
  const double uh60 = job.flight(0)->simulation().mass_budget().airborne;
  const double ch47 = job.flight(1)->simulation().mass_budget().airborne;
  EXPECT_GT(uh60, 0.0);
  EXPECT_GT(ch47, 1.5 * uh60);
  // The frame: two panels and the strip; the panels are not alike.
  EXPECT_EQ(last.width, 2 * scene.camera.width);
  EXPECT_GT(last.height, scene.camera.height);
  long differing = 0;
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x = 0; x < scene.camera.width; ++x)
      for (int c = 0; c < 3; ++c)
        differing += std::abs(int(last.pixel(x, y)[c]) - int(last.pixel(x + scene.camera.width, y)[c])) > 8;
  EXPECT_GT(differing, scene.camera.width * scene.camera.height / 20);
}

}  // namespace
}  // namespace brownout::tools
