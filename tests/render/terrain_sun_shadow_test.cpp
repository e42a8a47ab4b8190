// The terrain's shadow from the sun (render/terrain_sun_shadow.h): a ridge
// across the sun's path shades the land behind it over the length its
// height and the sun's elevation give, the aircraft and the dust within
// that shadow lose the sun, and the map converges with its cells.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "render/aircraft_pass.h"
#include "render/terrain_sun_shadow.h"
#include "render_test_support.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

// A smooth ridge along x across a flat plain at z = 0, a Gaussian of height
// kRidgeHeight and width kRidgeWidth in y (a 30 m hill, its flanks 50.5
// degrees at the steepest), in strips 0.25 m wide, each with its own
// vertices and normal (or `strip` wide: a mesh as coarse as a terrain's,
// its creases between the map's cell centres).
constexpr double kRidgeHeight = 30.0, kRidgeWidth = 15.0;
double ridge_height(double y) { return kRidgeHeight * std::exp(-0.5 * y * y / (kRidgeWidth * kRidgeWidth)); }
TriangleMesh ridge(double half = 200.0, double strip = 0.25) {
  std::vector<double> ys = {-half};
  for (double y = -60.0; y <= 60.0 + 1e-9; y += strip) ys.push_back(y);
  ys.push_back(half);
  TriangleMesh m;
  for (size_t k = 0; k + 1 < ys.size(); ++k) {
    const float y0 = float(ys[k]), y1 = float(ys[k + 1]);
    const float z0 = float(ridge_height(ys[k])), z1 = float(ridge_height(ys[k + 1]));
    const float h = float(half);
    const Eigen::Vector3f a(-h, y0, z0), b(h, y0, z0), c(h, y1, z1), d(-h, y1, z1);
    const Eigen::Vector3f n = (b - a).cross(d - a).normalized();
    const auto first = std::uint32_t(m.positions.size());
    for (const Eigen::Vector3f& p : {a, b, c, d}) {
      m.positions.push_back(p);
      m.normals.push_back(n);
      m.colors.push_back(Eigen::Vector3f(0.55f, 0.47f, 0.36f));
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(first + i);
  }
  return m;
}

std::shared_ptr<physics::TerrainRaycast> relief_of(const TriangleMesh& m) {
  return std::make_shared<physics::TerrainRaycast>(m.positions, m.indices);
}

// The sun from -y, 30 degrees up.
const double kElevation = M_PI / 6;
const Eigen::Vector3d kSun = Eigen::Vector3d(0.0, -std::cos(kElevation), std::sin(kElevation));

// The reference, from the ridge's own function and the sun's disc, not the
// map: the ridge's horizon seen from (y, z) toward the sun, the largest
// elevation of its crest line (1 cm steps), and the share of a disc of
// the sun's angular diameter centred kElevation up that clears it.
double reference_visibility(double y, double z) {
  double horizon = -M_PI / 2;
  for (double q = y - 0.01; q > -60.0; q -= 0.01) horizon = std::max(horizon, std::atan2(ridge_height(q) - z, y - q));
  return sun_disc_above((kElevation - horizon) / (0.5 * kSunAngularDiameter));
}

// Where along y, at x = 0 on the plain, a visibility crosses `level`
// behind the ridge (scanned in 1 cm steps from its lee flank, 10 m past
// the crest, which faces away from the sun more steeply than it climbs).
template <typename F>
double crossing(F visibility, double level) {
  for (double y = 10.0; y < 120.0; y += 0.01)
    if (visibility(y) >= level) return y;
  return 1e9;
}
double crossing(const TerrainSunShadow& m, double level) {
  return crossing([&](double y) { return m.visibility({0.0, y, ridge_height(y)}); }, level);
}
double reference_crossing(double level) {
  return crossing([](double y) { return reference_visibility(y, ridge_height(y)); }, level);
}

TEST(TerrainSunShadow, TheShareOfADiscAboveALineIsItsArea) {
  // Against a count of a unit disc's points on a 2000 x 2000 grid above
  // the line y = -d (the disc's centre d radii above it).
  for (const double d : {-1.0, -0.5, 0.0, 0.3, 0.5, 0.9, 1.0}) {
    long in = 0, above = 0;
    for (int j = 0; j < 2000; ++j)
      for (int i = 0; i < 2000; ++i) {
        const double x = -1 + (i + 0.5) / 1000, y = -1 + (j + 0.5) / 1000;
        if (x * x + y * y > 1) continue;
        ++in;
        if (y > -d) ++above;
      }
    EXPECT_NEAR(sun_disc_above(d), double(above) / double(in), 2e-4) << d;
  }
}

TEST(TerrainSunShadow, ARidgeShadesThePlainBehindItAsItsCrestAndTheSunsDiscSay) {
  const TriangleMesh mesh = ridge();
  const auto relief = relief_of(mesh);
  const TerrainSunShadow m = bake_terrain_sun_shadow(*relief, kSun);
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.visibility({0, -20, ridge_height(-20)}), 1.0);  // the sunward flank
  EXPECT_EQ(m.visibility({0, 0, kRidgeHeight}), 1.0);         // the crest
  EXPECT_EQ(m.visibility({0, 30, ridge_height(30)}), 0.0);
  EXPECT_EQ(m.visibility({0, 80, 0}), 1.0);
  const double edge = crossing(m, 0.5), expected = reference_crossing(0.5);
  std::printf("the shadow ends %.3f m behind the crest (the ridge's horizon: %.3f)\n", edge, expected);
  EXPECT_NEAR(edge, expected, 0.1);
  // The penumbra, 10-90%: about 3/4 m of plain, the crest 50 m off. The map
  // takes the crest as one line at the distance of the point that sets
  // h_s; a round crest's tangent point moves with the sun's elevation
  // across the disc, which widens the band by about a tenth.
  const double measured = crossing(m, 0.9) - crossing(m, 0.1);
  const double band = reference_crossing(0.9) - reference_crossing(0.1);
  std::printf("penumbra 10-90%%: %.3f m on the plain (the ridge's horizon: %.3f)\n", measured, band);
  EXPECT_NEAR(measured, band, 0.15 * band);
  // Above the plain, 30 m behind the crest: the shadow line's height there.
  double line = 0;
  while (reference_visibility(30.0, line) < 0.5) line += 0.01;
  EXPECT_EQ(m.visibility({0, 30, line - 0.5}), 0.0);
  EXPECT_EQ(m.visibility({0, 30, line + 0.5}), 1.0);
  EXPECT_NEAR(m.visibility({0, 30, line}), 0.5, 0.1);
  // A cluster on the line: half its particles in the sun; well above, all.
  EXPECT_NEAR(m.visibility({0, 30, line}, 2.0), 0.5, 0.1);
  EXPECT_NEAR(m.visibility({0, 30, line + 8.0}, 2.0), 1.0, 0.001);
  // Clusters on the ground near the shadow's end, where the crest is 50 m
  // off and the penumbra (0.3 m of height) is comparable with their sigma:
  // the share of the sun over their particles above the ground, against
  // the ridge's horizon averaged over the same particles (2 cm steps).
  for (const double sigma : {0.3, 1.0, 2.0})
    for (const double y : {50.0, 52.0, 54.0}) {
      const double g = ridge_height(y), zc = g + 0.5 * sigma;
      double sum = 0, mass = 0;
      for (double z = g + 0.01; z < zc + 6 * sigma; z += 0.02) {
        const double w = std::exp(-0.5 * std::pow((z - zc) / sigma, 2));
        sum += w * reference_visibility(y, z);
        mass += w;
      }
      EXPECT_NEAR(m.visibility({0, y, zc}, sigma), sum / mass, 0.02) << "sigma " << sigma << ", y " << y;
    }
  // Off the map nothing casts.
  EXPECT_EQ(m.visibility({0, 500, -50}), 1.0);
}

