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
  TriangleMesh speck = testing::speck_mesh(Eigen::Vector3f::Constant(kGround));  // the airframe out of the way
  int id = 0;
  physics::AircraftState pose;
  Eigen::Vector3d hub, axis;
  Camera camera;
  explicit TopDown(int blades = 0, int direction = 0) {
    if (blades) uh60.spec.rotors[0].blades = blades;
    if (direction) uh60.spec.rotors[0].direction = direction;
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
  // That point's distance from the shaft.
  double radius_at(double i, double j) const {
    const Eigen::Vector3d d = on_disc(i, j);
    return (d - d.dot(axis) * axis).norm();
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

// The disc's rim, seen from above: blades so wide that they cover the
// whole disc (a chord of the tip circle's circumference over the blades),
// so that the rim is the only edge. Each pixel across the tip circle is
// covered in proportion to its area inside it, against 8 x 8 points of the
// pixel; a hard edge at the pixel's centre (a polygon drawn at one sample)
// errs by a quarter of a pixel's cover on average and steps along the rim.
TEST(RotorBlur, TheDiscsRimCoversItsPixelsInProportion) {
  TopDown scene;
  physics::AircraftSpec solid = scene.uh60.spec;
  physics::RotorSpec& rotor = solid.rotors[0];
  rotor.chord = 2 * kPi * rotor.radius / rotor.blades;
  const int id = scene.renderer.add_aircraft(solid, scene.uh60.airframe, &scene.speck);
  const AircraftPose poses[] = {{id, scene.pose, 0.3}};
  const Image im = scene.renderer.render(scene.camera, testing::unlit_settings(), {}, poses);
  double error = 0, hard_error = 0, image_sum = 0, model_sum = 0;
  int n = 0;
  for (int j = 0; j < TopDown::kSize; ++j)
    for (int i = 0; i < TopDown::kSize; ++i) {
      double model = 0;
      for (int b = 0; b < 8; ++b)
        for (int a = 0; a < 8; ++a)
          if (scene.radius_at(i + (a + 0.5) / 8, j + (b + 0.5) / 8) <= rotor.radius) model += 1.0 / 64;
      // On the rim: within 2 pixels of the tip circle (a fade spread past
      // it, or short of 1 inside, counts against the image).
      const double per_pixel = std::abs(scene.radius_at(i + 1.5, j + 0.5) - scene.radius_at(i + 0.5, j + 0.5)) +
                               std::abs(scene.radius_at(i + 0.5, j + 1.5) - scene.radius_at(i + 0.5, j + 0.5));
      if (std::abs(scene.radius_at(i + 0.5, j + 0.5) - rotor.radius) > 2.0 * per_pixel) continue;
      const double hard = scene.radius_at(i + 0.5, j + 0.5) <= rotor.radius ? 1.0 : 0.0;
      const double level = im.rgba[(size_t(j) * TopDown::kSize + size_t(i)) * 4] / 255.0;
      const double image = (TopDown::kGround - level) / (TopDown::kGround - 0.03);
      error += std::abs(image - model);
      hard_error += std::abs(hard - model);
      image_sum += image;
      model_sum += model;
      ++n;
    }
  ASSERT_GT(n, 300);
  std::printf("%d rim pixels: mean |a - model| %.4f (a hard edge: %.4f), mean a %.4f (model %.4f)\n", n, error / n,
              hard_error / n, image_sum / n, model_sum / n);
  EXPECT_LT(error / n, 0.25 * hard_error / n);
  EXPECT_NEAR(image_sum / n, model_sum / n, 0.01);
}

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

// The turning blades' shadow on the ground (render/aircraft_shadow_map.h):
// each ground point loses the sun in proportion to the blades' cover of
// the disc point between it and the sun, the same closed form the camera's
// disc takes; under two discs (the CH-47F's overlap) the light each passes
// multiplies. The eye, below the discs, looks straight down on their
// shadow; the airframe is a speck, so only the blades cast one.
TEST(RotorBlur, TheBladesShadowTheGroundByTheirCover) {
  constexpr int kSize = 320;
  const TriangleMesh ground = testing::flat_ground(300, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), kSize, kSize, &ground);
  const TriangleMesh speck = testing::speck_mesh(Eigen::Vector3f::Constant(0.5f));
  RenderSettings s;
  s.dither = false;
  s.samples = 1;  // the ground shaded at each pixel's centre, as the model is taken
  s.haze_visual_range_m = 1e9f;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  // The share of the ground's green light the sun gives: what a blade's
  // full cover takes away.
  const double sun_share = s.sun_color.y() * sun.z() / (s.ambient.y() + s.sun_color.y() * sun.z());
  for (const char* preset : {"UH-60M", "CH-47F"}) {
    const tools::AircraftDefinition craft =
        tools::load_aircraft_definition(preset, tools::default_assets_dir(), {"test", 0}, "aircraft");
    const int id = renderer.add_aircraft(craft.spec, craft.airframe, &speck);
    physics::AircraftState pose;
    pose.position = {0, 0, 20};
    pose.heading = 0.3;
    const Eigen::Vector3d forward = pose.world_from_body().col(0);
    // Each main rotor's hub, shaft and azimuth axes (the wake's, turned to
    // the rotation's sense).
    struct Disc {
      physics::RotorSpec rotor;
      Eigen::Vector3d hub, axis, x, y;
    };
    std::vector<Disc> discs;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const physics::RotorSpec& rotor : craft.spec.rotors) {
      Disc d{rotor, pose.position + pose.world_from_body() * rotor.hub_body,
             pose.world_from_body() * physics::shaft_axis_body(rotor), {}, {}};
      d.x = (forward - forward.dot(d.axis) * d.axis).normalized();
      d.y = d.axis.cross(d.x);
      discs.push_back(d);
      centre += d.hub / double(craft.spec.rotors.size());
    }
    Camera camera;
    camera.position = centre - (centre.z() / sun.z()) * sun + Eigen::Vector3d(0, 0, 12);
    camera.forward = -Eigen::Vector3d::UnitZ();
    camera.up = Eigen::Vector3d::UnitY();
    camera.width = camera.height = kSize;
    camera.vertical_fov_rad = 90.0 * kPi / 180;
    const Image clear = renderer.render(camera, s, {});
    const double tan_half = std::tan(0.5 * camera.vertical_fov_rad);
    // Pixel (i, j from the top) to the ground, then along the sun to disc d.
    auto on_disc = [&](const Disc& d, double i, double j) {
      const double u = (2 * i / kSize - 1) * tan_half, v = (1 - 2 * j / kSize) * tan_half;
      const Eigen::Vector3d ray = camera.forward + u * camera.right() + v * camera.up;
      const Eigen::Vector3d g = camera.position - (camera.position.z() / ray.z()) * ray;
      return Eigen::Vector3d(g + ((d.hub - g).dot(d.axis) / sun.dot(d.axis)) * sun - d.hub);
    };
    auto azimuth = [&](const Disc& d, const Eigen::Vector3d& p) {
      return d.rotor.direction * std::atan2(p.dot(d.y), p.dot(d.x));
    };
    const double period = 2 * kPi / (discs[0].rotor.blades * discs[0].rotor.omega());
    struct Case {
      double time, shutter;
    };
    for (const Case c : {Case{0.04, 0.0}, Case{1.7, 1.0 / 60}, Case{5.0, period}}) {
      RenderSettings here = s;
      here.shutter_s = c.shutter;
      const AircraftPose poses[] = {{id, pose, c.time}};
      const Image shaded = renderer.render(camera, here, {}, poses);
      double error = 0, image_mean = 0, model_mean = 0, darkest = 1;
      int n = 0, both = 0;
      for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
          // The light every disc over the point passes; points near a
          // hub or a rim (the polygon's edge) are left out.
          double light = 1.0;
          int over = 0;
          bool clean = true;
          for (const Disc& d : discs) {
            const Eigen::Vector3d p = on_disc(d, i + 0.5, j + 0.5);
            const double r = (p - p.dot(d.axis) * d.axis).norm();
            if (r > 1.02 * d.rotor.radius) continue;
            if (r < 0.2 * d.rotor.radius || r > 0.95 * d.rotor.radius) clean = false;
            const double psi = azimuth(d, p);
            const double footprint =
                std::abs(std::remainder(azimuth(d, on_disc(d, i + 1.5, j + 0.5)) - psi, 2 * kPi)) +
                std::abs(std::remainder(azimuth(d, on_disc(d, i + 0.5, j + 1.5)) - psi, 2 * kPi));
            light *= 1.0 - blade_coverage(blade_sweep(d.rotor, c.time, c.shutter), r, psi, footprint);
            ++over;
          }
          if (!clean || over == 0) continue;
          const double model = 1.0 - light;
          const size_t k = (size_t(j) * kSize + size_t(i)) * 4 + 1;
          const double ratio = testing::srgb_to_linear(shaded.rgba[k]) / testing::srgb_to_linear(clear.rgba[k]);
          const double image = (1.0 - ratio) / sun_share;  // the cover the ground sees
          error += std::abs(image - model);
          image_mean += image;
          model_mean += model;
          darkest = std::min(darkest, ratio);
          both += over > 1;
          ++n;
        }
      error /= n, image_mean /= n, model_mean /= n;
      std::printf("%s blades' shadow, t %.3f s, shutter %.4f s: %d pixels (%d under two discs), mean |a - model| "
                  "%.4f, mean a %.4f (model %.4f), darkest %.3f of the sunlit ground\n",
                  preset, c.time, c.shutter, n, both, error, image_mean, model_mean, darkest);
      ASSERT_GT(n, 20000);
      if (discs.size() > 1) {
        ASSERT_GT(both, 2000) << "the tandem's discs overlap";
      }
      // The map's texels (2 cm) and the 8-bit levels (a level is 0.01 of a
      // here) blur and round what the model filters by the pixel alone.
      EXPECT_LT(error, 0.01);
      EXPECT_NEAR(image_mean, model_mean, 0.005);
      if (c.shutter == 0.0) {
        EXPECT_LT(darkest, 1.0 - 0.9 * sun_share);  // a frozen blade's full shadow
      }
    }
  }
}

