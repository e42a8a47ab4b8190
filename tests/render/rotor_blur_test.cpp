// Turning blades (render/rotor_blur.h, shaders/rotor_blur.glsl): the disc
// is as opaque as the shutter's share a blade covered it; its mean over
// azimuth is the local solidity; the blades stand where the free wake sheds
// its tip vortices, turned through Omega t.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/rotor.h"
#include "render/rotor_blur.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

constexpr double kPi = std::numbers::pi;

physics::RotorSpec uh60_rotor() {
  return tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft")
      .spec.rotors[0];
}

double ring_mean(const BladeSweep& s, double r, int samples = 20000) {
  double sum = 0;
  for (int i = 0; i < samples; ++i) sum += blade_coverage(s, r, 2 * kPi * (i + 0.5) / samples);
  return sum / samples;
}

TEST(RotorBlur, TheMeanOverAzimuthIsTheLocalSolidityWhateverTheShutter) {
  const physics::RotorSpec rotor = uh60_rotor();
  const double period = 2 * kPi / (rotor.blades * rotor.omega());  // a blade's
  for (const double shutter : {0.0, 1e-3, 1.0 / 60, 1.0 / 30, period, 3.7 * period})
    for (const double r : {0.3, 1.0, 3.0, 0.7 * rotor.radius, rotor.radius}) {
      const BladeSweep s = blade_sweep(rotor, 12.345, shutter);
      EXPECT_NEAR(ring_mean(s, r), local_solidity(rotor.blades, rotor.chord, r), 2e-4)
          << "shutter " << shutter << " s, r " << r << " m";
    }
  // N c / (2 pi r) where the blades do not overlap (to 0.05%: the chord is
  // seen from the hub at 2 asin(c / 2r)); the hub wholly covered.
  EXPECT_NEAR(local_solidity(4, 0.527, 5.0) / (4 * 0.527 / (2 * kPi * 5.0)), 1.0, 5e-4);
  EXPECT_EQ(local_solidity(4, 0.527, 0.2), 1.0);
  // A blade's period of shutter leaves the time mean everywhere.
  const BladeSweep even = blade_sweep(rotor, 3.0, period);
  for (int i = 0; i < 50; ++i)
    EXPECT_NEAR(blade_coverage(even, 5.0, 0.1 * i), local_solidity(rotor.blades, rotor.chord, 5.0), 1e-9);
}

TEST(RotorBlur, AFrozenBladeIsItsChordWideAndASweptOneSmearsItOverItsTurn) {
  const physics::RotorSpec rotor = uh60_rotor();
  const double r = 6.0, h = std::asin(0.5 * rotor.chord / r);
  const BladeSweep frozen = blade_sweep(rotor, 0.0, 0.0);
  EXPECT_EQ(frozen.phase_rad, 0.0);
  EXPECT_EQ(blade_coverage(frozen, r, 0.0), 1.0);
  EXPECT_EQ(blade_coverage(frozen, r, 0.99 * h), 1.0);
  EXPECT_EQ(blade_coverage(frozen, r, 1.01 * h), 0.0);
  EXPECT_EQ(blade_coverage(frozen, r, kPi / 2), 1.0);  // blade 1 of 4
  // Open 1/60 s: each blade turns 0.45 rad and covers a point in its path
  // for 2h of it, behind where it started (it turns into +psi).
  const BladeSweep swept = blade_sweep(rotor, 0.0, 1.0 / 60);
  EXPECT_NEAR(swept.swept_rad, rotor.omega() / 60, 1e-12);
  EXPECT_NEAR(blade_coverage(swept, r, 0.2), 2 * h / swept.swept_rad, 1e-9);
  EXPECT_EQ(blade_coverage(swept, r, -0.2), 0.0);
  // At t the blades stand where the wake's tip vortices leave them: Omega t on.
  const double t = 0.0123;
  const BladeSweep later = blade_sweep(rotor, t, 0.0);
  const double psi = std::fmod(rotor.omega() * t, 2 * kPi / rotor.blades);
  EXPECT_NEAR(later.phase_rad, psi, 1e-12);
  EXPECT_EQ(blade_coverage(later, r, psi), 1.0);
  EXPECT_EQ(blade_coverage(later, r, psi - 2 * h), 0.0);
  // A day in, the phase still resolves the blade (floats hold it wrapped).
  const BladeSweep day = blade_sweep(rotor, 86400.0, 0.0);
  EXPECT_GE(day.phase_rad, 0.0);
  EXPECT_LT(day.phase_rad, 2 * kPi / rotor.blades);
  // A rotor turning clockwise: the same in its own sense of rotation.
  physics::RotorSpec clockwise = rotor;
  clockwise.direction = -1;
  EXPECT_NEAR(blade_sweep(clockwise, t, 0.0).phase_rad, psi, 1e-12);
}

