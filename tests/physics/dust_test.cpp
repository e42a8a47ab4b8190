// Dust: settling, thresholds, diffusion, mass conservation over a landing,
// the air at the dust against the direct sum, and the brownout itself.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "physics/cluster_transport.h"
#include "physics/dust_model.h"
#include "physics/dust_state.h"
#include "physics/ground_cover.h"
#include "physics/simulation.h"
#include "physics/trajectory.h"
#include "wake_test_support.h"

namespace brownout::physics {
namespace {

const Atmosphere kAir;

// Falls from rest in still air for `seconds` at steps of dt; speed reached.
double settle(double d, double dt, double seconds, double* time_to_99 = nullptr) {
  DustCluster c;
  c.diameter = d;
  const double vt = terminal_speed(d, 2650, kAir);
  const double tau = response_time(d, 2650, vt, kAir);
  double t = 0;
  bool reached = false;
  while (t < seconds - 1e-12) {
    advance_cluster(c, Eigen::Vector3d::Zero(), vt, tau, dt);
    t += dt;
    if (!reached && -c.velocity.z() >= 0.99 * vt) {
      reached = true;
      if (time_to_99) *time_to_99 = t;
    }
  }
  return -c.velocity.z();
}

TEST(Settling, TerminalSpeedsMatchStokesAndSchillerNaumann) {
  // docs/sources.md: 10 um quartz 7.98e-3 m/s (Stokes), 100 um 0.577 m/s (S-N).
  EXPECT_NEAR(settle(10e-6, 1.0 / 60, 1.0) / 7.98e-3, 1.0, 0.02);
  EXPECT_NEAR(settle(100e-6, 1.0 / 60, 2.0) / 0.577, 1.0, 0.02);
}

TEST(Settling, ReachedWithinFiveResponseTimesAndIndependentOfTheStep) {
  for (double d : {10e-6, 50e-6, 100e-6}) {
    const double vt = terminal_speed(d, 2650, kAir);
    const double tau = response_time(d, 2650, vt, kAir);
    double t99 = 1e9;
    settle(d, tau / 20, 10 * tau, &t99);
    EXPECT_LE(t99, 5 * tau) << d;
    // dt from 1/240 s to 1/15 s: the same terminal speed and position.
    DustCluster a, b;
    a.diameter = b.diameter = d;
    for (int i = 0; i < 240; ++i) advance_cluster(a, {1, 0, 0}, vt, tau, 1.0 / 240);
    for (int i = 0; i < 15; ++i) advance_cluster(b, {1, 0, 0}, vt, tau, 1.0 / 15);
    EXPECT_NEAR((a.velocity - b.velocity).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a.position - b.position).norm(), 0.0, 1e-9);
  }
}

// Eq. 1 by hand: bisection on C_D(Re) rho_a U^2 = mu rho_p g D.
double eq1_by_hand(double d, double rho_p, double mu) {
  double lo = 1e-6, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double u = 0.5 * (lo + hi), re = u * d / kAir.kinematic_viscosity();
    const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
    (cd * kAir.density * u * u > mu * rho_p * kGravity * d ? hi : lo) = u;
  }
  return 0.5 * (lo + hi);
}

TEST(Entrainment, Equation1ThresholdsMatchHandCalculation) {
  // docs/sources.md with mu = 1: 0.006 m/s at 10 um, 0.137 at 50, 0.452 at 100, 1.19 at 200.
  const double ref[4][2] = {{10e-6, 0.006}, {50e-6, 0.137}, {100e-6, 0.452}, {200e-6, 1.19}};
  for (const auto& r : ref) {
    GroundCover c;
    c.diameter = r[0];
    c.friction = 1.0;
    EXPECT_NEAR(equation1_threshold_speed(c, kAir) / r[1], 1.0, 0.03) << r[0];
  }
  for (const char* name : {"desert_sand", "fine_dust", "disturbed_soil", "desert_pavement", "snow"}) {
    GroundCover c;
    ASSERT_TRUE(ground_cover_preset(name, &c));
    EXPECT_NEAR(equation1_threshold_speed(c, kAir) / eq1_by_hand(c.diameter, c.particle_density, c.friction),
                1.0, 1e-6)
        << name;
  }
}

TEST(Entrainment, ShaoLuMinimumNear107Micrometres) {
  double best_d = 0, best_u = 1e9;
  for (double d = 50e-6; d <= 200e-6; d += 0.01e-6) {
    const double u = shao_lu_threshold_friction_velocity(d, 2650, kAir);
    if (u < best_u) {
      best_u = u;
      best_d = d;
    }
  }
  EXPECT_NEAR(best_d * 1e6, 107.0, 1.0);
  EXPECT_NEAR(best_u, 0.237, 0.001);
  EXPECT_NEAR(shao_lu_threshold_friction_velocity(10e-6, 2650, kAir), 0.551, 0.002);
}