TEST(TerrainSunShadow, FlatGroundCastsNothingAndALowOrOverheadSunNoMap) {
  const TriangleMesh flat = testing::flat_ground(200, 3.0, Eigen::Vector3f::Ones());
  const auto relief = relief_of(flat);
  // Nothing casts: no map, every point lit.
  const TerrainSunShadow m = bake_terrain_sun_shadow(*relief, kSun);
  EXPECT_TRUE(m.empty());
  for (double x = -190; x <= 190; x += 17.3)
    for (double y = -190; y <= 190; y += 13.1) EXPECT_EQ(m.visibility({x, y, 3.0}), 1.0) << x << " " << y;
  // The ridge under a sun higher than its steepest flank (50.5 degrees):
  // nothing either.
  const TriangleMesh hill = ridge();
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief_of(hill), Eigen::Vector3d(0, -std::cos(0.9), std::sin(0.9))).empty());
  EXPECT_FALSE(bake_terrain_sun_shadow(*relief_of(hill), Eigen::Vector3d(0, -std::cos(0.6), std::sin(0.6))).empty());
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief, Eigen::Vector3d(0, -1, 0)).empty());
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief, Eigen::Vector3d(0, 0.3, -1)).empty());
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief, Eigen::Vector3d(0, 0, 1)).empty());
  // A sun a tenth of a degree from the zenith: its disc's edge is past the
  // zenith, yet nothing on flat ground or the ridge is in shadow.
  const double high = (90.0 - 0.1) * M_PI / 180;
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief, Eigen::Vector3d(0, -std::cos(high), std::sin(high))).empty());
  EXPECT_TRUE(bake_terrain_sun_shadow(*relief_of(ridge()), Eigen::Vector3d(0, -std::cos(high), std::sin(high))).empty());
}

