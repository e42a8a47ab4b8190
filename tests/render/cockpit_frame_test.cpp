// The cockpit's frame (render/airframe.h, CockpitBar): bars about the
// pilot's eye, drawn in the aircraft's own cockpit view in front of the
// dust, in lit frames only.
#include <gtest/gtest.h>

#include <cmath>

#include "render/aircraft_pass.h"
#include "render/ground_objects.h"
#include "render/image_compare.h"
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

TEST(CockpitFrame, TheFastDustPassMatchesTheExactOneBesideItsBars) {
  // Low over ground strewn with rocks in a dust cloud, the frame's posts in
  // view: a coarse cell holding a post (a metre away) and the ground beyond
  // must not serve a rock between them with the dust linear between the
  // two (the frame is no surface for the dust passes).
  GroundObjectOptions rocks;
  rocks.per_hectare = 2000;
  rocks.radius_m = 80;
  rocks.clear_radius_m = 3;
  const TriangleMesh ground =
      with_objects(testing::flat_ground(400, 0.0, Eigen::Vector3f(0.5f, 0.5f, 0.5f)),
                   scatter_ground_objects(rocks, Eigen::Vector2d(0, 30), [](double, double) { return 0.0; }));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 480, 270, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 0, 1.5};
  const Eigen::Vector3d eye = pose.position + pose.world_from_body() * uh60.spec.pilot_eye_body;
  Camera camera = from_attitude(eye, 0.0, -12.0 * M_PI / 180.0, 0.0);
  camera.width = 480;
  camera.height = 270;
  camera.vertical_fov_rad = 2.0 * std::atan(std::tan(50.0 * M_PI / 180.0) * 270.0 / 480.0);
  std::vector<physics::Cluster> dust;
  for (int i = 0; i < 12; ++i)
    dust.push_back(testing::cluster_with_depth(Eigen::Vector3d(-30.0 + 6.0 * i, 25.0 + 3.0 * (i % 3), 1.5), 4.0,
                                               0.4, Eigen::Vector3f(0.8f, 0.7f, 0.55f)));
  const AircraftPose own{id, pose};
  RenderSettings fast;
  fast.detail = DustDetail::kOff;  // the smooth Gaussians: exactness
  RenderSettings exact = fast;
  exact.exact_dust = true;
  const Image a = renderer.render(camera, exact, dust, {}, &own);
  const Image b = renderer.render(camera, fast, dust, {}, &own);
  const CompareResult r = compare_images(a, b, CompareTolerance{});
  // Within the golden tolerance (max 6, 0.08% > 2 measured; with the frame
  // at its own distance: max 18, 0.2% > 2, which fails it). What is left
  // is the rocks' own small silhouettes against the ground beyond.
  EXPECT_TRUE(r.passed) << r.summary(CompareTolerance{});
}

}  // namespace
}  // namespace brownout::render
