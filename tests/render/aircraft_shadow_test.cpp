// The aircraft's shadow on the terrain (render/aircraft_shadow_map.h): the
// ground the airframe hides from the sun keeps the sky's light only, the
// ground beside it all of it; and the dust veils the shadow as it veils the
// ground. On the dust (shaders/dust.frag): dust in the airframe's shadow
// loses the single-scattered sun, and keeps the sky's and the multiply
// scattered light.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/aircraft_pass.h"
#include "render/cluster_lighting.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

using testing::row_brightness;

TEST(AircraftShadow, TheGroundTheAirframeHidesFromTheSunKeepsTheSkysLightOnly) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const physics::AircraftSpec& spec = uh60.spec;
  const int id = renderer.add_aircraft(spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 0, 5};
  // The cabin's centroid, and where the sun's ray through it meets the ground.
  const AircraftMesh mesh = build_aircraft_mesh(spec, uh60.airframe);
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

  // From its own cockpit the airframe is not drawn, yet it shades the
  // ground all the same: the pilot sees the own shadow.
  RenderSettings no_frame = s;
  no_frame.cockpit_frame = false;  // the test's eye is not at the pilot's
  const AircraftPose own{id, pose};
  const double own_shadow =
      row_brightness(renderer.render(camera, no_frame, {}, {}, &own), camera, under) / row_brightness(clear, camera, under);
  std::printf("from the own cockpit, the ground in its shadow %.3f as bright as in the sun\n", own_shadow);
  EXPECT_NEAR(own_shadow, in_shadow, 0.005);
  // Unless the view leaves it out (camera.own_shadow: false), the own
  // aircraft drawn or not.
  no_frame.cockpit_shadow = false;
  const double left_out =
      row_brightness(renderer.render(camera, no_frame, {}, {}, &own), camera, under) / row_brightness(clear, camera, under);
  EXPECT_NEAR(left_out, 1.0, 0.005);
  const double drawn_left_out = row_brightness(renderer.render(camera, no_frame, {}, poses, &own), camera, under) /
                                row_brightness(clear, camera, under);
  EXPECT_NEAR(drawn_left_out, 1.0, 0.005);

  // Unlit frames (the measurement mode) have no shadow.
  const RenderSettings unlit = testing::unlit_settings();
  const double unlit_ratio = row_brightness(renderer.render(camera, unlit, {}, poses), camera, under) /
                             row_brightness(renderer.render(camera, unlit, {}), camera, under);
  EXPECT_NEAR(unlit_ratio, 1.0, 0.01);
}

TEST(AircraftShadow, ItsAreaConvergesWithTheMapsResolution) {
  // Seen from straight above, the ground the UH-60M shades: its area in
  // shadow-map texels of 4 sizes around the default. The edge is within a
  // texel, so the area errs as 1/size; the default must sit within 1% of the
  // finest.
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  const int size_px = 480;
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), size_px, size_px, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const physics::AircraftSpec& spec = uh60.spec;
  const int id = renderer.add_aircraft(spec, uh60.airframe);
  // The aircraft 40 m up, the eye 20 m up over its shadow looking straight
  // down (22 m of ground across): the airframe and its discs are above the
  // eye, out of the view, and only the shadow is seen.
  physics::AircraftState pose;
  pose.position = {0, 0, 40};
  RenderSettings s;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  const Eigen::Vector3d under = pose.position - (pose.position.z() / sun.z()) * sun;
  Camera camera = look_at(under + Eigen::Vector3d(0, 0.001, 20), under);
  camera.width = camera.height = size_px;
  camera.vertical_fov_rad = 2.0 * std::atan(11.0 / 20.0);
  const AircraftPose poses[] = {{id, pose}};
  const Image clear = renderer.render(camera, s, {});
  auto shaded_pixels = [&](int texels) {
    renderer.set_aircraft_shadow_texels(texels);
    const Image shaded = renderer.render(camera, s, {}, poses);
    // Shadowed: darker than halfway between the sky's share and full sun.
    const double expected = s.ambient.mean() / (s.ambient.mean() + s.sun_color.mean() * sun.z());
    const double threshold = 0.5 * (1.0 + expected);
    int n = 0;
    for (int y = 0; y < size_px; ++y)
      for (int x = 0; x < size_px; ++x) {
        const double lit = testing::srgb_to_linear(clear.pixel(x, y)[1]);
        const double here = testing::srgb_to_linear(shaded.pixel(x, y)[1]);
        if (lit > 0 && here < threshold * lit) ++n;
      }
    return double(n);
  };
  const double a256 = shaded_pixels(256), a512 = shaded_pixels(512);
  const double a1024 = shaded_pixels(AircraftShadowMap::kSize), a4096 = shaded_pixels(4096);
  const double m2 = std::pow(22.0 / size_px, 2);  // ground per pixel
  std::printf("aircraft shadow area: %.2f / %.2f / %.2f / %.2f m^2 at 256 / 512 / 1024 / 4096 texels "
              "(%+.2f%% / %+.2f%% / %+.2f%% against 4096)\n",
              a256 * m2, a512 * m2, a1024 * m2, a4096 * m2, 100 * (a256 / a4096 - 1), 100 * (a512 / a4096 - 1),
              100 * (a1024 / a4096 - 1));
  EXPECT_GT(a4096 * m2, 5.0);  // the cabin and boom: several square metres
  EXPECT_LT(std::abs(a1024 / a4096 - 1), 0.01);
  // Converging: the coarser maps err more.
  EXPECT_GT(std::abs(a256 / a4096 - 1), std::abs(a1024 / a4096 - 1));
}

