#include "render/triangle_mesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace brownout::render {
namespace {

const std::string kData = BROWNOUT_TEST_SOURCE_DIR "/tests/data/";

void expect_quad_at_height_two(const TriangleMesh& m) {
  ASSERT_EQ(m.triangle_count(), 2u);
  for (const auto& p : m.positions) EXPECT_NEAR(p.z(), 2.0f, 1e-6f);
  for (const auto& n : m.normals) EXPECT_NEAR(std::abs(n.z()), 1.0f, 1e-5f);
}

TEST(TriangleMesh, ReadsObj) { expect_quad_at_height_two(load_mesh(kData + "quad.obj", {})); }

TEST(TriangleMesh, ReadsPlyWithVertexColours) {
  const TriangleMesh m = load_mesh(kData + "quad.ply", {});
  expect_quad_at_height_two(m);
  EXPECT_NEAR(m.colors[0].x(), 1.0f, 1e-6f);
  EXPECT_NEAR(m.colors[0].y(), 0.0f, 1e-6f);
}

TEST(TriangleMesh, ReadsGltfWithYUpConvertedToZUp) {
  const std::string path = kData + "quad.gltf";
  EXPECT_EQ(default_up_axis(path), UpAxis::kY);
  MeshLoadOptions options;
  options.up_axis = default_up_axis(path);
  expect_quad_at_height_two(load_mesh(path, options));
}

TEST(TriangleMesh, ShippedTerrainHasFlatPadAndDunes) {
  const TriangleMesh m =
      load_mesh(BROWNOUT_TEST_SOURCE_DIR "/assets/terrain/landing_zone.ply", {});
  EXPECT_GT(m.triangle_count(), 50000u);
  float lo = 1e9f, hi = -1e9f, pad = 0.0f, xmin = 1e9f, xmax = -1e9f;
  for (const auto& p : m.positions) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    if (std::hypot(p.x(), p.y()) < 60.0f) pad = std::max(pad, std::abs(p.z()));
  }
  EXPECT_EQ(pad, 0.0f);                 // the landing pad is flat at z = 0
  EXPECT_GT(hi - lo, 2.0f);             // dunes of a few metres ...
  EXPECT_LT(hi - lo, 20.0f);            // ... low ones
  EXPECT_NEAR(xmax - xmin, 2000.0f, 1.0f);  // 2 km across
}

TEST(TriangleMesh, RefusesMissingEmptyAndNonMeshFiles) {
  EXPECT_THROW(load_mesh(kData + "no_such_mesh.obj", {}), InputError);
  EXPECT_THROW(load_mesh(kData, {}), InputError);  // a folder
  try {
    load_mesh(BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs/empty_mesh.obj", {});
    FAIL() << "an empty mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty_mesh.obj"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_mesh(BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs/not_a_mesh.ply", {}),
               InputError);
  EXPECT_THROW(load_mesh(BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs/nan_vertex.obj", {}),
               InputError);
}

TEST(TriangleMesh, AMeshFileBeyondTheCapIsRefusedBeforeItIsRead) {
  // A sparse file: its size is what counts, no disk is used.
  const std::filesystem::path path = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / "huge_mesh.obj";
  { std::ofstream(path) << "v 0 0 0\n"; }
  std::filesystem::resize_file(path, kMaxMeshFileBytes + 1);
  try {
    load_mesh(path, {});
    FAIL() << "a mesh file beyond the cap was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 128 MiB are read"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(TriangleMesh, RefusesHugeCoordinatesAndMeshesWithoutArea) {
  const std::filesystem::path dir = BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs";
  EXPECT_THROW(load_mesh(dir / "huge_vertex.obj", {}), InputError);
  EXPECT_THROW(load_mesh(dir / "degenerate.obj", {}), InputError);
}

}  // namespace
}  // namespace brownout::render