TEST(Entrainment, FluxIsZeroBelowAndGrowsAboveThreshold) {
  GroundCover c;
  ASSERT_TRUE(ground_cover_preset("desert_sand", &c));
  const double ut = threshold_friction_velocity(c, kAir);
  EXPECT_EQ(vertical_dust_flux(c, kAir, 0.99 * ut), 0.0);
  const double f1 = vertical_dust_flux(c, kAir, 1.2 * ut), f2 = vertical_dust_flux(c, kAir, 2 * ut);
  EXPECT_GT(f1, 0.0);
  EXPECT_GT(f2, f1);
}

TEST(Transport, SpreadGrowsAsTwoKt) {
  DustCluster c;
  c.sigma = 1.5;
  const double k = 0.7;
  for (int i = 0; i < 600; ++i) diffuse_cluster(c, k, 1.0 / 60);
  EXPECT_NEAR(c.sigma * c.sigma, 1.5 * 1.5 + 2 * k * 10.0, 1e-9);
}

AircraftState approach_state(double t) {
  // 30 s: from 40 m up, 150 m south, to the wheels on the pad at 24 s.
  static const Trajectory path({{0, {0, -150, 40}}, {12, {0, -40, 15}}, {24, {0, 0, 0.0}}, {30, {0, 0, 0.0}}});
  return path.state_at(t);
}

TEST(Dust, MassIsConservedOverALandingAndNothingGoesBelowGround) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  SimulationOptions o;
  o.cluster_budget = 3000;   // small: the budget's recycling runs too
  o.recycle_radius = 4.0;    // and the distance recycling
  Simulation sim(a, 22000 * testing::kLbToKg, cover, o);
  double worst = 0, lowest_cluster = 1e9, lowest_marker = 1e9;
  for (int k = 1; k <= 30 * 60; ++k) {
    const AircraftState s = approach_state(k / 60.0);
    sim.update(s, s.position.z(), 1.0 / 60);
    const MassBudget b = sim.mass_budget();
    if (b.initial > 0)
      worst = std::max(worst, std::abs(b.airborne + b.ground + b.deposited + b.removed - b.initial) / b.initial);
    for (const DustCluster& d : sim.dust()) lowest_cluster = std::min(lowest_cluster, d.position.z());
    for (const auto& f : sim.state().wake.rotors[0].markers)
      for (const auto& m : f) lowest_marker = std::min(lowest_marker, m.z());
  }
  const MassBudget b = sim.mass_budget();
  std::printf("landing: initial %.1f kg, airborne %.2f, deposited %.2f, removed %.2f; worst imbalance %.1e\n",
              b.initial, b.airborne, b.deposited, b.removed, worst);
  EXPECT_GT(b.airborne + b.deposited + b.removed, 1.0);  // dust was lifted
  EXPECT_GT(b.removed, 0.0);                             // and recycled
  EXPECT_LT(worst, 1e-9);
  EXPECT_GE(lowest_cluster, 0.0);
  EXPECT_GE(lowest_marker, 0.0);
}

TEST(Dust, EveryClusterKeepsItsIdAndOriginForLife) {
  // The ids the renderer's hosts track clusters by (DustCluster::id): one
  // per cluster, never reused while clusters are evicted at the budget and
  // recycled by distance, each cluster keeping its id, its origin and its
  // age's count of steps.
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  SimulationOptions o;
  o.cluster_budget = 1500;
  o.recycle_radius = 4.0;
  Simulation sim(a, 22000 * testing::kLbToKg, cover, o);
  struct Seen {
    Eigen::Vector3d origin;
    double age;
  };
  std::map<std::uint64_t, Seen> alive;
  std::uint64_t highest = 0;
  size_t born = 0, kept = 0;
  const double dt = 1.0 / 60;
  for (int k = 1; k <= 20 * 60; ++k) {
    const AircraftState s = approach_state(k * dt);
    sim.update(s, s.position.z(), dt);
    std::map<std::uint64_t, Seen> now;
    std::uint64_t newest = highest;
    for (const DustCluster& d : sim.dust()) {
      ASSERT_GT(d.id, 0u);
      ASSERT_LT(d.id, sim.state().dust.next_id);
      ASSERT_TRUE(now.emplace(d.id, Seen{d.origin, d.age}).second) << "id " << d.id << " twice";
      if (auto it = alive.find(d.id); it != alive.end()) {
        EXPECT_EQ(d.origin, it->second.origin);
        EXPECT_EQ(d.age, it->second.age + dt);
        ++kept;
      } else {
        // New this step: past every id seen before, released this step
        // from where its origin says (carried one step since).
        EXPECT_GT(d.id, highest);
        EXPECT_EQ(d.age, dt);
        EXPECT_LT((d.position - d.origin).norm(), d.velocity.norm() * dt + 1.0);
        newest = std::max(newest, d.id);
        ++born;
      }
    }
    highest = newest;
    alive = std::move(now);
  }
  std::printf("ids: %zu clusters born, %zu cluster-steps kept their id\n", born, kept);
  EXPECT_GT(born, size_t(o.cluster_budget));  // the budget evicted some: ids were not reused
}

