// The aircraft's shadow on the terrain (render/aircraft_shadow_map.h): the
// ground the airframe hides from the sun keeps the sky's light only, the
// ground beside it all of it; and the dust veils the shadow as it veils the
// ground. On the dust (shaders/dust.frag): dust in the airframe's shadow
// loses the single-scattered sun, and keeps the sky's and the multiply
// scattered light.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
  auto dust = [&](const Image& im, const Eigen::Vector3d& p) {
    const Eigen::Vector2i px = testing::pixel_of(camera, p);
    const size_t i = (size_t(px.y()) * size_t(im.width) + size_t(px.x())) * 4;
    return testing::srgb_to_linear(im.rgba[i]) - testing::srgb_to_linear(sky.rgba[i]);
  };
  // The expected share: the single-scattered sun's part of the red radiance
  // (dust.vert), from the cluster's light.
  const std::vector<ClusterLight> light =
      light_clusters(clusters, sun, camera.position, LightingGrid{s.lighting_cells, s.epsilon});
  const double cos_theta = (in_shaft - camera.position).normalized().dot(sun);
  double g = s.phase_g, total_sun = 0, direct = 0;
  for (int i = 0; i < 4; ++i) {
    const double p = (1 - g * g) / std::pow(1 + g * g - 2 * g * cos_theta, 1.5);
    total_sun += p * light[0].sun[size_t(i)];
    if (i == 0) direct = p * light[0].sun[0];
    g *= kOctaveEccentricity;
  }
  const double total = s.ambient.x() * light[0].sky + s.sun_color.x() * total_sun;
  const double expected = 1.0 - s.sun_color.x() * direct / total;
  const double in_ratio = dust(shaded, in_shaft) / dust(sunlit, in_shaft);
  const double beside_ratio = dust(shaded, beside) / dust(sunlit, beside);
  std::printf("dust in the airframe's shadow %.3f as bright as in the sun (expected %.3f), beside it %.3f\n",
              in_ratio, expected, beside_ratio);
  ASSERT_LT(expected, 0.8) << "the single-scattered sun must be a good share of the light";
  EXPECT_NEAR(in_ratio, expected, 0.03);
  EXPECT_NEAR(beside_ratio, 1.0, 0.01);
}

}  // namespace
}  // namespace brownout::render
