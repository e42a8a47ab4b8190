// The airframe's outline (render/aircraft_pass.cpp, build_aircraft_mesh):
// the single-rotor presets' ellipsoid cabin, the tandem's box-like hull and
// its aft pylon.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/aircraft_pass.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"

namespace brownout::render {
namespace {

// The cabin's triangles only: the first `count` of the mesh.
struct Solid {
  double volume = 0;  // by the divergence theorem: positive when the faces' order and normals point out
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  double outward = 0;  // the smallest cosine between a vertex normal and the way out from the centre
};

Solid cabin_of(const AircraftMesh& mesh, size_t count, const Eigen::Vector3d& centre) {
  Solid s;
  for (size_t i = 0; i + 2 < count; i += 3) {
    const Eigen::Vector3d a = mesh.positions[i].cast<double>() - centre, b = mesh.positions[i + 1].cast<double>() - centre,
                          c = mesh.positions[i + 2].cast<double>() - centre;
    s.volume += a.dot(b.cross(c)) / 6.0;
  }
  s.outward = 1.0;
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p = mesh.positions[i].cast<double>();
    s.lo = s.lo.cwiseMin(p);
    s.hi = s.hi.cwiseMax(p);
    const Eigen::Vector3d out = p - centre;
    if (out.norm() > 1e-6) s.outward = std::min(s.outward, mesh.normals[i].cast<double>().dot(out.normalized()));
  }
  return s;
}

tools::AircraftDefinition preset(const char* name) {
  return tools::load_aircraft_definition(name, tools::default_assets_dir(), {"test", 0}, "aircraft");
}

TEST(Airframe, TheTandemIsABoxLikeHullWithAPylonUnderItsAftHub) {
  const tools::AircraftDefinition ch47 = preset("CH-47F");
  const Airframe& f = ch47.airframe;
  ASSERT_GT(f.cabin_squareness, 2.0);
  const AircraftMesh mesh = build_aircraft_mesh(ch47.spec, f);
  const Eigen::Vector3d centre(f.cabin_x, 0, -(f.cabin_floor + 0.5 * f.cabin_height));
  const size_t hull = 32 * 32 * 6;  // slices x stations x two triangles
  ASSERT_GT(mesh.positions.size(), hull);
  const Solid s = cabin_of(mesh, hull, centre);
  // It fills its box: length, width and height as given.
  EXPECT_NEAR(s.hi.x() - s.lo.x(), f.cabin_length, 1e-3 * f.cabin_length);
  EXPECT_NEAR(s.hi.y() - s.lo.y(), f.cabin_width, 1e-2 * f.cabin_width);
  EXPECT_NEAR(s.hi.z() - s.lo.z(), f.cabin_height, 1e-2 * f.cabin_height);
  // Most of the box, where an ellipsoid holds pi/6 = 52% of it (the egg).
  const double box = f.cabin_length * f.cabin_width * f.cabin_height;
  EXPECT_GT(s.volume, 0.8 * box);
  EXPECT_LT(s.volume, box);
  EXPECT_GT(s.outward, 0.0);  // every normal points out
  // The pylon: solid above the roof under the aft hub, up to near it.
  const physics::RotorSpec& aft = ch47.spec.rotors[1];
  ASSERT_LT(aft.hub_body.x(), 0.0);
  const double roof = -(f.cabin_floor + f.cabin_height);
  double highest = 0;  // above the roof, m
  for (size_t i = hull; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d p = mesh.positions[i].cast<double>();
    if (std::abs(p.x() - aft.hub_body.x()) < 0.1 * f.cabin_length && std::abs(p.y()) > 0.3)
      highest = std::max(highest, roof - p.z());  // wider than a mast: the fairing
  }
  EXPECT_GT(highest, 0.8 * (roof - aft.hub_body.z()));
}

TEST(Airframe, SingleRotorPresetsKeepTheirEllipsoidCabin) {
  for (const char* name : {"UH-60M", "Bell-407"}) {
    const tools::AircraftDefinition d = preset(name);
    const Airframe& f = d.airframe;
    const AircraftMesh mesh = build_aircraft_mesh(d.spec, f);
    const Eigen::Vector3d centre(f.cabin_x, 0, -(f.cabin_floor + 0.5 * f.cabin_height));
    const Solid s = cabin_of(mesh, 32 * 16 * 6, centre);
    const double ellipsoid = std::numbers::pi / 6.0 * f.cabin_length * f.cabin_width * f.cabin_height;
    EXPECT_NEAR(std::abs(s.volume), ellipsoid, 0.03 * ellipsoid) << name;  // 32 x 16 facets: 1-2% short
  }
}

}  // namespace
}  // namespace brownout::render