TEST(Dust, AirAtTheDustMatchesTheDirectSum) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  Simulation sim(a, 22000 * testing::kLbToKg, cover, SimulationOptions{});
  const AircraftState s = testing::hover_state(a, 1.0);
  for (int k = 0; k < 4 * 60; ++k) sim.update(s, s.position.z(), 1.0 / 60);
  // Where the clusters are after 4 s of hover, and the points where
  // entrainment reads the flow: 0.5-3.5 R out at the displacement height.
  std::vector<Eigen::Vector3d> points;
  for (const DustCluster& d : sim.dust()) points.push_back(d.position);
  const size_t clusters = points.size();
  ASSERT_GT(clusters, 1000u);
  for (int i = 0; i < 300; ++i) {
    const double r = (0.5 + 3.0 * std::fmod(i * 0.618034, 1.0)) * 8.18, az = i * 2.399963;
    points.emplace_back(r * std::cos(az), r * std::sin(az), cover.displacement_height);
  }
  std::vector<Eigen::Vector3d> tree(points.size()), direct(points.size()), total(points.size());
  const WakeModel& wake = sim.model().wake;
  const WakeState& state = sim.state().wake;
  wake_induced_velocity(wake, state, points, tree, false);
  wake_induced_velocity(wake, state, points, direct, true);
  // The rotor's own velocity scale, momentum theory's hover inflow
  // v_h = sqrt(T / (2 rho A)): the free wake's far field cancels to
  // hundredths of a m/s several radii out, where an error relative to the
  // point's own speed says nothing; there the error is held to 0.1% of v_h.
  const double v_h = momentum_inflow(a.rotors[0], state.rotors[0].thrust, Atmosphere{});
  double err2[2] = {0, 0}, ref2[2] = {0, 0}, worst = 0, worst_slow = 0;
  size_t slow = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    const int set = k < clusters ? 0 : 1;
    const double e = (tree[k] - direct[k]).norm();
    err2[set] += e * e;
    ref2[set] += direct[k].squaredNorm();
    if (direct[k].norm() >= 0.01 * v_h) {
      worst = std::max(worst, e / direct[k].norm());
    } else {
      ++slow;
      worst_slow = std::max(worst_slow, e);
    }
  }
  std::printf("air at %zu clusters and 300 ground points, tree vs direct sum: RMS %.3f%% and %.3f%%, worst %.2f%%; "
              "%zu points below 1%% of v_h = %.1f m/s, worst there %.4f m/s\n",
              clusters, 100 * std::sqrt(err2[0] / ref2[0]), 100 * std::sqrt(err2[1] / ref2[1]), 100 * worst, slow, v_h,
              worst_slow);
  EXPECT_LT(std::sqrt(err2[0] / ref2[0]), 0.01);
  EXPECT_LT(std::sqrt(err2[1] / ref2[1]), 0.01);
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(worst_slow, 1e-3 * v_h);
  // And what the dust reads is the tree's sum (with the wall jet and the wind).
  const AirAtDust air{wake, state};
  air.at(points, total);
  std::vector<Eigen::Vector3d> again(points.size());
  wake_velocity(wake, state, points, again);
  EXPECT_EQ(total, again);
}

