// Ground cover maps: cells take the cover under their centre (a mesh's
// materials by the ray cast, a raster), each cover keeps its own mass
// ledger, sizes and colour, and a landing on a pavement pad lifts far less
// than the same landing in the fine-dust field beside it.
#include "physics/ground_cover_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "wake_test_support.h"

namespace brownout::physics {
namespace {

GroundCover preset_cover(const char* name) {
  GroundCover c;
  EXPECT_TRUE(ground_cover_preset(name, &c)) << name;
  return c;
}

// A flat 200 m x 200 m grid of 2 m squares (two triangles each) centred on
// the origin; triangles whose centroid lies inside a circle of `pad_radius`
// about `pad_centre` are material 0, the rest material 1: a mesh of two
// materials as make_terrain writes them, its boundary a staircase of
// triangle edges.
struct TwoMaterialMesh {
  std::shared_ptr<const TerrainRaycast> terrain;
  std::vector<int> material;  // per triangle
};

TwoMaterialMesh two_material_mesh(const Eigen::Vector2d& pad_centre, double pad_radius) {
  const int n = 101;
  const double spacing = 2.0, half = 100.0;
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::uint32_t> indices;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      positions.emplace_back(float(-half + i * spacing), float(-half + j * spacing), 0.0f);
  TwoMaterialMesh mesh;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const std::uint32_t tris[2][3] = {{a, b, d}, {a, d, c}};
      for (const auto& t : tris) {
        indices.insert(indices.end(), {t[0], t[1], t[2]});
        const Eigen::Vector2d centroid =
            ((positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0f).head<2>().cast<double>();
        mesh.material.push_back((centroid - pad_centre).norm() < pad_radius ? 0 : 1);
      }
    }
  mesh.terrain = std::make_shared<const TerrainRaycast>(positions, indices);
  return mesh;
}

TEST(GroundCoverMap, TwoMaterialMeshMapsCellsInsideEachAndAtTheBoundaryWithinOneCell) {
  const double pad_radius = 20.0, cell = 4.0;
  const TwoMaterialMesh mesh = two_material_mesh({0, 0}, pad_radius);
  const GroundCoverMap map(
      {preset_cover("desert_pavement"), preset_cover("fine_dust")},
      GroundCoverMap::by_triangle(mesh.terrain, mesh.material, GroundCoverMap::kBare));
  GroundCells cells(cell, &map);
  // Inside each material: the cell holds its cover and that cover's loading.
  EXPECT_EQ(cells.at({0.3, -1.7}).cover, 0);
  EXPECT_EQ(cells.at({60, 45}).cover, 1);
  EXPECT_NEAR(cells.at({0.3, -1.7}).mass[0], 0.05 * cell * cell, 1e-12);
  EXPECT_NEAR(cells.at({60, 45}).mass[0], 5.0 * cell * cell, 1e-12);
  // Off the mesh: bare, nothing to lift.
  EXPECT_EQ(cells.at({150, 0}).cover, GroundCoverMap::kBare);
  EXPECT_EQ(cells.at({150, 0}).mass[0], 0.0);
  // Along 24 rays across the boundary, in 5 cm steps: a cell's cover is the
  // material under its centre, so it differs from the material under a
  // point only within a cell's half-diagonal of the boundary; the
  // staircase of 2 m triangles is itself within a triangle's diagonal of
  // the circle.
  const double tolerance = std::sqrt(2.0) * (0.5 * cell + 2.0);
  int checked = 0, differ = 0;
  for (int ray = 0; ray < 24; ++ray) {
    const double az = (ray + 0.37) * 2 * M_PI / 24;
    const Eigen::Vector2d dir(std::cos(az), std::sin(az));
    double first_field_point = -1, first_field_cell = -1;
    for (double r = 0; r <= 40; r += 0.05) {
      const Eigen::Vector2d p = r * dir;
      const int material = map.cover_at(p);
      const int in_cell = cells.at(p).cover;
      EXPECT_EQ(in_cell, map.cover_at(cells.centre_of(p))) << p.transpose();
      if (std::abs(r - pad_radius) > tolerance) {
        EXPECT_EQ(in_cell, r < pad_radius ? 0 : 1) << p.transpose();
        EXPECT_EQ(material, r < pad_radius ? 0 : 1) << p.transpose();
      }
      if (first_field_point < 0 && material == 1) first_field_point = r;
      if (first_field_cell < 0 && in_cell == 1) first_field_cell = r;
      differ += in_cell != material;
      ++checked;
    }
    // Where the cells switch to the field is within one cell (its diagonal)
    // of where the material does.
    EXPECT_LE(std::abs(first_field_cell - first_field_point), std::sqrt(2.0) * cell) << az;
  }
  std::printf("boundary: %d of %d points lie in a cell of the other cover\n", differ, checked);
  EXPECT_GT(differ, 0);  // the cells are coarser than the triangles: the check above has teeth
}

TEST(GroundCoverMap, RasterPixelsMapRowZeroToTheSouth) {
  CoverRaster r;
  r.min = {-10, -20};
  r.max = {10, 20};
  r.width = 2;
  r.height = 4;
  // South row: covers 0, 1; the rows above bare, then 1, 0 at the north.
  r.cover = {0,
             1,
             GroundCoverMap::kBare,
             GroundCoverMap::kBare,
             GroundCoverMap::kBare,
             GroundCoverMap::kBare,
             1,
             0};
  const GroundCoverMap map({preset_cover("desert_pavement"), preset_cover("fine_dust")},
                           GroundCoverMap::by_raster(r));
  EXPECT_EQ(map.cover_at({-5, -15}), 0);
  EXPECT_EQ(map.cover_at({5, -15}), 1);
  EXPECT_EQ(map.cover_at({-5, 15}), 1);
  EXPECT_EQ(map.cover_at({10, 20}), 0);  // the north-east corner belongs to the last pixel
  EXPECT_EQ(map.cover_at({0, 0}), GroundCoverMap::kBare);
  EXPECT_EQ(map.cover_at({11, 0}), GroundCoverMap::kBare);
}

// The mixed landing zone of assets/terrain/mixed_landing_zone.obj in
// outline (tools/programs/make_terrain.cpp): a desert-pavement pad of 35 m radius at
// the origin, a strip of desert sand 50-70 m west of it, fine dust around.
constexpr double kPadRadius = 35.0;

GroundCoverMap mixed_zone() {
  GroundCover sand = preset_cover("desert_sand");
  // Two sizes, so the flattened bins of several covers are exercised.
  sand.size_bins = {{100e-6, 0.3}, {200e-6, 0.7}};
  return GroundCoverMap({preset_cover("desert_pavement"), preset_cover("fine_dust"), sand},
                        [](const Eigen::Vector2d& p) {
                          if (p.norm() < kPadRadius) return 0;
                          return std::abs(p.x() + 60.0) < 10.0 ? 2
                                                               : 1;  // a sand strip 50-70 m west
                        });
}

TEST(GroundCoverMap, MassLedgerIsExactPerCoverOverALandingAcrossCovers) {
  const AircraftSpec a = testing::preset("UH-60M");
  SimulationOptions o;
  o.cluster_budget = 2000;  // small: the budget's recycling runs too
  o.recycle_radius = 4.0;   // and the distance recycling
  Simulation sim(a, testing::kMassUh60, mixed_zone(), o);
  // From the west, low over the sand strip and the field, onto the pad.
  const Trajectory path({{0, {-85, 0, 10}}, {6, {-30, 0, 5}}, {9, {0, 0, 1.5}}, {10, {0, 0, 0}}});
  double worst[3] = {0, 0, 0};
  // Each cluster keeps its source's sizes and colour, wherever it flies:
  // checked every half second over the flight (clusters of every cover are
  // in the air at some time, not all at the end).
  int from[3] = {0, 0, 0};
  auto check_clusters = [&] {
    const std::vector<Cluster> drawn = sim.render_clusters();
    ASSERT_EQ(drawn.size(), sim.dust().size());
    for (size_t i = 0; i < drawn.size(); ++i) {
      const int c = sim.source_cover(sim.dust()[i]);
      ++from[c];
      const GroundCover& cover = sim.covers().covers()[size_t(c)];
      EXPECT_EQ(drawn[i].color, cover.albedo);
      bool size_of_cover = false;
      for (const SizeBin& b : cover.bins()) size_of_cover |= b.diameter == sim.dust()[i].diameter;
      EXPECT_TRUE(size_of_cover) << c << " " << sim.dust()[i].diameter;
    }
  };
  for (int k = 1; k <= 10 * 60; ++k) {
    const AircraftState s = path.state_at(k / 60.0);
    sim.update(s, s.position.z(), 1.0 / 60);
    if (k % 30 == 0) check_clusters();
    const std::vector<MassBudget> by = sim.mass_budget_by_cover();
    for (size_t c = 0; c < 3; ++c)
      if (by[c].initial > 0)
        worst[c] = std::max(worst[c], std::abs(by[c].airborne + by[c].ground + by[c].deposited +
                                               by[c].removed - by[c].initial) /
                                          by[c].initial);
  }
  const std::vector<MassBudget> by = sim.mass_budget_by_cover();
  const MassBudget all = sim.mass_budget();
  for (size_t c = 0; c < 3; ++c) {
    std::printf(
        "%s: initial %.2f kg, lifted %.4g kg (airborne %.4g, deposited %.4g, removed %.4g); "
        "worst imbalance %.1e\n",
        sim.covers().covers()[c].name.c_str(), by[c].initial, by[c].initial - by[c].ground,
        by[c].airborne, by[c].deposited, by[c].removed, worst[c]);
    EXPECT_GT(by[c].initial - by[c].ground, 0.0) << c;  // every cover lost some
    EXPECT_LT(worst[c], 1e-9) << c;
  }
  EXPECT_NEAR(all.initial, by[0].initial + by[1].initial + by[2].initial, 1e-9 * all.initial);
  EXPECT_LT(std::abs(all.airborne + all.ground + all.deposited + all.removed - all.initial),
            1e-9 * all.initial);
  std::printf("clusters in the air over the flight (every 0.5 s) from pavement %d, fine dust %d, sand %d\n",
              from[0], from[1], from[2]);
  EXPECT_GT(from[0], 0);
  EXPECT_GT(from[1], 0);
  const std::vector<double> airborne = sim.airborne_mass_by_cover();
  double sum = 0;
  for (const DustCluster& d : sim.dust()) sum += d.mass;
  EXPECT_NEAR(airborne[0] + airborne[1] + airborne[2], sum, 1e-9 * sum);
}

// A vertical descent from 10 m to the ground at (x, y) over the mixed zone
// in 6 s and 1 s on the ground; the mass it lifted, kg.
double lifted_by_descent(const Eigen::Vector2d& at) {
  const AircraftSpec a = testing::preset("UH-60M");
  Simulation sim(a, testing::kMassUh60, mixed_zone(), SimulationOptions{});
  const Trajectory path(
      {{0, {at.x(), at.y(), 10}}, {6, {at.x(), at.y(), 0}}, {7, {at.x(), at.y(), 0}}});
  for (int k = 1; k <= 7 * 60; ++k) {
    AircraftState s = path.state_at(k / 60.0);
    s.pitch = a.rotors[0].shaft_tilt_forward;
    sim.update(s, s.position.z(), 1.0 / 60);
  }
  const MassBudget b = sim.mass_budget();
  return b.initial - b.ground;
}

// On the pad's centre, and in the field 30 m beyond the pad's edge. The pad
// covers most of the ground that can lift (5 R = 41 m of the hub); what the
// pad landing lifts comes from the fine dust 35-41 m out.
TEST(GroundCoverMap, PadLandingLiftsAFifthOrLessOfTheFieldLandingThirtyMetresAway) {
  const double pad = lifted_by_descent({0, 0});
  const double field = lifted_by_descent({kPadRadius + 30.0, 0});
  std::printf(
      "lifted: pad landing %.3f kg, field landing 30 m beyond the pad %.3f kg, ratio %.1f\n", pad,
      field, field / pad);
  EXPECT_GT(pad, 0.0);
  EXPECT_GE(field, 5.0 * pad);
}

}  // namespace
}  // namespace brownout::physics