TEST(AircraftShadow, DustInTheAirframesShadowLosesTheSunScatteredOnce) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 0, 20};
  const AircraftMesh mesh = build_aircraft_mesh(uh60.spec, uh60.airframe);
  Eigen::Vector3d cabin = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.positions) cabin += p.cast<double>();
  cabin = pose.position + pose.world_from_body() * (cabin / double(mesh.positions.size()));
  RenderSettings s;
  s.dither = false;
  s.detail = DustDetail::kOff;
  // A black sky behind the dust (its light on the dust, s.ambient, kept):
  // a pixel is then the dust's own L (1 - T).
  s.sky_zenith = s.sky_horizon = Eigen::Vector3f::Zero();
  s.sun_disc = false;
  // Dimmed: in full sun the cluster's red radiance passes the 8-bit white
  // (the ground's light lifts it) and the ratio would measure the clipping.
  s.sun_color *= 0.6f;
  s.ambient *= 0.6f;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  // A small cluster 8 m down the sun's ray through the cabin (in its
  // shadow), another 12 m beside it (in the sun), seen from the side with
  // the sky behind them.
  const Eigen::Vector3d in_shaft = cabin - 8.0 * sun, beside = in_shaft + Eigen::Vector3d(0, 12, 0);
  const std::vector<physics::Cluster> clusters = {
      testing::cluster_with_depth(in_shaft, 0.6, 3.0, Eigen::Vector3f(0.6f, 0.5f, 0.4f)),
      testing::cluster_with_depth(beside, 0.6, 3.0, Eigen::Vector3f(0.6f, 0.5f, 0.4f))};
  const Eigen::Vector3d eye = 0.5 * (in_shaft + beside) + Eigen::Vector3d(40, 0, -4);
  const Camera camera = testing::framed_camera(eye, 0.5 * (in_shaft + beside), 320, 180, 40.0);
  const AircraftPose poses[] = {{id, pose}};
  const Image sky = renderer.render(camera, s, {}, poses);
  const Image sunlit = renderer.render(camera, s, clusters);
  const Image shaded = renderer.render(camera, s, clusters, poses);
  // The dust's own light, linear: L (1 - T), T the same in both frames.
  auto dust = [&](const Image& im, const Eigen::Vector3d& p) { return testing::dust_light(im, sky, camera, p); };
  // The expected share: the single-scattered sun's part of the red radiance
  // (dust.vert), from the cluster's light.
  const double expected = testing::without_single_scattered_sun(clusters, 0, camera, s);
  const double in_ratio = dust(shaded, in_shaft) / dust(sunlit, in_shaft);
  const double beside_ratio = dust(shaded, beside) / dust(sunlit, beside);
  std::printf("dust in the airframe's shadow %.3f as bright as in the sun (expected %.3f), beside it %.3f\n",
              in_ratio, expected, beside_ratio);
  // The loss must stand well clear of the tolerance (0.15 with the
  // ground's light, 0.25 without it).
  ASSERT_LT(expected, 1.0 - 4 * 0.03) << "the single-scattered sun must be a good share of the light";
  EXPECT_NEAR(in_ratio, expected, 0.03);
  EXPECT_NEAR(beside_ratio, 1.0, 0.01);
}