// The dust steps read the model and write only the state they are given:
// two states of one model, stepped at the same time from two threads
// through one flow, end bit for bit as each does stepped alone.
TEST(DustSteps, TwoStatesOfOneModelSteppedFromTwoThreadsEndAsEachSteppedAlone) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  SimulationOptions o;
  o.cluster_budget = 200;  // the budget's eviction runs too
  o.recycle_radius = 3.0;   // and the distance recycling
  const DustModel model = build_dust_model(a, testing::kMassUh60, GroundCoverMap(cover), o);
  // One flow for both: the wake after 2 s of hover at 1 R.
  FreeWake wake(a, testing::kMassUh60, o.air, o.wake, o.wind, nullptr);
  const AircraftState s = testing::hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  while (wake.time() < 2.0) wake.step(s, s.position.z());
  const AirAtDust air{wake.model(), wake.wake_state()};
  // Two states lifting around different points, so they differ.
  const Eigen::Vector2d hubs[2] = {wake.hub(0).head<2>(), wake.hub(0).head<2>() + Eigen::Vector2d(3.0, -2.0)};
  auto fly = [&](DustState& state, const Eigen::Vector2d& hub) {
    for (int k = 0; k < 4 * 60; ++k) {
      entrain(model, state, air, hub, 1.0 / 60);
      transport_clusters(model, state, air, 1.0 / 60);
      recycle_clusters(model, state, hub);
    }
  };
  DustState alone0(model), alone1(model), together0(model), together1(model);
  fly(alone0, hubs[0]);
  fly(alone1, hubs[1]);
  std::thread t0([&] { fly(together0, hubs[0]); });
  std::thread t1([&] { fly(together1, hubs[1]); });
  t0.join();
  t1.join();
  auto same = [](const DustState& x, const DustState& y) {
    if (x.clusters.size() != y.clusters.size() || x.deposited != y.deposited || x.removed != y.removed) return false;
    for (size_t i = 0; i < x.clusters.size(); ++i) {
      const DustCluster &p = x.clusters[i], &q = y.clusters[i];
      if (p.position != q.position || p.velocity != q.velocity || p.sigma != q.sigma || p.mass != q.mass ||
          p.bin != q.bin || p.id != q.id)
        return false;
    }
    return x.cells.ground_mass_by_cover() == y.cells.ground_mass_by_cover();
  };
  EXPECT_TRUE(same(alone0, together0));
  EXPECT_TRUE(same(alone1, together1));
  EXPECT_FALSE(same(alone0, alone1));  // the test can tell two states apart
  EXPECT_GE(alone0.clusters.size(), o.cluster_budget * 9 / 10);  // at the budget
  EXPECT_GT(alone0.removed[0], 0.0);
}

struct DescentResult {
  double min_visible_before_touchdown = 1, altitude_below_half = -1, airborne_at_touchdown = 0;
};

DescentResult vertical_descent(const char* cover_name) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  EXPECT_TRUE(ground_cover_preset(cover_name, &cover));
  Simulation sim(a, 22000 * testing::kLbToKg, cover, SimulationOptions{});
  const Trajectory path({{0, {0, 0, 30}}, {20, {0, 0, 0}}});
  DescentResult r;
  for (int k = 1; k <= 20 * 60; ++k) {
    const AircraftState s = path.state_at(k / 60.0);
    s.position.z();
    AircraftState trimmed = s;
    trimmed.pitch = a.rotors[0].shaft_tilt_forward;
    sim.update(trimmed, s.position.z(), 1.0 / 60);
    if (k % 15 == 0 && k < 20 * 60) {
      const VisibilityMetrics m = sim.metrics(a.pilot_eye_body, {0, 0, 0});
      r.min_visible_before_touchdown = std::min(r.min_visible_before_touchdown, m.ground_visible_fraction);
      if (r.altitude_below_half < 0 && m.ground_visible_fraction < 0.5) r.altitude_below_half = s.position.z();
      r.airborne_at_touchdown = m.airborne_mass;
    }
  }
  return r;
}

TEST(Brownout, VerticalDescentOverFineDustBrownsOutButPavementDoesNot) {
  const DescentResult dust = vertical_descent("fine_dust");
  const DescentResult pavement = vertical_descent("desert_pavement");
  std::printf("fine dust: visible fraction first below 0.5 at %.1f m radar altitude, lowest %.2f; "
              "airborne %.1f kg vs %.2f kg over desert pavement\n",
              dust.altitude_below_half, dust.min_visible_before_touchdown, dust.airborne_at_touchdown,
              pavement.airborne_at_touchdown);
  EXPECT_LT(dust.min_visible_before_touchdown, 0.2);
  EXPECT_GT(dust.altitude_below_half, 0.0);
  EXPECT_GT(dust.airborne_at_touchdown, 5.0 * pavement.airborne_at_touchdown);
}

