// The tree code against the direct Biot-Savart sum: near the tip-vortex
// cores, where the dust is, and far away; its error falling as theta
// tightens; the same bits for any thread count; the images' cancellation on
// the ground.
#include "physics/vortex_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tests/physics/wake_test_support.h"

namespace brownout::physics {
namespace {

// A wake after `seconds` of hover with the hub `hub_over_R` radii up.
FreeWake hover_wake(const std::string& preset, double mass, double hub_over_R, double seconds) {
  const AircraftSpec a = testing::preset(preset);
  FreeWake wake(a, mass, Atmosphere{}, WakeOptions{}, Wind{}, nullptr);
  const AircraftState s = testing::hover_state(a, hub_over_R);
  wake.reset(s, s.position.z(), 0.0);
  while (wake.time() < seconds) wake.step(s, s.position.z());
  return wake;
}

struct PointSets {
  PointSet near_cores;  // within 1 m of a tip vortex, outside its core
  PointSet dust;        // 0.5-3.5 R out, 0.3-12 m up
  PointSet far;         // 4-10 R out, up to 5 R up
};

void push(PointSet& p, const Eigen::Vector3d& x) {
  p.x.push_back(float(x.x()));
  p.y.push_back(float(x.y()));
  p.z.push_back(float(x.z()));
}

PointSets sample_points(const SegmentSet& s, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  PointSets out;
  // Near the cores: a point along a segment, then out from it at right
  // angles by between one core radius and 1 m.
  while (out.near_cores.size() < 600) {
    const size_t i = size_t(u01(rng) * double(s.size())) % s.size();
    const Eigen::Vector3d a(s.ax[i], s.ay[i], s.az[i]), b(s.bx[i], s.by[i], s.bz[i]);
    const Eigen::Vector3d l = b - a;
    if (l.norm() < 1e-3 || l.norm() > radius) continue;  // not the root vortex
    const double rc = std::sqrt(std::sqrt(double(s.core[i]))) / l.norm();
    if (rc >= 1.0) continue;
    Eigen::Vector3d n = l.unitOrthogonal();
    n = Eigen::AngleAxisd(2.0 * M_PI * u01(rng), l.normalized()) * n;
    const double h = rc + (1.0 - rc) * u01(rng);
    const Eigen::Vector3d p = a + u01(rng) * l + h * n;
    if (p.z() <= 0.0) continue;
    push(out.near_cores, p);
  }
  for (int i = 0; i < 600; ++i) {
    const double r = (0.5 + 3.0 * u01(rng)) * radius, az = 2.0 * M_PI * u01(rng);
    push(out.dust, {r * std::cos(az), r * std::sin(az), 0.3 + 11.7 * u01(rng)});
  }
  for (int i = 0; i < 300; ++i) {
    const double r = (4.0 + 6.0 * u01(rng)) * radius, az = 2.0 * M_PI * u01(rng);
    push(out.far, {r * std::cos(az), r * std::sin(az), 5.0 * radius * u01(rng)});
  }
  return out;
}

// Where the dust is: the points near the cores and in the lifting region.
PointSet where_the_dust_is(const PointSets& p) {
  PointSet dust = p.near_cores;
  for (size_t k = 0; k < p.dust.size(); ++k) push(dust, {p.dust.x[k], p.dust.y[k], p.dust.z[k]});
  return dust;
}

PointSet zeros(size_t n) {
  PointSet u;
  u.resize(n);
  return u;
}

struct Error {
  double rms = 0;      // RMS error / RMS speed
  double worst = 0;    // largest error / that point's speed
  double largest = 0;  // largest error, m/s
};

Error compare(const PointSet& tree, const PointSet& direct) {
  double e2 = 0, u2 = 0;
  Error out;
  for (size_t k = 0; k < direct.size(); ++k) {
    const Eigen::Vector3d d(direct.x[k], direct.y[k], direct.z[k]);
    const Eigen::Vector3d t(tree.x[k], tree.y[k], tree.z[k]);
    e2 += (t - d).squaredNorm();
    u2 += d.squaredNorm();
    out.worst = std::max(out.worst, (t - d).norm() / d.norm());
    out.largest = std::max(out.largest, (t - d).norm());
  }
  out.rms = std::sqrt(e2 / u2);
  return out;
}

// Tree against direct for one point set at one theta.
Error tree_error(const SegmentSet& s, const PointSet& points, const VortexTreeOptions& o,
                 VortexTreeCounts* counts = nullptr) {
  PointSet direct = zeros(points.size()), tree = zeros(points.size());
  add_induced_velocity(s, true, points, 0, points.size(), direct);
  VortexTree t;
  t.build(s, o);
  const VortexTreeCounts c = t.add_velocity(points, tree, 2);
  if (counts) *counts = c;
  return compare(tree, direct);
}

Error tree_error(const SegmentSet& s, const PointSet& points, double theta, VortexTreeCounts* counts = nullptr,
                 size_t points_per_box = VortexTreeOptions{}.points_per_box) {
  VortexTreeOptions o;
  o.theta = theta;
  o.points_per_box = points_per_box;
  return tree_error(s, points, o, counts);
}

struct Case {
  const char* preset;
  double mass, hub_over_R, seconds;
};

// Two aircraft (one rotor, and two rotors that overlap), in and out of
// ground effect.
const Case kCases[] = {{"UH-60M", testing::kMassUh60, 1.0, 2.0},
                       {"UH-60M", testing::kMassUh60, 2.0, 2.0},
                       {"CH-47F", 50000 * testing::kLbToKg, 1.0, 1.5}};

TEST(VortexTree, MatchesTheDirectSumNearTheCoresAndFarAtTheDefaultTheta) {
  const double theta = VortexTreeOptions{}.theta;
  for (const Case& c : kCases) {
    const FreeWake wake = hover_wake(c.preset, c.mass, c.hub_over_R, c.seconds);
    const SegmentSet& s = wake.segments();
    const PointSets p = sample_points(s, wake.aircraft().rotors[0].radius, 7);
    const PointSet* sets[3] = {&p.near_cores, &p.dust, &p.far};
    const char* names[3] = {"near cores", "dust region", "far"};
    // The rotor's velocity scale, momentum theory's hover inflow v_h.
    const double v_h = momentum_inflow(wake.aircraft().rotors[0], wake.thrust(0), Atmosphere{});
    for (int k = 0; k < 3; ++k) {
      VortexTreeCounts n;
      const Error e = tree_error(s, *sets[k], theta, &n);
      // Each point walking the tree alone: expansions as close as theta allows.
      const Error alone = tree_error(s, *sets[k], theta, nullptr, 1);
      const double direct_pairs = double(sets[k]->size()) * double(s.size());
      std::printf("%s at %.1f R, %zu segments, %s: RMS %.3f%%, worst %.2f%% (alone: %.3f%%, %.2f%%, largest %.1e v_h); "
                  "direct pairs %.0f%%, far terms %.1f/point\n",
                  c.preset, c.hub_over_R, s.size(), names[k], 100 * e.rms, 100 * e.worst, 100 * alone.rms,
                  100 * alone.worst, alone.largest / v_h, 100.0 * double(n.near_pairs) / direct_pairs,
                  double(n.far_terms) / double(sets[k]->size()));
      EXPECT_LT(e.rms, 0.01) << c.preset << " " << names[k];
      EXPECT_LT(e.worst, 0.05) << c.preset << " " << names[k];
      if (k < 2) {
        // Where the dust is, the same holds point by point.
        EXPECT_LT(alone.rms, 0.01) << c.preset << " " << names[k];
        EXPECT_LT(alone.worst, 0.05) << c.preset << " " << names[k];
      } else {
        // Far away the wake's field nearly cancels (hundredths of v_h): an
        // error relative to it says little; held to 0.1% of v_h.
        EXPECT_LT(alone.largest, 1e-3 * v_h) << c.preset << " " << names[k];
      }
    }
  }
}

// The tree's only error is its expansions: it falls as theta tightens, and
// with theta = 0 (every node opened) the tree is the direct sum. Each point
// walks the tree on its own here (boxes of one), so expansions are used as
// close to it as theta allows: the hardest case, which the default boxes
// (sharing a walk, so opening nodes for the nearest point) only improve on.
TEST(VortexTree, ErrorFallsAsThetaTightens) {
  const Case& c = kCases[0];
  const FreeWake wake = hover_wake(c.preset, c.mass, c.hub_over_R, c.seconds);
  const SegmentSet& s = wake.segments();
  const PointSets p = sample_points(s, wake.aircraft().rotors[0].radius, 11);
  const PointSet dust = where_the_dust_is(p);
  double previous[2] = {INFINITY, INFINITY}, first_far = 0;
  std::printf("theta  near cores and dust: RMS, worst   far (4-10 R): RMS, worst   far terms/point\n");
  for (double theta : {0.8, 0.6, 0.45, 0.35, 0.3, 0.25, 0.18}) {
    VortexTreeCounts n;
    const Error e = tree_error(s, dust, theta, &n, 1);
    const Error f = tree_error(s, p.far, theta, nullptr, 1);
    std::printf("%.2f   %.4f%%, %.3f%%                %.4f%%, %.3f%%          %.1f\n", theta, 100 * e.rms, 100 * e.worst,
                100 * f.rms, 100 * f.worst, double(n.far_terms) / double(dust.size()));
    EXPECT_LT(e.rms, previous[0]) << theta;
    // Far away loose thetas all take the whole wake as one expansion.
    EXPECT_LE(f.rms, previous[1]) << theta;
    if (theta == 0.8) first_far = f.rms;
    previous[0] = e.rms;
    previous[1] = f.rms;
  }
  EXPECT_LT(previous[0], 2e-5);
  EXPECT_LT(previous[1], 0.1 * first_far);
  VortexTreeCounts n;
  const Error exact = tree_error(s, dust, 0.0, &n, 1);
  EXPECT_EQ(n.far_terms, 0u);
  EXPECT_LT(exact.rms, 1e-6);
}

TEST(VortexTree, SameBitsForAnyThreadCountAndNoNormalFlowOnTheGround) {
  const Case& c = kCases[0];
  const FreeWake wake = hover_wake(c.preset, c.mass, c.hub_over_R, c.seconds);
  const SegmentSet& s = wake.segments();
  PointSets p = sample_points(s, wake.aircraft().rotors[0].radius, 3);
  PointSet& points = p.dust;
  for (size_t k = 0; k < 200; ++k) points.z[k] = 0.0f;  // on the ground
  VortexTree t;
  t.build(s, VortexTreeOptions{});
  PointSet one = zeros(points.size()), two = zeros(points.size());
  t.add_velocity(points, one, 1);
  t.add_velocity(points, two, 2);
  EXPECT_EQ(one.x, two.x);
  EXPECT_EQ(one.y, two.y);
  EXPECT_EQ(one.z, two.z);
  double tangential = 0;
  for (size_t k = 0; k < 200; ++k) {
    EXPECT_EQ(one.z[k], 0.0f) << k;
    tangential = std::max(tangential, std::hypot(double(one.x[k]), double(one.y[k])));
  }
  EXPECT_GT(tangential, 1.0);  // the outwash is there, only its normal part is not
}

// The other knobs. The core clearance: far expansions are of the singular
// law, so they must stay clear of the cores; beyond five core radii the
// Vatistas factor is within 0.1% of 1, and widening the clearance further
// changes nothing that matters. Leaf and box sizes set the cost only.
TEST(VortexTree, CoreClearanceIsConvergedAndLeafAndBoxSizesSetOnlyTheCost) {
  const Case& c = kCases[0];
  const FreeWake wake = hover_wake(c.preset, c.mass, c.hub_over_R, c.seconds);
  const SegmentSet& s = wake.segments();
  const PointSet dust = where_the_dust_is(sample_points(s, wake.aircraft().rotors[0].radius, 5));
  std::printf("core clearance  RMS, worst (each point alone)\n");
  double rms[3];
  const double clearances[3] = {2.5, 5.0, 10.0};
  for (int k = 0; k < 3; ++k) {
    VortexTreeOptions o;
    o.core_clearance = clearances[k];
    o.points_per_box = 1;
    const Error e = tree_error(s, dust, o);
    rms[k] = e.rms;
    std::printf("%.1f             %.4f%%, %.3f%%\n", clearances[k], 100 * e.rms, 100 * e.worst);
    EXPECT_LT(e.rms, 0.01);
    EXPECT_LT(e.worst, 0.05);
  }
  // Doubling the default clearance changes the RMS error by < 0.01%. At
  // this wake's cores (0.26-0.3 m) theta alone keeps expansions far enough:
  // the clearance does not bind here.
  EXPECT_LT(std::abs(rms[2] - rms[1]), 1e-4);
  // Where it binds: a short segment with a grown core (0.5 m long, r_c =
  // 2 m) seen from 5 m, which theta alone would take as far. The singular
  // expansion there misses the Vatistas factor 1/sqrt(1 + (r_c/h)^4), 1.3%.
  SegmentSet fat;
  fat.add({0, 0, 20}, {0.5, 0, 20}, 50.0, 2.0);
  PointSet beside;
  push(beside, {0.25, 5.0, 20.0});
  VortexTreeOptions none;
  none.core_clearance = 0.0;
  const Error without = tree_error(fat, beside, none);
  const Error with = tree_error(fat, beside, VortexTreeOptions{});
  std::printf("a 2 m core seen from 5 m: error %.2f%% without the clearance, %.4f%% with it\n", 100 * without.rms,
              100 * with.rms);
  EXPECT_GT(without.rms, 0.01);
  EXPECT_LT(with.rms, 1e-4);
  std::printf("leaf  box  RMS, worst\n");
  for (size_t leaf : {4, 8, 16, 32})
    for (size_t box : {16, 64, 256}) {
      VortexTreeOptions o;
      o.leaf_size = leaf;
      o.points_per_box = box;
      const Error e = tree_error(s, dust, o);
      std::printf("%-4zu  %-3zu  %.4f%%, %.3f%%\n", leaf, box, 100 * e.rms, 100 * e.worst);
      EXPECT_LT(e.rms, 0.01) << leaf << " " << box;
      EXPECT_LT(e.worst, 0.05) << leaf << " " << box;
    }
}

// Inputs that stress the build and the boxes: one segment; many segments
// with the same midpoint (the median split's ties); points all in one place
// and points on segment ends. The tree still gives the direct sum.
TEST(VortexTree, DegenerateInputsGiveTheDirectSum) {
  auto check = [](const SegmentSet& s, const PointSet& points, const char* what) {
    PointSet direct = zeros(points.size()), tree = zeros(points.size());
    add_induced_velocity(s, true, points, 0, points.size(), direct);
    VortexTree t;
    t.build(s, VortexTreeOptions{});
    t.add_velocity(points, tree, 2);
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d d(direct.x[k], direct.y[k], direct.z[k]), e(tree.x[k], tree.y[k], tree.z[k]);
      ASSERT_TRUE(e.allFinite()) << what << " point " << k;
      EXPECT_LE((e - d).norm(), 1e-3 * d.norm() + 1e-6) << what << " point " << k;
    }
  };
  SegmentSet one;
  one.add({0, 0, 2}, {1, 0, 2}, 10.0, 0.1);
  PointSet on_ends;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(1, 0, 2), Eigen::Vector3d(0.5, 0, 2),
                                   Eigen::Vector3d(0.5, 3, 0), Eigen::Vector3d(50, 50, 50)})
    push(on_ends, p);
  check(one, on_ends, "one segment");
  SegmentSet crossing;  // 200 segments through one midpoint, in every direction
  for (int i = 0; i < 200; ++i) {
    const double a = 0.1 * i, b = 0.37 * i;
    const Eigen::Vector3d dir(std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b));
    crossing.add(Eigen::Vector3d(0, 0, 5) - dir, Eigen::Vector3d(0, 0, 5) + dir, 1.0 + 0.01 * i, 0.05);
  }
  PointSet same_place, around;
  for (int i = 0; i < 300; ++i) push(same_place, {3, 4, 1});
  for (int i = 0; i < 300; ++i) push(around, {20 * std::cos(0.1 * i), 20 * std::sin(0.1 * i), 0.05 * i});
  check(crossing, same_place, "points in one place");
  check(crossing, around, "around a knot of segments");
  check(crossing, on_ends, "points on ends");
}

}  // namespace
}  // namespace brownout::physics