// aircraft.frag's light on a surface of albedo `grey` (green, linear):
// the sky's, and with the sun the Lambert term and the sheen toward the
// eye (`to_eye`, unit).
double airframe_light(double grey, const Eigen::Vector3d& n, const Eigen::Vector3d& to_eye, const RenderSettings& s,
                      bool sunlit) {
  if (!sunlit) return grey * s.ambient.y();
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  const Eigen::Vector3d reflected = -sun + 2.0 * sun.dot(n) * n;
  const double sheen = 0.04 * s.sun_color.y() * std::pow(std::max(reflected.dot(to_eye), 0.0), 16.0);
  return grey * (s.ambient.y() + s.sun_color.y() * sun.dot(n)) + sheen;
}

// The airframe's shadow on itself (shaders/aircraft.frag): an airframe of
// two level plates (aircraft.model), a 2 m one 3 m above an 8 m one. The
// lower plate keeps the sky's light only under the upper one's shadow and
// is lit as Lambert and the sheen say everywhere else: no speckle of
// self-shadowing ("acne") on a plate the map sees edge-on to a texel.
TEST(AircraftShadow, TheAirframeShadowsItselfAndNowhereElse) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &ground);
  tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  for (physics::RotorSpec& r : uh60.spec.rotors) r.chord = 1e-4;  // blades too thin to shade the plates
  const Eigen::Vector3f grey(0.5f, 0.5f, 0.5f);
  TriangleMesh plates;  // model axes: x forward, y left, z up
  auto plate = [&](float half, float z) {
    const std::uint32_t base = std::uint32_t(plates.positions.size());
    for (const auto& [x, y] : {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
      plates.positions.emplace_back(x, y, z);
      plates.normals.emplace_back(0, 0, 1);
      plates.colors.push_back(grey);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) plates.indices.push_back(base + i);
  };
  plate(4.0f, 0.0f);
  plate(1.0f, 3.0f);
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe, &plates);
  physics::AircraftState pose;
  pose.position = {0, 0, 10};
  RenderSettings s;
  s.dither = false;
  s.haze_visual_range_m = 1e9f;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  // The upper plate's shadow on the lower: 3 m down the sun's ray from its centre.
  const Eigen::Vector3d shadow = pose.position - 3.0 * Eigen::Vector3d(sun.x(), sun.y(), 0) / sun.z();
  const Camera camera = testing::framed_camera(shadow + Eigen::Vector3d(0, 6, 5), shadow, 320, 180, 70.0);
  const AircraftPose poses[] = {{id, pose}};
  const Image im = renderer.render(camera, s, {}, poses);
  // The lower plate's light at a point, linear, green (aircraft.frag).
  auto expected = [&](const Eigen::Vector3d& p, bool sunlit) {
    return airframe_light(grey.y(), Eigen::Vector3d::UnitZ(), (camera.position - p).normalized(), s, sunlit);
  };
  auto seen = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2i px = testing::pixel_of(camera, p);
    return testing::srgb_to_linear(im.rgba[(size_t(px.y()) * size_t(im.width) + size_t(px.x())) * 4 + 1]);
  };
  const double in_shadow = seen(shadow) / expected(shadow, false);
  std::printf("the plate under the other's shadow: %.3f of the sky's light alone\n", in_shadow);
  EXPECT_NEAR(in_shadow, 1.0, 0.03);
  // Sunlit points of the lower plate a texel-spread away from the shadow
  // and the plate's edges, on a 0.25 m grid.
  double worst = 1.0;
  int n = 0;
  for (double x = -3.5; x <= 3.5; x += 0.25)
    for (double y = -3.5; y <= 3.5; y += 0.25) {
      const Eigen::Vector3d p = pose.position + Eigen::Vector3d(x, y, 0);
      if (std::abs(p.x() - shadow.x()) < 1.3 && std::abs(p.y() - shadow.y()) < 1.3) continue;
      // Not hidden from the eye by the upper plate: the eye's ray to p
      // crosses its height outside it.
      const Eigen::Vector3d d = p - camera.position;
      const Eigen::Vector3d at = camera.position + d * ((pose.position.z() + 3.0 - camera.position.z()) / d.z());
      if (std::abs(at.x() - pose.position.x()) < 1.2 && std::abs(at.y() - pose.position.y()) < 1.2) continue;
      const Eigen::Vector2i px = testing::pixel_of(camera, p);
      if (px.x() < 1 || px.y() < 1 || px.x() >= im.width - 1 || px.y() >= im.height - 1) continue;
      worst = std::min(worst, seen(p) / expected(p, true));
      ++n;
    }
  std::printf("sunlit plate: %d points, the darkest %.3f of its Lambert and sheen light\n", n, worst);
  EXPECT_GT(n, 200);
  EXPECT_GT(worst, 0.97);
}

