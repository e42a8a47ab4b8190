// The rotor discs in the dust (render/frame_renderer.cpp, resolve.frag): a
// translucent disc is seen through the dust in front of it, and the dust
// behind it through it. The bug this guards: the discs kept the terrain's
// distance, so dust *behind* a disc was drawn over it and the disc
// vanished in the cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/rotor_blur.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

using physics::Cluster;


// Mean of the red channel (0-1) over the 3 x 3 pixels around a world point.
double block(const Image& im, const Camera& camera, const Eigen::Vector3d& world) {
  const Eigen::Vector2i p = testing::pixel_of(camera, world);
  double sum = 0;
  for (int y = p.y() - 1; y <= p.y() + 1; ++y)
    for (int x = p.x() - 1; x <= p.x() + 1; ++x) sum += im.rgba[(size_t(y) * size_t(im.width) + size_t(x)) * 4];
  return sum / (9.0 * 255.0);
}

struct DiscScene {
  TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  FrameRenderer renderer{testing::shared_context(), testing::shader_dir(), 320, 180, &ground};
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  physics::AircraftSpec spec = uh60.spec;
  int id = renderer.add_aircraft(spec, uh60.airframe);
  physics::AircraftState pose;
  Camera camera;
  Eigen::Vector3d sample;  // a point on the main rotor's disc clear of the airframe
  Eigen::Vector3d ray;     // unit, from the eye through it
  double time_s = 0, shutter_s = 0;  // a shutter over which a blade sweeps across the sample
  double alpha = 0;        // the disc's opacity there (rotor_blur.h)

  DiscScene() {
    pose.position = {0, 0, 6};
    const Eigen::Vector3d hub = pose.position + pose.world_from_body() * spec.rotors[0].hub_body;
    const Eigen::Vector3d eye = hub + Eigen::Vector3d(-12, -12, 12);
    const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
    sample = hub + 0.7 * spec.rotors[0].radius * across;
    camera = look_at(eye, hub);
    camera.width = 320;
    camera.height = 180;
    camera.vertical_fov_rad = 60.0 * M_PI / 180.0;
    ray = (sample - eye).normalized();
    // Blade 0 sweeps 0.4 rad over the sample while the shutter is open
    // (2.3 m there, its middle at the sample): an even opacity over the
    // pixels about it (rotor_blur.h).
    const physics::RotorSpec& rotor = spec.rotors[0];
    shutter_s = 0.4 / rotor.omega();
    const Eigen::Vector3d x = pose.world_from_body().col(0), y = Eigen::Vector3d::UnitZ().cross(x);
    const double psi = std::atan2((sample - hub).dot(y), (sample - hub).dot(x));
    time_s = std::fmod(psi - 0.2 + 2 * M_PI, 2 * M_PI) / rotor.omega();
    alpha = blade_coverage(blade_sweep(rotor, time_s, shutter_s), (sample - hub).norm(), psi);
  }
  double at(const RenderSettings& s, const std::vector<Cluster>& clusters, bool with_aircraft) {
    const AircraftPose poses[] = {{id, pose, time_s}};
    const Image im = renderer.render(camera, s, clusters,
                                     with_aircraft ? std::span<const AircraftPose>(poses) : std::span<const AircraftPose>());
    return block(im, camera, sample);
  }
};

TEST(RotorDisc, StaysVisibleWithDustBehindItAndIsVeiledByDustInFront) {
  DiscScene d;
  // Unlit: linear output, white dust of radiance 1 over grey ground, so
  // each expected value follows from the compositing algebra.
  for (const bool exact : {true, false}) {
    RenderSettings s = testing::unlit_settings();
    s.exact_dust = exact;
    s.shutter_s = d.shutter_s;
    const double clear_ground = d.at(s, {}, false), clear_disc = d.at(s, {}, true);
    // The disc's opacity a over the block, from the clear frames: disc =
    // (1 - a) ground + a C, C the blades' unlit colour (aircraft_pass.cpp);
    // the blades' coverage the model gives (rotor_blur_test.cpp checks it
    // pixel by pixel).
    const double alpha = (clear_ground - clear_disc) / (clear_ground - 0.03);
    const double disc_share = clear_disc - (1.0 - alpha) * clear_ground;
    ASSERT_GT(d.alpha, 0.2) << "a blade must sweep the sample";
    ASSERT_NEAR(alpha, d.alpha, 0.03) << "the sample must lie where the blade swept";

    // Dust 10 m beyond the disc (5 sigma): none of it in front.
    const std::vector<Cluster> behind = {
        testing::cluster_with_depth(d.sample + 10.0 * d.ray, 2.0, 2.0, Eigen::Vector3f::Ones())};
    const double dust_only = d.at(s, behind, false), with_disc = d.at(s, behind, true);
    const double expected_behind = (1.0 - alpha) * dust_only + disc_share;
    std::printf("%s pass, dust behind: disc %.3f (expected %.3f), dust without the disc %.3f\n",
                exact ? "exact" : "fast", with_disc, expected_behind, dust_only);
    EXPECT_NEAR(with_disc, expected_behind, 3.0 / 255.0);
    // The contrast the bug took to 0: the disc stands out from the dust.
    EXPECT_GT(dust_only - with_disc, 0.5 * alpha * dust_only);

    // Dust 6 m in front of the disc (3 sigma): it veils the disc and the
    // ground alike. T from the dust over the ground: 1 - T (1 - ground).
    const std::vector<Cluster> front = {
        testing::cluster_with_depth(d.sample - 6.0 * d.ray, 2.0, 2.0, Eigen::Vector3f::Ones())};
    const double veiled_ground = d.at(s, front, false), veiled_disc = d.at(s, front, true);
    const double T = (1.0 - veiled_ground) / (1.0 - clear_ground);
    const double expected_front = (1.0 - T) + T * clear_disc;
    std::printf("%s pass, dust in front: disc %.3f (expected %.3f), T %.3f\n", exact ? "exact" : "fast",
                veiled_disc, expected_front, T);
    EXPECT_NEAR(veiled_disc, expected_front, 3.0 / 255.0);
  }
}

}  // namespace
}  // namespace brownout::render
