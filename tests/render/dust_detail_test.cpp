// Sub-cluster detail (render/dust_detail.h): the tile the noise comes from,
// the per-cluster constants, and what it does to frames: structure inside
// the cloud, the mean transmittance kept, smooth from frame to frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "render/dust_detail.h"
#include "render/dust_pass.h"
#include "render/image_compare.h"
#include "render_test_support.h"

namespace brownout::render {
namespace {

using physics::Cluster;
using testing::shader_dir;
using testing::shared_context;

TEST(DustDetail, TheTileAveragesToZeroAtEveryMipLevelAndStaysWithinOne) {
  const DetailTile tile = bake_detail_tile();
  ASSERT_EQ(tile.size, kDetailTexels);
  ASSERT_EQ(tile.levels.size(), 7u);  // 64^3 down to 1
  double rms = 0;
  for (size_t l = 0; l < tile.levels.size(); ++l) {
    const std::vector<float>& v = tile.levels[l];
    double mean = 0, peak = 0, square = 0;
    for (size_t i = 0; i < v.size() / 4; ++i) {
      mean += v[4 * i];
      square += v[4 * i] * v[4 * i];
      peak = std::max(peak, double(std::abs(v[4 * i])));
    }
    mean /= double(v.size() / 4);
    EXPECT_LT(std::abs(mean), 1e-6) << "level " << l;
    EXPECT_LE(peak, 1.0) << "level " << l;
    if (l == 0) {
      EXPECT_EQ(peak, 1.0);
      rms = std::sqrt(square / double(v.size() / 4));
    }
  }
  // The contrast curve makes lumps, not a near-Gaussian haze: the rms is
  // half the peak (0.24 without it).
  EXPECT_GT(rms, 0.45);
  std::cout << "tile rms " << rms << "\n";
}

TEST(DustDetail, TheTilesGradientIsTheDerivativeOfItsValues) {
  // Central differences along each axis, in lumps (16 texels), against
  // the stored gradient: the shading reads the same field it modulates.
  const DetailTile tile = bake_detail_tile();
  const std::vector<float>& v = tile.levels[0];
  const int n = tile.size;
  auto at = [&](int x, int y, int z, int ch) {
    x = (x + n) % n;
    y = (y + n) % n;
    z = (z + n) % n;
    return double(v[4 * ((size_t(z) * size_t(n) + size_t(y)) * size_t(n) + size_t(x)) + size_t(ch)]);
  };
  double error2 = 0, gradient2 = 0;
  for (int z = 0; z < n; z += 3)
    for (int y = 0; y < n; y += 3)
      for (int x = 0; x < n; x += 3) {
        const int d[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (int a = 0; a < 3; ++a) {
          const double fd = 0.5 * kDetailLatticeTexels *
                            (at(x + d[a][0], y + d[a][1], z + d[a][2], 0) - at(x - d[a][0], y - d[a][1], z - d[a][2], 0));
          const double g = at(x, y, z, 1 + a);
          error2 += (fd - g) * (fd - g);
          gradient2 += g * g;
        }
      }
  // Texel differences of the finest octave, 4 texels a cell, err by 10%
  // on a wave of two cells (1 - sin(kh) / kh, kh = pi / 4) and more on the
  // quintic's sharper parts; a wrong scale (2x) or a wrong axis errs by
  // 50% or more.
  EXPECT_LT(std::sqrt(error2 / gradient2), 0.2);
}

TEST(DustDetail, ClustersCarriedTogetherShareTheirLumpsAndChurnWithAge) {
  Cluster a;
  a.position = {10, 20, 3};
  a.origin = {2, 3, 1};
  a.age = 4.0;
  Cluster b = a;
  b.id = 77;
  b.position = {12, 19, 4};  // elsewhere now, but released at the same place
  const DetailInstance da = detail_instance(a), db = detail_instance(b);
  EXPECT_EQ(da.first, db.first);
  EXPECT_EQ(da.second, db.second);
  EXPECT_FLOAT_EQ(da.first[3], a.detail_amplitude);
  const double lump = a.detail_scale;
  EXPECT_NEAR(da.second[3], double(kDetailLatticeTexels) / (kDetailTexels * lump), 1e-7);
  // A thirtieth of a second older: the coarse lumps drift by
  // (epsilon l)^(1/3) / 30 s, a small part of a lump, in tile units.
  Cluster older = a;
  older.age += 1.0 / 30.0;
  const DetailInstance d2 = detail_instance(older);
  const double moved = (d2.first.head<3>() - da.first.head<3>()).norm() / da.second[3];  // m
  EXPECT_NEAR(moved, std::cbrt(kDetailDissipation * lump) / 30.0, 1e-4);
  EXPECT_LT(moved, 0.05 * lump);
  // Released elsewhere: other lumps.
  Cluster c = a;
  c.origin += Eigen::Vector3d(0.7, -1.1, 0.3);
  EXPECT_NE(detail_instance(c).first, da.first);
  // No amplitude: nothing to draw.
  c.detail_amplitude = 0.0f;
  EXPECT_EQ(detail_instance(c).first[3], 0.0f);
}

TEST(DustDetail, TheCellsALumpNeedsHoldAllButTheTolerance) {
  // The share of the noise's rms the octaves too fine for the cells hold:
  // all of it with none, none once the finest octave has its four cells.
  EXPECT_DOUBLE_EQ(detail_lost_share(0.0), 1.0);
  double previous = 1.0;
  for (const double cells : {2.0, 4.0, 8.0, 16.0, 32.0}) {
    const double lost = detail_lost_share(cells);
    EXPECT_LE(lost, previous) << cells;
    previous = lost;
  }
  EXPECT_LT(detail_lost_share(8.0), 0.8);
  EXPECT_DOUBLE_EQ(detail_lost_share(kDetailCellsPerLattice * kDetailSecondScale * 4.0), 0.0);
  // Lumps that cannot move a pixel by the tolerance need no cells of their
  // own; the more they can, the more cells; the loss always within it.
  EXPECT_EQ(detail_cells_per_lump(3.0, 4.0), 0.0);
  previous = 0.0;
  for (const double visible : {5.0, 8.0, 20.0, 100.0, 1e4}) {
    const double cells = detail_cells_per_lump(visible, 4.0);
    EXPECT_GE(cells, previous) << visible;
    EXPECT_LE(visible * detail_lost_share(cells), 4.0 + 1e-9) << visible;
    // ... and the fewest: just under them an octave more is lost, past it.
    EXPECT_GT(visible * detail_lost_share(0.999 * cells), 4.0) << visible;
    previous = cells;
  }
}

// A dense cloud (visual range ~5 m: the clusters' extinction ~0.6 / m)
// over flat ground: 240 clusters of sigma 3 m in a box 30 x 30 x 8 m,
// carried by a shear so that their origins differ from their positions.
std::vector<Cluster> dense_cloud(double age, const Eigen::Vector3d& drift = Eigen::Vector3d::Zero()) {
  std::vector<Cluster> out;
  for (int i = 0; i < 240; ++i) {
    const Eigen::Vector3d p(-15.0 + 30.0 * std::fmod(0.618034 * i, 1.0), 10.0 + 30.0 * std::fmod(0.414214 * i, 1.0),
                            1.0 + 8.0 * std::fmod(0.732051 * i, 1.0));
    Cluster c = testing::cluster_with_depth(p + drift, 3.0, 0.5, Eigen::Vector3f(0.55f, 0.45f, 0.33f));
    c.id = uint64_t(i + 1);
    c.origin = p - Eigen::Vector3d(0.2 * p.z(), 0.1 * p.x(), 0.0);
    c.age = age;
    out.push_back(c);
  }
  return out;
}

// The measure of structure: the median 16 x 16 block deviation.
double median_block_deviation(const Image& im) { return testing::block_stats(im).median_deviation; }

struct DenseCloudView {
  TriangleMesh ground = testing::flat_ground(400, 0.0, Eigen::Vector3f(0.45f, 0.38f, 0.3f));
  FrameRenderer renderer{shared_context(), shader_dir(), 320, 180, &ground};
  // Inside the cloud, 3 m up, looking along it and a little down.
  Camera camera = testing::framed_camera({0, 14, 3}, {4, 40, 1}, 320, 180, 50.0);
};

TEST(DustDetail, InsideTheCloudBlocksGainStructureConvergingOnTheExactPass) {
  DenseCloudView v;
  const std::vector<Cluster> cloud = dense_cloud(5.0);
  RenderSettings s;
  s.detail = DustDetail::kOff;
  s.exact_dust = true;
  const double smooth = median_block_deviation(v.renderer.render(v.camera, s, cloud));
  s.detail = DustDetail::kLit;
  const double exact = median_block_deviation(v.renderer.render(v.camera, s, cloud));
  s.exact_dust = false;
  const double by_default = median_block_deviation(v.renderer.render(v.camera, s, cloud));
  std::cout << "median 16-pixel block deviation: smooth " << smooth << ", exact pass " << exact << ", fast pass "
            << by_default << " (" << v.renderer.last_dust_stats().detail_increments << " clusters' lumps finer)\n";
  // The look: the lumps in the reference (every cluster at every pixel),
  // and in the default pass.
  EXPECT_GE(exact, 4.0);
  EXPECT_LT(smooth, 1.0);
  EXPECT_GE(by_default, 4.0);
  // The fast pass's two numerical parameters (RenderSettings). The
  // tolerance on the lumps, in levels, at every cell size down to a pixel:
  // the structure grows toward the exact pass's as it falls, never past it
  // (within 2%), and at 0 is the exact pass's within 3%.
  const double default_tolerance = s.detail_tolerance_levels;
  const int default_finest = s.detail_finest_level;
  s.detail_finest_level = 0;
  std::vector<double> by_tolerance;
  const std::vector<double> tolerances = {1e9, 16.0, 4.0, 1.0, 0.0};
  for (const double t : tolerances) {
    s.detail_tolerance_levels = t;
    by_tolerance.push_back(median_block_deviation(v.renderer.render(v.camera, s, cloud)));
    std::cout << "  tolerance " << t << " levels, lumps down to a pixel: " << by_tolerance.back() << "\n";
    EXPECT_LE(by_tolerance.back(), 1.02 * exact) << t;
    if (by_tolerance.size() > 1) EXPECT_GT(by_tolerance.back(), 0.98 * by_tolerance[by_tolerance.size() - 2]) << t;
  }
  EXPECT_NEAR(by_tolerance.back(), exact, 0.03 * exact);
  EXPECT_LT(by_tolerance.front(), 0.5 * exact);  // the cluster's own cells alone lose most of the lumps
  // The default tolerance and finest cells: refining either changes the
  // structure by less than 10%.
  s.detail_tolerance_levels = default_tolerance;
  const double fine_cells = median_block_deviation(v.renderer.render(v.camera, s, cloud));
  s.detail_finest_level = default_finest;
  s.detail_tolerance_levels = 0.0;
  const double no_tolerance = median_block_deviation(v.renderer.render(v.camera, s, cloud));
  std::cout << "  the default with lumps down to a pixel: " << fine_cells << "; with no tolerance: " << no_tolerance
            << "\n";
  EXPECT_NEAR(by_default, fine_cells, 0.10 * fine_cells);
  EXPECT_NEAR(by_default, no_tolerance, 0.10 * no_tolerance);
}

// How much more a frame's colour changes across the rows where every
// coarse level's cells meet (GL rows 16k - 1 and 16k, counted from the
// bottom) than across rows where none do (2k and 2k + 1), in 8-bit levels
// per pixel and channel: 0 where the frame shows no grid, more where rows
// of cells show as bands. Only over the image rows from `first_row` down.
double row_seam_excess(const Image& im, int first_row) {
  // Mean |colour(y) - colour(y - 1)| per channel, y a GL row; Image rows
  // run from the top, so GL row y is image row height - 1 - y.
  auto step = [&](int y) {
    const int upper = im.height - 1 - y, lower = upper + 1;
    double sum = 0;
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(double(im.pixel(x, upper)[c]) - im.pixel(x, lower)[c]);
    return sum / (3.0 * im.width);
  };
  double seams = 0, inside = 0;
  int n_seams = 0, n_inside = 0;
  for (int y = 1; y < im.height; ++y) {
    if (im.height - 1 - y < first_row) continue;
    if (y % 16 == 0) {
      seams += step(y);
      ++n_seams;
    } else if (y % 2 == 1) {
      inside += step(y);
      ++n_inside;
    }
  }
  return seams / n_seams - inside / n_inside;
}

TEST(DustDetail, TheFastPassShowsNoRowsOfCellsBelowTheHorizon) {
  // Ground seen at a grazing angle: the cells of a row see the ground over
  // a range of distances that only abuts the next row's, so the upsampling
  // cannot take that row's sums; were the lumps' factors taken with them,
  // each row of cells would show its own lumps, cut off at its edges.
  DenseCloudView v;
  const std::vector<Cluster> cloud = dense_cloud(5.0);
  RenderSettings s;
  // The dithering's pattern repeats every few rows: it would be measured
  // with the seams.
  s.dither = false;
  // The camera looks 4.4 degrees down (50 degrees over 180 rows): the
  // horizon is at row 74 and the ground's far edge, 200 m out, at 77.
  const int ground = 84;
  s.exact_dust = true;
  const double exact = row_seam_excess(v.renderer.render(v.camera, s, cloud), ground);
  s.exact_dust = false;
  const double fast = row_seam_excess(v.renderer.render(v.camera, s, cloud), ground);
  s.detail = DustDetail::kOff;
  const double smooth = row_seam_excess(v.renderer.render(v.camera, s, cloud), ground);
  std::cout << "steps across cell rows less those within them, levels: exact " << exact << ", fast " << fast
            << ", fast without detail " << smooth << "\n";
  // Measured: 0.06 exact, 0.00 smooth, 0.04 fast (with the colour's
  // weights and the lumps' increments); 0.91 fast when the factors went
  // with the sums, the bands there to be seen. A third of a level is
  // below the output's own step.
  EXPECT_LT(exact, 0.33);
  EXPECT_LT(fast, 0.33);
  EXPECT_LT(smooth, 0.33);
}

TEST(DustDetail, KeepsTheFramesMeanTransmittance) {
  // Unlit with the detail forced on (kAll), grey dust (0.5) over a white
  // background and no terrain: a pixel is 0.5 + 0.5 T (unlit frames are
  // written linear). From outside the cloud, 25 m off its near side:
  // through its edges and its thin parts T spans 0 to 1. The fast pass
  // draws the lumps of the clusters that can show them at finer cells
  // (dust.frag: the increments), and those keep the mean too.
  DenseCloudView v;
  v.camera = testing::framed_camera({0, -15, 4}, {0, 25, 4}, 320, 180, 60.0);
  FrameRenderer sky(shared_context(), shader_dir(), 320, 180, nullptr);
  std::vector<Cluster> cloud = dense_cloud(5.0);
  for (Cluster& c : cloud) c.color = Eigen::Vector3f::Constant(0.5f);
  RenderSettings s = testing::unlit_settings();
  s.background = Eigen::Vector3f::Ones();
  s.detail_finest_level = 0;  // the clusters here lie at 1/2: increments at full resolution
  for (const bool exact : {true, false}) {
    s.exact_dust = exact;
    double mean[2] = {0, 0};
    for (int on = 0; on < 2; ++on) {
      s.detail = on ? DustDetail::kAll : DustDetail::kOff;
      const Image im = sky.render(v.camera, s, cloud);
      for (size_t i = 0; i < im.rgba.size(); i += 4) mean[on] += 2.0 * im.rgba[i] / 255.0 - 1.0;
      mean[on] /= double(im.rgba.size() / 4);
      if (!exact && on) EXPECT_GT(sky.last_dust_stats().detail_increments, 20u);
    }
    std::cout << (exact ? "exact" : "fast") << ": mean T " << mean[0] << " smooth, " << mean[1] << " with detail\n";
    EXPECT_GT(mean[0], 0.05);  // the frame sees through the cloud somewhere
    EXPECT_LE(std::abs(mean[1] - mean[0]), 0.02 * mean[0]);
  }
  // Lit frames are what the detail is drawn in; unlit ones by default never.
  s.detail = DustDetail::kLit;
  s.exact_dust = true;
  const Image by_default = sky.render(v.camera, s, cloud);
  s.detail = DustDetail::kOff;
  EXPECT_TRUE(by_default.rgba == sky.render(v.camera, s, cloud).rgba);
}

TEST(DustDetail, ConsecutiveFramesChangeSmoothly) {
  // The dust carried at 6 m/s and ageing, the camera still. The lumps
  // 2 m from the eye move 0.2 m, a tenth of a radian, from one frame to
  // the next at 30 fps: their edges move, and the exact pass's pixels
  // change by tens of levels. What the fast pass must not do is jump on
  // its own (a cluster changing cells, a lump's window switching): its
  // changes must be no larger than the exact pass's, and shrink with the
  // time step as motion does (a jump would stay).
  DenseCloudView v;
  auto worst_change = [&](const RenderSettings& s, double fps) {
    int worst = 0;
    Image previous;
    for (int k = 0; k < 4; ++k) {
      const double t = 5.0 + k / fps;
      const Image im = v.renderer.render(v.camera, s, dense_cloud(t, Eigen::Vector3d(6.0, 1.0, 0.5) * (t - 5.0)));
      if (k > 0) worst = std::max(worst, compare_images(previous, im, CompareTolerance{}).max_difference);
      previous = im;
    }
    return worst;
  };
  RenderSettings s;
  s.detail = DustDetail::kOff;
  const int smooth = worst_change(s, 30.0);
  s.detail = DustDetail::kLit;
  const int fast = worst_change(s, 30.0), fast_240 = worst_change(s, 240.0);
  s.exact_dust = true;
  const int exact = worst_change(s, 30.0);
  std::cout << "largest change of a pixel from frame to frame at 30 fps: " << smooth << " smooth, " << fast
            << " with detail (" << fast_240 << " at 240 fps), " << exact << " through the exact pass\n";
  EXPECT_LE(fast, exact + 2);
  EXPECT_LE(fast_240, fast / 3);
  EXPECT_GT(fast, smooth);  // the lumps move: the detail is drawn
}


}  // namespace
}  // namespace brownout::render