// And on the dust: a small cluster under a frozen blade, down the sun's ray
// through it, loses the sun scattered once, as in the airframe's shadow
// (tests/render/aircraft_shadow_test.cpp); one under the gap between two
// blades keeps it.
TEST(RotorBlur, DustUnderAFrozenBladeLosesTheSunScatteredOnce) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 0, 20};
  const physics::RotorSpec& rotor = uh60.spec.rotors[0];
  const Eigen::Vector3d hub = pose.position + pose.world_from_body() * rotor.hub_body;
  const Eigen::Vector3d axis = pose.world_from_body() * physics::shaft_axis_body(rotor);
  const Eigen::Vector3d forward = pose.world_from_body().col(0);
  const Eigen::Vector3d x = (forward - forward.dot(axis) * axis).normalized(), y = axis.cross(x);
  RenderSettings s;
  s.dither = false;
  s.detail = DustDetail::kOff;
  s.shutter_s = 0.0;
  s.sky_zenith = s.sky_horizon = Eigen::Vector3f::Zero();
  s.sun_disc = false;
  // Dimmed: in full sun the thick cluster's red radiance passes the 8-bit
  // white (the ground's light lifts it to 1.25) and the ratio would
  // measure the clipping.
  s.sun_color *= 0.6f;
  s.ambient *= 0.6f;
  const double time = 0.3;
  const BladeSweep sweep = blade_sweep(rotor, time, 0.0);
  // A blade abeam (to the side of the cabin, clear of the airframe's
  // shadow), and the gap an eighth of a turn on, 6 m out.
  auto disc_point = [&](double psi) {
    const double a = rotor.direction * psi;
    return Eigen::Vector3d(hub + 6.0 * (std::cos(a) * x + std::sin(a) * y));
  };
  const double abeam = sweep.phase_rad + 2 * kPi / sweep.blades * std::round((0.5 * kPi - sweep.phase_rad) /
                                                                              (2 * kPi / sweep.blades));
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  const Eigen::Vector3d under_blade = disc_point(abeam) - 6.0 * sun;
  const Eigen::Vector3d under_gap = disc_point(abeam + kPi / sweep.blades) - 6.0 * sun;
  const std::vector<physics::Cluster> clusters = {
      testing::cluster_with_depth(under_blade, 0.08, 3.0, Eigen::Vector3f(0.6f, 0.5f, 0.4f)),
      testing::cluster_with_depth(under_gap, 0.08, 3.0, Eigen::Vector3f(0.6f, 0.5f, 0.4f))};
  const Eigen::Vector3d middle = 0.5 * (under_blade + under_gap);
  const Eigen::Vector3d side = (under_blade - under_gap).cross(Eigen::Vector3d::UnitZ()).normalized();
  const Camera camera = testing::framed_camera(middle + 12.0 * side - Eigen::Vector3d(0, 0, 2), middle, 320, 180, 40.0);
  const AircraftPose poses[] = {{id, pose, time}};
  const Image sky = renderer.render(camera, s, {}, poses);
  const Image sunlit = renderer.render(camera, s, clusters);
  const Image shaded = renderer.render(camera, s, clusters, poses);
  auto dust = [&](const Image& im, const Eigen::Vector3d& p) { return testing::dust_light(im, sky, camera, p); };
  const double expected = testing::without_single_scattered_sun(clusters, 0, camera, s);
  const double blade_ratio = dust(shaded, under_blade) / dust(sunlit, under_blade);
  const double gap_ratio = dust(shaded, under_gap) / dust(sunlit, under_gap);
  std::printf("dust under a frozen blade %.3f as bright as in the sun (expected %.3f), under the gap %.3f\n",
              blade_ratio, expected, gap_ratio);
  ASSERT_LT(expected, 0.8);
  EXPECT_NEAR(blade_ratio, expected, 0.03);
  EXPECT_NEAR(gap_ratio, 1.0, 0.01);
}

}  // namespace
}  // namespace brownout::render
