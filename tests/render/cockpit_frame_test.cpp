// The cockpit's frame (render/airframe.h, CockpitBar): bars about the
// pilot's eye, drawn in the aircraft's own cockpit view in front of the
// dust, in lit frames only.
#include <gtest/gtest.h>

#include <cmath>

#include "render/aircraft_pass.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

// Mean of the red channel (0-255) over the 3 x 3 pixels around (x, y).
double block(const Image& im, int x, int y) {
  double sum = 0;
  for (int j = y - 1; j <= y + 1; ++j)
    for (int i = x - 1; i <= x + 1; ++i) sum += im.pixel(i, j)[0];
  return sum / 9.0;
}

TEST(CockpitFrame, EachBarIsABoxAboutItsSegmentPlacedAtThePilotsEye) {
  physics::AircraftSpec spec;
  spec.pilot_eye_body = {4.0, 0.6, -2.3};
  spec.rotors.resize(1);
  spec.rotors[0].radius = 8;
  Airframe airframe;
  airframe.cockpit = {{Eigen::Vector3d(1.0, -0.5, 0.2), Eigen::Vector3d(0.8, -0.5, -0.4), 0.08}};
  const AircraftMesh mesh = build_aircraft_mesh(spec, airframe);
  ASSERT_EQ(mesh.cockpit_positions.size(), 36u);  // six faces, two triangles each
  const Eigen::Vector3d a = spec.pilot_eye_body + airframe.cockpit[0].from;
  const Eigen::Vector3d b = spec.pilot_eye_body + airframe.cockpit[0].to;
  for (const Eigen::Vector3f& p : mesh.cockpit_positions) {
    // Every corner lies half the width's diagonal from the segment's ends.
    const double to_end = std::min((p.cast<double>() - a).norm(), (p.cast<double>() - b).norm());
    EXPECT_NEAR(to_end, 0.04 * std::sqrt(2.0), 1e-5);
  }
  Airframe none;
  EXPECT_TRUE(build_aircraft_mesh(spec, none).cockpit_positions.empty());
}

TEST(CockpitFrame, ABarHidesTheDustAheadInItsOwnCockpitViewLitOnly) {
  // The UH-60M with one bar of its own across the view, 1 m ahead of the
  // eye at eye level, 10 cm thick (about 5.7 deg: 16 px here); a thick
  // cluster 30 m ahead fills the view behind it.
  TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  uh60.airframe.cockpit = {{Eigen::Vector3d(1.0, -1.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.0), 0.1}};
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 0, 20};
  const Eigen::Vector3d eye = pose.position + pose.world_from_body() * uh60.spec.pilot_eye_body;
  const Eigen::Vector3d ahead = pose.world_from_body() * Eigen::Vector3d::UnitX();
  Camera camera = look_at(eye, eye + ahead);
  camera.width = 320;
  camera.height = 180;
  camera.vertical_fov_rad = 60.0 * M_PI / 180.0;
  const std::vector<physics::Cluster> dust = {
      testing::cluster_with_depth(eye + 30.0 * ahead, 8.0, 6.0, Eigen::Vector3f(0.8f, 0.7f, 0.55f))};
  const AircraftPose own{id, pose};
  RenderSettings lit;
  const Image with_frame = renderer.render(camera, lit, dust, {}, &own);
  const Image without = renderer.render(camera, lit, dust, {});
  // The bar at the centre: the frame's dark paint, not the bright dust.
  EXPECT_GT(block(without, 160, 90), 120.0);
  EXPECT_LT(block(with_frame, 160, 90), 70.0);
  // A bar's height is 2 atan(0.05) = 5.7 deg, 16 px at 155.9 px/rad: 20 px
  // above and below it the frame is the frame without the bar.
  for (const int y : {60, 120}) EXPECT_NEAR(block(with_frame, 160, y), block(without, 160, y), 1.0) << "row " << y;
  // Unlit frames measure the dust's transmittance: no frame in them.
  const RenderSettings unlit = testing::unlit_settings();
  const Image unlit_frame = renderer.render(camera, unlit, dust, {}, &own);
  const Image unlit_without = renderer.render(camera, unlit, dust, {});
  EXPECT_EQ(unlit_frame.rgba, unlit_without.rgba);
}

}  // namespace
}  // namespace brownout::render
