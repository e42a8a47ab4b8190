#include <gtest/gtest.h>

#include <cmath>

#include "physics/entrainment.h"
#include "common/error.h"
#include "tools/scene/drawn_terrain.h"
#include "tools/scene/scene.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

const std::filesystem::path kData = BROWNOUT_TEST_SOURCE_DIR "/tests/data";

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "s.yaml", kData);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, ReadsTheValidScene) {
  const Scene s = load_scene(kData / "valid_scene.yaml");
  EXPECT_EQ(s.camera.width, 64);
  EXPECT_EQ(s.camera.height, 36);
  EXPECT_EQ(s.frame_count, 3);
  EXPECT_NEAR(s.camera.vertical_fov_rad, 40.0 * M_PI / 180.0, 1e-12);
  ASSERT_TRUE(s.terrain.has_value());
  EXPECT_EQ(s.clusters.size(), 2u);
  EXPECT_TRUE(s.settings.lit);
}

TEST(SceneFile, LengthsTakeUnits) {
  const Scene s = parse_scene(
      "image: {width: 8, height: 8}\ncamera: {position: [0,0,10], heading_deg: 90, near: \"1 ft\", "
      "far: \"2 km\"}\n",
      "s.yaml", kData);
  EXPECT_NEAR(s.camera.near_m, 0.3048, 1e-12);
  EXPECT_NEAR(s.camera.far_m, 2000.0, 1e-9);
  EXPECT_NEAR(s.camera.forward.x(), 1.0, 1e-12);  // heading 90: east
}

TEST(SceneFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("image: {width: 8, height: 8}\ncamera:\n  position: [0, 0, 1]\n  nearr: 2\n"),
            "s.yaml:4: camera.nearr: unknown key");
  EXPECT_EQ(error_of("image: {width: 8, height: 8}\ncamera:\n  position: [0, 0, 1]\n  near: -2\n"),
            "s.yaml:4: camera.near: must be > 0 (got -2)");
  EXPECT_NE(error_of("image: {width: 8}\ncamera: {position: [0,0,1]}\n").find("image.height"),
            std::string::npos);
  EXPECT_NE(error_of("image: {width: 8, height: 8}\ncamera: {position: [0,0,1], near: \"3 furlongs\"}\n")
                .find("unknown unit 'furlongs' (use m, km, ft)"),
            std::string::npos);
}

TEST(SceneFile, TheShutterAndTheSamplesReachTheRenderSettings) {
  const Scene defaults = parse_scene("image: {width: 8, height: 8}\ncamera: {position: [0,0,1]}\n", "s.yaml", kData);
  EXPECT_DOUBLE_EQ(defaults.settings.shutter_s, 0.5 / 30.0);  // 180 degrees at 30 fps
  EXPECT_EQ(defaults.settings.samples, 4);
  const Scene s = parse_scene(
      "image: {width: 8, height: 8, samples: 2}\nframes: {count: 2, fps: 25, shutter_angle: 90}\n"
      "camera: {position: [0,0,1]}\n",
      "s.yaml", kData);
  EXPECT_DOUBLE_EQ(s.settings.shutter_s, 0.01);
  EXPECT_EQ(s.settings.samples, 2);
  // The memory estimate counts the samples (2 as the 4 llvmpipe gives) in
  // lit frames only.
  EXPECT_EQ(render_target_bytes(100, 10, s.settings), 1000 * (kBytesPerPixel + 4 * kBytesPerSample));
  render::RenderSettings unlit = s.settings;
  unlit.lit = false;
  EXPECT_EQ(render_target_bytes(100, 10, unlit), 1000 * kBytesPerPixel);
  EXPECT_NE(error_of("image: {width: 5000, height: 5000}\ncamera: {position: [0,0,1]}\n").find(
                "image.samples: 1 would save"),
            std::string::npos);
}