TEST(HostApi, RefusesNonPhysicalInput) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("fine_dust", &cover));
  auto make = [&](GroundCover c, SimulationOptions o) { Simulation(a, 9000, c, o); };
  GroundCover bad = cover;
  bad.diameter = 0;
  EXPECT_THROW(make(bad, {}), std::invalid_argument);
  bad = cover;
  bad.particle_density = -1;
  EXPECT_THROW(make(bad, {}), std::invalid_argument);
  bad = cover;
  bad.friction = 0;
  EXPECT_THROW(make(bad, {}), std::invalid_argument);
  bad = cover;
  bad.surface_loading = -2;
  EXPECT_THROW(make(bad, {}), std::invalid_argument);
  SimulationOptions o;
  o.cluster_budget = 0;
  EXPECT_THROW(make(cover, o), std::invalid_argument);
  o.cluster_budget = 1'000'000'000;
  EXPECT_THROW(make(cover, o), std::invalid_argument);
  Simulation sim(a, 9000, cover, SimulationOptions{});
  const AircraftState s = testing::hover_state(a, 2.0);
  EXPECT_THROW(sim.update(s, s.position.z(), 0.0), std::invalid_argument);
  EXPECT_THROW(sim.update(s, s.position.z(), -1.0 / 60), std::invalid_argument);
  sim.update(s, s.position.z(), 1.0 / 60);
  for (const ClusterView& c : sim.clusters()) {
    EXPECT_TRUE(c.position.allFinite());
    EXPECT_GE(c.opacity, 0.0);
    EXPECT_LE(c.opacity, 1.0);
  }
}

}  // namespace
}  // namespace brownout::physics

namespace brownout::physics {
namespace {

TEST(Entrainment, CoverRegionsHoldMaterialOnlyInside) {
  CoverRegion polygon;
  polygon.kind = CoverRegion::Kind::kPolygon;
  polygon.polygon = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  EXPECT_TRUE(polygon.contains({0, 0}));
  EXPECT_FALSE(polygon.contains({11, 0}));
  CoverRegion circle;
  circle.kind = CoverRegion::Kind::kCircle;
  circle.centre = {5, 5};
  circle.radius = 3;
  EXPECT_TRUE(circle.contains({6, 6}));
  EXPECT_FALSE(circle.contains({0, 0}));
  // Cells outside the region start empty; the initial mass counts only inside.
  GroundCover cover;
  cover.surface_loading = 4.0;
  cover.size_bins = {{10e-6, 0.25}, {20e-6, 0.75}};
  const GroundCoverMap map(cover, polygon);
  GroundCells cells(2.0, &map);
  EXPECT_DOUBLE_EQ(cells.at({1, 1}).mass[0], 4.0);
  EXPECT_DOUBLE_EQ(cells.at({1, 1}).mass[1], 12.0);
  EXPECT_DOUBLE_EQ(cells.at({30, 30}).mass[0] + cells.at({30, 30}).mass[1], 0.0);
  EXPECT_DOUBLE_EQ(cells.initial_mass(), 16.0);
}

TEST(Dust, SeveralSizeBinsLiftSettleApartAndConserveMass) {
  const AircraftSpec a = testing::preset("UH-60M");
  GroundCover cover;
  ASSERT_TRUE(ground_cover_preset("disturbed_soil", &cover));
  cover.threshold = ThresholdModel::kEquation1;
  cover.size_bins = {{10e-6, 0.5}, {80e-6, 0.5}};
  Simulation sim(a, 22000 * testing::kLbToKg, cover, SimulationOptions{});
  const AircraftState s = testing::hover_state(a, 1.0);
  double worst = 0;
  for (int k = 0; k < 6 * 60; ++k) {
    sim.update(s, s.position.z(), 1.0 / 60);
    const MassBudget b = sim.mass_budget();
    if (b.initial > 0)
      worst = std::max(worst, std::abs(b.airborne + b.ground + b.deposited + b.removed - b.initial) / b.initial);
  }
  int small = 0, large = 0;
  for (const DustCluster& d : sim.dust()) {
    (d.bin == 0 ? small : large)++;
    EXPECT_EQ(d.diameter, d.bin == 0 ? 10e-6 : 80e-6);
  }
  EXPECT_GT(small, 0);
  EXPECT_GT(large, 0);
  EXPECT_LT(worst, 1e-9);
  // The 80 um grains settle at about 0.3 m/s, the 10 um ones at 8 mm/s.
  EXPECT_GT(terminal_speed(80e-6, cover.particle_density, Atmosphere{}),
            20 * terminal_speed(10e-6, cover.particle_density, Atmosphere{}));
}

}  // namespace
}  // namespace brownout::physics