TEST(TerrainSunShadow, TheShadowsEdgeConvergesWithTheMapsCells) {
  // The map's cells, a numerical parameter: the shadow's end on the plain
  // at 4 sizes around the default, on a plain of the 2 km default
  // terrain's size (the default's cells there are 2 m).
  const TriangleMesh mesh = ridge(1000.0);
  const auto relief = relief_of(mesh);
  const double expected = reference_crossing(0.5);
  std::vector<double> errors;
  for (const int cells : {256, 512, 1024, 2048}) {
    const TerrainSunShadow m = bake_terrain_sun_shadow(*relief, kSun, cells);
    errors.push_back(std::abs(crossing(m, 0.5) - expected));
    std::printf("  %4d cells (%.2f m): the shadow's end errs by %.3f m of its %.1f\n", cells, m.cell, errors.back(),
                expected);
  }
  // At every size within a quarter cell (the march samples the crest
  // within half a step, a quarter cell; beyond that the map is wrong); at
  // the default within 1% of the shadow's length, and refining once more
  // moves the end by less than that.
  const double cells_m[4] = {2000.0 / 255, 2000.0 / 511, 2000.0 / 1023, 2000.0 / 2047};
  for (int k = 0; k < 4; ++k) EXPECT_LT(errors[size_t(k)], 0.25 * cells_m[k]) << k;
  EXPECT_LT(errors[2], 0.01 * expected);
  EXPECT_LT(std::abs(errors[2] - errors[3]), 0.01 * expected);
}

// Lit frames over the ridge: the ground, an aircraft and a cluster in the
// shadow keep the sky's light only.
struct RidgeView {
  TriangleMesh mesh = ridge();
  FrameRenderer renderer{testing::shared_context(), testing::shader_dir(), 320, 180, &mesh};
  RenderSettings s;
  RidgeView() {
    s.sun_direction = kSun.cast<float>();
    renderer.set_terrain_relief(relief_of(mesh));
  }
};

TEST(TerrainSunShadow, TheGroundBehindTheRidgeKeepsTheSkysLightOnly) {
  RidgeView v;
  // The map is made by prepare (a host's first frame does not wait for it).
  EXPECT_TRUE(v.renderer.terrain_sun_shadow().empty());
  v.renderer.prepare(v.s);
  EXPECT_FALSE(v.renderer.terrain_sun_shadow().empty());
  // From above the plain behind the ridge, looking down and sunward; near,
  // so that the haze adds little of the horizon's colour.
  const Camera camera = testing::framed_camera({0, 64, 12}, {0, 50, 0}, 320, 180, 60.0);
  const Image shaded = v.renderer.render(camera, v.s, {});
  v.renderer.set_terrain_relief(nullptr);
  const Image clear = v.renderer.render(camera, v.s, {});
  const Eigen::Vector3d in_shadow(0, 46, ridge_height(46)), beyond(0, 58, ridge_height(58));
  // The sky's share of the light there, on the ridge's foot (its slope
  // turns it 3 degrees from the sun).
  const double slope = -46.0 / (kRidgeWidth * kRidgeWidth) * ridge_height(46);
  const double cosine = Eigen::Vector3d(0, -slope, 1).normalized().dot(kSun);
  const double expected = v.s.ambient.mean() / (v.s.ambient.mean() + v.s.sun_color.mean() * cosine);
  const double ratio = testing::row_brightness(shaded, camera, in_shadow) /
                       testing::row_brightness(clear, camera, in_shadow);
  const double outside = testing::row_brightness(shaded, camera, beyond) /
                         testing::row_brightness(clear, camera, beyond);
  std::printf("the plain behind the ridge %.3f as bright as in the sun (expected %.3f), beyond its shadow %.3f\n",
              ratio, expected, outside);
  EXPECT_NEAR(ratio, expected, 0.01);
  EXPECT_NEAR(outside, 1.0, 0.01);
  // The shadow's end where the ridge's horizon puts it: the frame's
  // brightness along the plain crosses halfway within half a metre of it.
  const double expected_edge = reference_crossing(0.5);
  double edge = 0;
  for (double y = 46.0; y < 58.0; y += 0.05) {
    const Eigen::Vector3d p(0, y, ridge_height(y));
    const double r = testing::row_brightness(shaded, camera, p) / testing::row_brightness(clear, camera, p);
    if (r > 0.5 * (1.0 + expected)) {
      edge = y;
      break;
    }
  }
  std::printf("in the frame the shadow ends at y = %.2f m (the ridge's horizon: %.2f)\n", edge, expected_edge);
  EXPECT_NEAR(edge, expected_edge, 0.5);

  // The sunward side, lit whole, keeps all its light: no pixel darker than
  // without the map, on a ridge built of 7.3 m strips (a terrain's mesh,
  // its creases between the map's cell centres). (Acne where the ground
  // rises toward a low sun nearly as steeply as its rays, the case the
  // terrain's own comparison with the map's ground is for, is held by the
  // golden dune_shadows: without that comparison it differs by up to 19
  // levels on 1.7% of its pixels.)
  const TriangleMesh coarse = ridge(200.0, 7.3);
  FrameRenderer coarse_renderer(testing::shared_context(), testing::shader_dir(), 320, 180, &coarse);
  const Camera sunward = testing::framed_camera({0, -75, 20}, {0, -20, 8}, 320, 180, 60.0);
  coarse_renderer.set_terrain_relief(relief_of(coarse));
  const Image flank = coarse_renderer.render(sunward, v.s, {});
  coarse_renderer.set_terrain_relief(nullptr);
  const Image flank_clear = coarse_renderer.render(sunward, v.s, {});
  double darkest = 1.0;
  for (size_t i = 0; i < flank.rgba.size(); i += 4)
    if (flank_clear.rgba[i] > 0)
      darkest = std::min(darkest, double(flank.rgba[i]) / double(flank_clear.rgba[i]));
  std::printf("the sunward side: darkest pixel %.4f of its level without the map\n", darkest);
  EXPECT_GT(darkest, 0.995);
}