// The disc the renderer draws, read back from an unlit frame straight from
// above (pixel = ground (1 - a) + blade a), against blade_coverage at each
// pixel's point of the disc, with the wake's azimuths (free_wake.cpp, tip:
// zero along the nose projected on the disc, counter-clockwise about the
// shaft seen from above), for the rotor as given or changed in its blades
// and its sense.
struct TopDown {
  static constexpr int kSize = 240;
  static constexpr float kGround = 0.8f;
  TriangleMesh ground = testing::flat_ground(200, 0.0, Eigen::Vector3f::Constant(kGround));
  FrameRenderer renderer{testing::shared_context(), testing::shader_dir(), kSize, kSize, &ground};
  tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  TriangleMesh speck;  // the airframe out of the way
  int id = 0;
  physics::AircraftState pose;
  Eigen::Vector3d hub, axis;
  Camera camera;
  explicit TopDown(int blades = 0, int direction = 0) {
    if (blades) uh60.spec.rotors[0].blades = blades;
    if (direction) uh60.spec.rotors[0].direction = direction;
    speck.positions = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}};
    speck.normals.assign(3, Eigen::Vector3f::UnitZ());
    speck.colors.assign(3, Eigen::Vector3f::Constant(kGround));
    speck.indices = {0, 1, 2};
    id = renderer.add_aircraft(uh60.spec, uh60.airframe, &speck);
    pose.position = {0, 0, 3};
    pose.heading = 0.3;
    const physics::RotorSpec& rotor = uh60.spec.rotors[0];
    hub = pose.position + pose.world_from_body() * rotor.hub_body;
    // Up the shaft (tilted forward on the UH-60M), as the wake has it.
    axis = pose.world_from_body() * physics::shaft_axis_body(rotor);
    camera.position = hub + Eigen::Vector3d(0, 0, 24);
    camera.forward = -Eigen::Vector3d::UnitZ();
    camera.up = Eigen::Vector3d::UnitY();
    camera.width = camera.height = kSize;
    camera.vertical_fov_rad = 40.0 * kPi / 180;
  }
  // Mean |a_image - a_model| over the disc's pixels from 0.2 R to 0.95 R,
  // and the image's and the model's mean opacity over them.
  struct Match {
    double mean_error = 0, image_mean = 0, model_mean = 0;
  };
  // The pixel's ray (column i, row j from the top, at fractions) on the disc's plane, from the hub.
  Eigen::Vector3d on_disc(double i, double j) const {
    const double tan_half = std::tan(0.5 * camera.vertical_fov_rad);
    const double u = (2 * i / kSize - 1) * tan_half, v = (1 - 2 * j / kSize) * tan_half;
    const Eigen::Vector3d ray = camera.forward + u * camera.right() + v * camera.up;
    const double t = (hub - camera.position).dot(axis) / ray.dot(axis);
    return camera.position + t * ray - hub;
  }
  // The model at `model_time_s` (the frame's time when negative), of a
  // rotor turning in `model_direction` (the drawn one's when 0).
  Match match(double time_s, double shutter_s, double model_time_s = -1, int model_direction = 0) {
    RenderSettings s = testing::unlit_settings();
    s.shutter_s = shutter_s;
    const AircraftPose poses[] = {{id, pose, time_s}};
    const Image im = renderer.render(camera, s, {}, poses);
    physics::RotorSpec rotor = uh60.spec.rotors[0];
    if (model_direction) rotor.direction = model_direction;
    const BladeSweep sweep = blade_sweep(rotor, model_time_s < 0 ? time_s : model_time_s, shutter_s);
    // The wake's azimuth (counter-clockwise), turned to the rotation's sense.
    const Eigen::Vector3d forward = pose.world_from_body().col(0);
    const Eigen::Vector3d x = (forward - forward.dot(axis) * axis).normalized(), y = axis.cross(x);
    auto azimuth = [&](const Eigen::Vector3d& d) { return rotor.direction * std::atan2(d.dot(y), d.dot(x)); };
    Match m;
    int n = 0;
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const Eigen::Vector3d d = on_disc(i + 0.5, j + 0.5);
        const double r = (d - d.dot(axis) * axis).norm();
        if (r < 0.2 * rotor.radius || r > 0.95 * rotor.radius) continue;
        // The pixel's width in azimuth, over both screen axes (as the shader's).
        const double psi = azimuth(d);
        const double footprint = std::abs(std::remainder(azimuth(on_disc(i + 1.5, j + 0.5)) - psi, 2 * kPi)) +
                                 std::abs(std::remainder(azimuth(on_disc(i + 0.5, j + 1.5)) - psi, 2 * kPi));
        const double model = blade_coverage(sweep, r, psi, footprint);
        const double level = im.rgba[(size_t(j) * kSize + size_t(i)) * 4] / 255.0;
        const double image = (kGround - level) / (kGround - 0.03);  // the blades' unlit colour, aircraft_pass.cpp
        m.mean_error += std::abs(image - model);
        m.image_mean += image;
        m.model_mean += model;
        ++n;
      }
    m.mean_error /= n, m.image_mean /= n, m.model_mean /= n;
    return m;
  }
};

