// The aircraft's shadow on the terrain (render/aircraft_shadow_map.h): the
// ground the airframe hides from the sun keeps the sky's light only, the
// ground beside it all of it; and the dust veils the shadow as it veils the
// ground.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/aircraft_pass.h"
#include "render_test_support.h"
#include "tools/aircraft_file.h"
#include "tools/data_dirs.h"

namespace brownout::render {
namespace {

using testing::row_brightness;

TEST(AircraftShadow, TheGroundTheAirframeHidesFromTheSunKeepsTheSkysLightOnly) {
  const TerrainMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  const physics::AircraftSpec spec =
      tools::load_aircraft_preset("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(spec);
  physics::AircraftState pose;
  pose.position = {0, 0, 5};
  // The cabin's centroid, and where the sun's ray through it meets the ground.
  const AircraftMesh mesh = build_aircraft_mesh(spec);
  Eigen::Vector3d cabin = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.positions) cabin += p.cast<double>();
  cabin = pose.position + pose.world_from_body() * (cabin / double(mesh.positions.size()));
  RenderSettings s;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  const Eigen::Vector3d under = cabin - (cabin.z() / sun.z()) * sun;
  // The eye on the side away from the sun, low, looking at that point: the
  // aircraft lies beyond it, above every ray to the ground compared.
  const Eigen::Vector3d away = -Eigen::Vector3d(sun.x(), sun.y(), 0).normalized();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(away);
  Camera camera =
      testing::framed_camera(under + 20.0 * away + Eigen::Vector3d(0, 0, 5), under, 320, 180, 60.0);
  const AircraftPose poses[] = {{id, pose}};
  const Image clear = renderer.render(camera, s, {});
  const Image shaded = renderer.render(camera, s, {}, poses);
  const double in_shadow = row_brightness(shaded, camera, under) / row_brightness(clear, camera, under);
  const double beside =
      row_brightness(shaded, camera, under + 12.0 * side) / row_brightness(clear, camera, under + 12.0 * side);
  // The sky's share of the ground's light: ambient / (ambient + sun cos).
  const double expected = s.ambient.mean() / (s.ambient.mean() + s.sun_color.mean() * sun.z());
  std::printf("ground in the aircraft's shadow %.3f as bright as in the sun (expected %.3f), beside it %.3f\n",
              in_shadow, expected, beside);
  EXPECT_NEAR(in_shadow, expected, 0.03);
  EXPECT_NEAR(beside, 1.0, 0.01);

  // Unlit frames (the measurement mode) have no shadow.
  const RenderSettings unlit = testing::unlit_settings();
  const double unlit_ratio = row_brightness(renderer.render(camera, unlit, {}, poses), camera, under) /
                             row_brightness(renderer.render(camera, unlit, {}), camera, under);
  EXPECT_NEAR(unlit_ratio, 1.0, 0.01);
}

}  // namespace
}  // namespace brownout::render