// A curved hull: a sphere of 2 m (smooth normals, 64 x 32 facets), whose
// depth in the map changes fastest toward the terminator. Every pixel of
// its sunlit side with n.l > 0.1 takes its Lambert and sheen light (as its
// analytic normal gives it): no acne.
TEST(AircraftShadow, ACurvedHullCastsNoShadowOnItsOwnSunlitSide) {
  const TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.55f, 0.47f, 0.36f));
  FrameRenderer renderer(testing::shared_context(), testing::shader_dir(), 320, 320, &ground);
  tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  for (physics::RotorSpec& r : uh60.spec.rotors) r.chord = 1e-4;
  const Eigen::Vector3f grey(0.5f, 0.5f, 0.5f);
  constexpr double kRadius = 2.0;
  TriangleMesh ball;
  const int slices = 64, stacks = 32;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double th = std::numbers::pi * j / stacks, ph = 2 * std::numbers::pi * i / slices;
      const Eigen::Vector3f n(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)), float(std::cos(th)));
      ball.positions.push_back(float(kRadius) * n);
      ball.normals.push_back(n);
      ball.colors.push_back(grey);
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = std::uint32_t(j * (slices + 1) + i), b = a + 1, c = a + std::uint32_t(slices + 1), d = c + 1;
      for (std::uint32_t k : {a, c, b, b, c, d}) ball.indices.push_back(k);
    }
  const int id = renderer.add_aircraft(uh60.spec, uh60.airframe, &ball);
  physics::AircraftState pose;
  pose.position = {0, 0, 10};
  RenderSettings s;
  s.dither = false;
  s.haze_visual_range_m = 1e9f;
  const Eigen::Vector3d sun = s.sun_direction.cast<double>().normalized();
  // The eye off to the side of the sun, seeing the terminator.
  const Eigen::Vector3d eye = pose.position + 9.0 * Eigen::Vector3d(0.8, -0.3, 0.52).normalized();
  Camera camera = testing::framed_camera(eye, pose.position, 320, 320, 30.0);
  const AircraftPose poses[] = {{id, pose}};
  const Image im = renderer.render(camera, s, {}, poses);
  const double tan_half = std::tan(0.5 * camera.vertical_fov_rad);
  double worst = 1.0;
  int n = 0;
  for (int py = 1; py < 319; ++py)
    for (int px = 1; px < 319; ++px) {
      // The pixel's ray (row py from the top, as Image stores them) to the analytic sphere.
      const double u = (2.0 * (px + 0.5) / 320 - 1) * tan_half, v = (1 - 2.0 * (py + 0.5) / 320) * tan_half;
      const Eigen::Vector3d d = (camera.forward + u * camera.right() + v * camera.up).normalized();
      const Eigen::Vector3d oc = camera.position - pose.position;
      const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - kRadius * kRadius);
      if (disc < 0.2 * kRadius * kRadius) continue;  // off the ball or near its rim
      const Eigen::Vector3d p = camera.position + (-b - std::sqrt(disc)) * d;
      const Eigen::Vector3d normal = (p - pose.position) / kRadius;
      if (normal.dot(sun) < 0.1) continue;
      const double expected = airframe_light(grey.y(), normal, -d, s, true);
      const size_t k = (size_t(py) * 320 + size_t(px)) * 4 + 1;
      worst = std::min(worst, testing::srgb_to_linear(im.rgba[k]) / expected);
      ++n;
    }
  std::printf("sunlit side of a 2 m ball: %d pixels, the darkest %.3f of its Lambert and sheen light\n", n, worst);
  EXPECT_GT(n, 5000);
  EXPECT_GT(worst, 0.95);
}

}  // namespace
}  // namespace brownout::render