TEST(RotorBlur, TheDrawnDiscIsTheBladesCoverageAndTurnsWithTime) {
  TopDown scene;
  const physics::RotorSpec& rotor = scene.uh60.spec.rotors[0];
  const double period = 2 * kPi / (rotor.blades * rotor.omega());
  struct Case {
    double time, shutter;
  };
  for (const Case c : {Case{0.0, 0.0}, Case{0.04, 0.0}, Case{0.04, 1.0 / 60}, Case{1.7, 1.0 / 30}, Case{5.0, period}}) {
    const TopDown::Match m = scene.match(c.time, c.shutter);
    std::printf("t %.3f s, shutter %.4f s: mean |a - model| %.4f, mean a %.4f (model %.4f)\n", c.time, c.shutter,
                m.mean_error, m.image_mean, m.model_mean);
    // Rounding to 8 bits is 0.002 of a; the rest is the frozen blades'
    // edges, rasterised where the model filters them.
    EXPECT_LT(m.mean_error, 0.003);
    EXPECT_NEAR(m.image_mean, m.model_mean, 0.002);
  }
  // The blades moved: the frame 0.04 s on (the blades turned 1.08 rad,
  // not a multiple of their spacing) is not the model's at 0.
  EXPECT_GT(scene.match(0.04, 0.0, 0.0).mean_error, 0.1);
}

// Three blades (a quarter turn off would show, as it would not with four)
// turning either way, frozen: each where the wake sheds its tip vortex.
TEST(RotorBlur, BladesStandWhereTheWakeHasThemWhicheverWayTheyTurn) {
  for (const int direction : {1, -1}) {
    TopDown scene(3, direction);
    const TopDown::Match m = scene.match(0.04, 0.0);
    std::printf("3 blades, direction %+d: mean |a - model| %.4f, mean a %.4f (model %.4f)\n", direction,
                m.mean_error, m.image_mean, m.model_mean);
    EXPECT_LT(m.mean_error, 0.003);
    // Turning the other way the blades would stand elsewhere: the error
    // then exceeds the blades' own cover (2x it when wholly apart).
    EXPECT_GT(scene.match(0.04, 0.0, -1, -direction).mean_error, m.image_mean);
  }
}

}  // namespace
}  // namespace brownout::render