TEST(TerrainSunShadow, AnAircraftAndTheDustInTheShadowLoseTheSun) {
  // The UH-60M 2 m over the ground 40 m behind the crest, wholly below the
  // shadow line (8.2 m up there, the ground 0.9 m), and a cluster beside it. Each is drawn
  // in the ridge's shadow, and without the ridge's shadow but with no sun
  // at all: their pixels must agree.
  RidgeView v;
  const tools::AircraftDefinition uh60 =
      tools::load_aircraft_definition("UH-60M", tools::default_assets_dir(), {"test", 0}, "aircraft");
  const int id = v.renderer.add_aircraft(uh60.spec, uh60.airframe);
  physics::AircraftState pose;
  pose.position = {0, 40, ridge_height(40) + 2.0};
  const AircraftPose poses[] = {{id, pose}};
  const std::vector<physics::Cluster> dust = {
      testing::cluster_with_depth({12, 40, 3.5}, 1.0, 1.0, Eigen::Vector3f(0.6f, 0.5f, 0.4f))};
  const Camera camera = testing::framed_camera({6, 62, 8}, {6, 40, 3}, 320, 180, 60.0);
  const Image shaded = v.renderer.render(camera, v.s, dust, poses);
  const Image plain = v.renderer.render(camera, v.s, {});
  // The relief kept without the sun: it also sets the ground under the
  // dust, whose light (the sky's, here) reaches the cluster from below.
  RenderSettings no_sun = v.s;
  no_sun.sun_color = Eigen::Vector3f::Zero();
  const Image sunless = v.renderer.render(camera, no_sun, dust, poses);
  v.renderer.set_terrain_relief(nullptr);
  const Image sunlit = v.renderer.render(camera, v.s, dust, poses);
  // Over the pixels the aircraft or the dust changes (against the frame
  // without them, in the shadow): the shaded frame against the sunless
  // one, and how much the sun would have added.
  long pixels = 0;
  double difference = 0, sun_adds = 0;
  for (size_t i = 0; i < shaded.rgba.size(); i += 4) {
    int changed = 0;
    for (int c = 0; c < 3; ++c) changed = std::max(changed, std::abs(int(shaded.rgba[i + c]) - int(plain.rgba[i + c])));
    if (changed < 8) continue;
    ++pixels;
    for (int c = 0; c < 3; ++c) {
      difference += std::abs(int(shaded.rgba[i + c]) - int(sunless.rgba[i + c])) / 3.0;
      sun_adds += std::abs(int(sunlit.rgba[i + c]) - int(sunless.rgba[i + c])) / 3.0;
    }
  }
  ASSERT_GT(pixels, 500);
  std::printf("%ld pixels of aircraft and dust in the ridge's shadow: %.2f levels from the sunless frame "
              "(the sun adds %.1f)\n", pixels, difference / pixels, sun_adds / pixels);
  EXPECT_LT(difference / pixels, 1.0);
  EXPECT_GT(sun_adds / pixels, 15.0);
}

}  // namespace
}  // namespace brownout::render