TEST(SceneFile, UnlitModeAndColours) {
  const Scene s = parse_scene(
      "image: {width: 8, height: 8}\ncamera: {position: [0,0,1], look_at: [0,1,1]}\nlighting: unlit\n"
      "sky: {background: [0.1, 0.2, 0.3]}\n",
      "s.yaml", kData);
  EXPECT_FALSE(s.settings.lit);
  EXPECT_FLOAT_EQ(s.settings.background.y(), 0.2f);
}

TEST(SceneFile, ALongFileIsReadAndOneOverTheSizeCapIsRefusedBeforeParsing) {
  // 300,000 values (1.2 MB): yaml-cpp needed about 180 MB for them and was
  // capped at 250,000; now the scene reader reads them all and names the
  // key nobody asked for.
  std::string text = "image: {width: 64, height: 36}\nlist:\n";
  for (int i = 0; i < 300'000; ++i) text += "- 1\n";
  EXPECT_EQ(error_of(text), "s.yaml:2: list: unknown key");
  text.append(size_t(kMaxYamlBytes), '#');
  EXPECT_NE(error_of(text).find("s.yaml: larger than 16 MiB"), std::string::npos) << error_of(text);
}

TEST(SceneFile, NumbersReadAsYamlReadsThem) {
  // An underflow is zero, as strtod and yaml-cpp read it, not "not finite".
  EXPECT_EQ(error_of("image: {width: 8, height: 8}\ncamera: {position: [0, 0, 1], near: 1e-400}\n"),
            "s.yaml:2: camera.near: must be > 0 (got 0)");
  EXPECT_NE(error_of("image: {width: 8, height: 8}\ncamera: {position: [0, 0, 1], near: 1e400}\n").find("finite"),
            std::string::npos);
  // One sign at most.
  EXPECT_NE(error_of("image: {width: 8, height: +-8}\n").find("image.height: must be a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("image: {width: 8, height: 8}\ncamera: {position: [0, 0, +-1]}\n").find("camera.position"),
            std::string::npos);
}

TEST(SceneFile, KeysGivenTwiceAreErrorsAtTheSecond) {
  EXPECT_EQ(error_of("image: {width: 64, height: 36}\nframes: {count: 2}\nframes: {count: 3}\n"),
            "s.yaml:3: frames: given twice in one mapping (first at line 2)");
  // In a list item as well.
  EXPECT_EQ(error_of("a: {k: 1}\nb: [{k: 1}, {k: 1}, {k: 1, k: 2}]\n"),
            "s.yaml:2: b[2].k: given twice in one mapping (first at line 2)");
}

// A UH-60M landing at (3, 4) heading east over `terrain` (its section's
// mapping), over fine dust.
std::string landing_over(const std::string& terrain) {
  return "terrain: " + terrain + "\n"
         "aircraft: {preset: UH-60M}\n"
         "trajectory:\n"
         "  keyframes:\n"
         "    - {t: 0, position: [0, 0, 8], heading_deg: 0}\n"
         "    - {t: 1.5, position: [0, 0, 3], heading_deg: 90}\n"
         "ground_cover: {preset: fine_dust}\n"
         "simulation: {landing_point: [3, 4, 0]}\n";
}

TEST(SceneFile, GroundObjectsStandAroundTheLandingPointOnTheDrawnMeshOnly) {
  // quad.obj is 20 m square: objects out to 14 m of the landing point, 2 m
  // clear of it, dense enough for dozens of them on it.
  const std::string terrain = "{mesh: quad.obj, objects: {clear_radius: 2 m, radius: 14 m, per_hectare: 2000}}";
  const std::string flight = landing_over(terrain);
  const Scene s = parse_scene(flight, "s.yaml", kData);
  const std::shared_ptr<const render::TriangleMesh> drawn = drawn_terrain(s);
  ASSERT_TRUE(drawn);
  // The physics' mesh is the file's; the drawn one has the objects too.
  const size_t objects = drawn->triangle_count() - s.terrain->loaded->triangle_count();
  EXPECT_GT(objects, 8u * 20u);
  EXPECT_EQ(s.flow->terrain->triangle_count(), s.terrain->loaded->triangle_count());
  // Centred on the landing point: none within the clear radius of it.
  for (size_t i = s.terrain->loaded->positions.size(); i < drawn->positions.size(); ++i)
    EXPECT_GT((drawn->positions[i].head<2>().cast<double>() - Eigen::Vector2d(3, 4)).norm(), 2.0 - 1.0);
  std::string off = flight;
  off.replace(off.find(terrain), terrain.size(), "{mesh: quad.obj, objects: false}");
  const Scene none = parse_scene(off, "s.yaml", kData);
  EXPECT_EQ(drawn_terrain(none), none.terrain->loaded);
  std::string sparse = flight;
  sparse.replace(sparse.find("per_hectare: 2000"), 17, "per_hectare: 200");
  const Scene few = parse_scene(sparse, "s.yaml", kData);
  EXPECT_LT(drawn_terrain(few)->triangle_count() - few.terrain->loaded->triangle_count(), objects / 5);
}

TEST(SceneFile, TheLandingMarkingLiesAtTheLandingPointAlongTheFinalHeading) {
  const std::string flight = landing_over("{mesh: quad.obj}");
  const Scene s = parse_scene(flight, "s.yaml", kData);
  EXPECT_TRUE(s.settings.pad_marking);
  EXPECT_FLOAT_EQ(s.settings.pad_centre.x(), 3.0f);
  EXPECT_FLOAT_EQ(s.settings.pad_centre.y(), 4.0f);
  // Heading 90 degrees (clockwise from north): the approach runs east.
  EXPECT_NEAR(s.settings.pad_forward.x(), 1.0f, 1e-6f);
  EXPECT_NEAR(s.settings.pad_forward.y(), 0.0f, 1e-6f);
  std::string off = flight;
  off.replace(off.find("{mesh: quad.obj}"), 16, "{mesh: quad.obj, pad_marking: false}");
  EXPECT_FALSE(parse_scene(off, "s.yaml", kData).settings.pad_marking);
  // No ground cover, no landing point: no marking.
  EXPECT_FALSE(parse_scene("terrain: {mesh: quad.obj}\n", "s.yaml", kData).settings.pad_marking);
}

TEST(SceneFile, TheGroundsTextureIsOnUnlessTheTerrainSaysOff) {
  EXPECT_TRUE(parse_scene("terrain: {mesh: quad.obj}\n", "s.yaml", kData).settings.terrain_texture);
  EXPECT_FALSE(parse_scene("terrain: {mesh: quad.obj, texture: false}\n", "s.yaml", kData).settings.terrain_texture);
  EXPECT_THROW(parse_scene("terrain: {mesh: quad.obj, texture: 3}\n", "s.yaml", kData), InputError);
}

// yaml-cpp 0.7's LoadAll never returned on these (each read of the "next
// document" consumed nothing); each must end in an error naming its line.
TEST(SceneFile, AStrayCommaAtTheTopOfADocumentIsAnErrorNotAHang) {
  EXPECT_EQ(error_of(","), "s.yaml:1: a ',' outside any [ ] or { } list");
  EXPECT_EQ(error_of("# a comment\n\n, a"), "s.yaml:3: a ',' outside any [ ] or { } list");
  EXPECT_EQ(error_of("--- ,"), "s.yaml:1: a ',' outside any [ ] or { } list");
  EXPECT_EQ(error_of("{image: {width: 64, height: 36}}\n,\n"), "s.yaml:2: a ',' outside any [ ] or { } list");
  EXPECT_EQ(error_of("x\n,"), "s.yaml:2: a ',' outside any [ ] or { } list");
  EXPECT_EQ(error_of("image: {width: 64, height: 36}\n---\n,"), "s.yaml:2: holds more than one YAML document (separated by ---); a scene is one document");
  // Where a mapping's next key should be, as well.
  EXPECT_EQ(error_of("image: {width: 64, height: 36}\n,\n"), "s.yaml:2: a ',' outside any [ ] or { } list");
}

}  // namespace
}  // namespace brownout::tools

namespace brownout::tools {
namespace {

// tests/data/two_materials.obj: pad west of x = 0, field east of it.
TEST(GroundCoverFromTerrain, MaterialsMapCellsInsideEachAndAtTheBoundaryWithinOneCell) {
  const Scene s = load_scene(kData / "two_materials.yaml");
  ASSERT_TRUE(s.dust.has_value());
  const physics::GroundCoverMap& map = s.dust->covers;
  ASSERT_EQ(map.covers().size(), 2u);
  const physics::GroundCover& pad = map.covers()[size_t(map.cover_at({-20, 10}))];
  const physics::GroundCover& field = map.covers()[size_t(map.cover_at({20, -10}))];
  EXPECT_EQ(pad.name, "desert_pavement");
  EXPECT_EQ(field.name, "field");  // an inline cover takes its key's name
  EXPECT_EQ(field.surface_loading, 2.0);
  EXPECT_EQ(map.cover_at({80, 0}), physics::GroundCoverMap::kBare);  // off the mesh
  // Cells of the UH-60M's size (R / 2 = 4.09 m) across the boundary at
  // x = 0, every 1 cm: a cell takes the material under its centre, so the
  // cells switch from pad to field within one cell of x = 0.
  physics::GroundCells cells(4.09, &map);
  double last_pad = -1e9, first_field = 1e9;
  for (double x = -10; x <= 10; x += 0.01) {
    const int c = cells.at({x, 3.3}).cover;
    const bool on_pad = &map.covers()[size_t(c)] == &pad;
    if (on_pad) last_pad = std::max(last_pad, x);
    if (!on_pad) first_field = std::min(first_field, x);
    if (x < -4.09) {
      EXPECT_TRUE(on_pad) << x;
    }
    if (x > 4.09) {
      EXPECT_FALSE(on_pad) << x;
    }
  }
  EXPECT_LT(last_pad, first_field);
  EXPECT_LE(std::abs(first_field), 4.09);
  // The terrain shows each: pad in its own colour, field (no colour in the
  // file) in its cover's albedo.
  const render::TriangleMesh& mesh = *s.terrain->loaded;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3f c = mesh.colors[mesh.indices[3 * t]];
    if (mesh.material_names[size_t(mesh.triangle_material[t])] == "pad")
      EXPECT_TRUE(c.isApprox(Eigen::Vector3f(0.35f, 0.28f, 0.22f))) << c.transpose();
    else
      EXPECT_TRUE(c.isApprox(field.albedo)) << c.transpose();
  }
}

TEST(GroundCoverFromTerrain, MaskPixelsMapCoversWithRowZeroNorth) {
  const Scene s = load_scene(kData / "cover_mask.yaml");
  const physics::GroundCoverMap& map = s.dust->covers;
  ASSERT_EQ(map.covers().size(), 2u);
  auto name_at = [&](double x, double y) { return map.covers()[size_t(map.cover_at({x, y}))].name; };
  EXPECT_EQ(name_at(-25, 25), "desert_pavement");  // north-west pixel
  EXPECT_EQ(name_at(25, 25), "fine_dust");
  EXPECT_EQ(name_at(-25, -25), "fine_dust");
  EXPECT_EQ(name_at(25, -25), "fine_dust");
}

TEST(GroundCoverFromTerrain, TheMixedLandingZoneHasItsThreeMaterials) {
  const Scene s = load_scene(BROWNOUT_TEST_SOURCE_DIR "/scenes/mixed_landing_zone.yaml");
  const physics::GroundCoverMap& map = s.dust->covers;
  auto name_at = [&](double x, double y) { return map.covers()[size_t(map.cover_at({x, y}))].name; };
  EXPECT_EQ(name_at(0, 0), "desert_pavement");
  EXPECT_EQ(name_at(34, 0), "desert_pavement");
  EXPECT_EQ(name_at(37, 0), "fine_dust");
  EXPECT_EQ(name_at(65, 0), "fine_dust");
  EXPECT_EQ(name_at(-60, 300), "desert_sand");
}

}  // namespace
}  // namespace brownout::tools
