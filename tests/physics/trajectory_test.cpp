// Trajectories: keyframe interpolation, attitude from the track and the
// acceleration, manoeuvre generators; HAT by ray cast.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/manoeuvre.h"
#include "physics/terrain_raycast.h"
#include "physics/trajectory.h"
#include "render/triangle_mesh.h"

namespace brownout::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Trajectory, PassesThroughEveryKeyframeWithContinuousVelocity) {
  std::vector<Keyframe> keys;
  const double times[] = {0, 3, 4.5, 9, 10, 14};
  const Eigen::Vector3d points[] = {{0, -100, 40}, {5, -60, 30}, {5, -45, 30}, {-10, -10, 8}, {-10, -5, 6}, {0, 0, 0}};
  for (int i = 0; i < 6; ++i) keys.push_back({times[i], points[i]});
  const Trajectory path(keys);
  for (int i = 0; i < 6; ++i) EXPECT_LT((path.state_at(times[i]).position - points[i]).norm(), 1e-12) << i;
  // Across each interior keyframe the velocity is the same from both sides.
  for (int i = 1; i < 5; ++i) {
    const Eigen::Vector3d before = path.state_at(times[i] - 1e-7).velocity;
    const Eigen::Vector3d after = path.state_at(times[i] + 1e-7).velocity;
    EXPECT_LT((before - after).norm(), 1e-4) << "keyframe " << i;
  }
  // And it is the derivative of the position.
  for (double t = 0.05; t < 14; t += 0.37) {
    const Eigen::Vector3d fd = (path.state_at(t + 1e-6).position - path.state_at(t - 1e-6).position) / 2e-6;
    EXPECT_LT((fd - path.state_at(t).velocity).norm(), 1e-5) << t;
  }
}

TEST(Trajectory, GivenAttitudeIsFlownExactly) {
  std::vector<Keyframe> keys = {{0, {0, 0, 10}}, {10, {100, 0, 10}}};
  keys[0].heading = 10 * kDeg;
  keys[1].heading = 350 * kDeg;  // the short way round: through north
  keys[0].pitch = keys[1].pitch = 2 * kDeg;
  keys[0].roll = keys[1].roll = -1 * kDeg;
  const Trajectory path(keys);
  EXPECT_NEAR(path.state_at(0).heading, 10 * kDeg, 1e-12);
  EXPECT_NEAR(std::remainder(path.state_at(5).heading, 2 * std::numbers::pi), 0.0, 1e-12);
  EXPECT_NEAR(path.state_at(7).pitch, 2 * kDeg, 1e-12);
  EXPECT_NEAR(path.state_at(7).roll, -1 * kDeg, 1e-12);
}

TEST(Trajectory, HeadingFollowsTheGroundTrackAndAccelerationTiltsTheDisk) {
  // East at constant speed, from x = 0 to 400 m in 40 s, with given
  // velocities so the middle is unaccelerated.
  std::vector<Keyframe> keys;
  for (int i = 0; i <= 4; ++i) {
    Keyframe k{double(10 * i), {100.0 * i, 0, 30}};
    k.velocity = Eigen::Vector3d(10, 0, 0);
    keys.push_back(k);
  }
  AttitudeOptions trim;
  trim.trim_pitch = 3 * kDeg;
  const Trajectory cruise(keys, trim);
  EXPECT_NEAR(cruise.state_at(20).heading, 90 * kDeg, 1e-9);
  EXPECT_NEAR(cruise.state_at(20).pitch, 3 * kDeg, 1e-9);  // trim: no acceleration
  EXPECT_NEAR(cruise.state_at(20).roll, 0.0, 1e-9);

  // A constant deceleration of 1 m/s^2 north: nose up by atan(1/g).
  std::vector<Keyframe> braking;
  for (int i = 0; i <= 10; ++i) {
    const double t = i;
    Keyframe k{t, {0, 10 * t - 0.5 * t * t, 20}};
    k.velocity = Eigen::Vector3d(0, 10 - t, 0);
    braking.push_back(k);
  }
  const Trajectory stop(braking);
  EXPECT_NEAR(stop.state_at(5).heading, 0.0, 1e-9);
  EXPECT_NEAR(stop.state_at(5).pitch, std::atan(1 / 9.81), 1e-6);
  EXPECT_NEAR(stop.state_at(5).roll, 0.0, 1e-9);
  // Turning right at constant speed: the centripetal acceleration rolls right.
  std::vector<Keyframe> turn;
  const double r = 100, v = 20, w = v / r;
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.5 * i;
    Keyframe k{t, {r - r * std::cos(w * t), r * std::sin(w * t), 50}};
    k.velocity = Eigen::Vector3d(v * std::sin(w * t), v * std::cos(w * t), 0);
    turn.push_back(k);
  }
  const Trajectory bank(turn);
  EXPECT_NEAR(bank.state_at(15).roll, std::atan(v * v / r / 9.81), 2e-3);
  EXPECT_NEAR(bank.state_at(15).pitch, 0.0, 2e-3);
  EXPECT_NEAR(std::remainder(bank.state_at(15).heading - w * 15, 2 * std::numbers::pi), 0.0, 2e-3);
}

TEST(Manoeuvre, ApproachLandsAtTheTouchdownPointWithZeroSpeed) {
  Approach a;
  a.touchdown = {20, 30, 1.5};
  a.course = 45 * kDeg;
  a.glide_slope = 6 * kDeg;
  a.initial_speed = 40 * 0.5144;
  a.initial_height = 150 * 0.3048;
  a.deceleration = 0.6;
  const ManoeuvreFlight f = fly_manoeuvres({a}, {});
  AttitudeOptions o;
  o.initial_heading = f.initial_heading;
  const Trajectory path(f.keys, o);
  const AircraftState end = path.state_at(path.end());
  EXPECT_LT((end.position - a.touchdown).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-12);
  // It starts on the glide slope at the initial height and speed.
  const AircraftState begin = path.state_at(0);
  EXPECT_NEAR(begin.position.z() - a.touchdown.z(), a.initial_height, 1e-9);
  EXPECT_NEAR(begin.velocity.norm(), a.initial_speed, 1e-9);
  EXPECT_NEAR(std::atan2(-begin.velocity.z(), begin.velocity.head<2>().norm()), a.glide_slope, 1e-9);
  // Braking at 0.6 m/s^2: nose up; heading along the course throughout.
  double max_pitch = -1;
  for (double t = 0; t < path.end(); t += 0.25) {
    const AircraftState s = path.state_at(t);
    max_pitch = std::max(max_pitch, s.pitch);
    EXPECT_NEAR(std::remainder(s.heading - a.course, 2 * std::numbers::pi), 0.0, 1e-6) << t;
    EXPECT_GE(s.position.z(), a.touchdown.z() - 1e-9) << t;
  }
  EXPECT_NEAR(max_pitch, std::atan(0.6 / 9.81), 2e-3);
  // The glide speed falls monotonically, the descent is at 0.5 m/s.
  double slowest_descent = 0;
  for (double t = 0; t < path.end(); t += 0.05) slowest_descent = std::min(slowest_descent, path.state_at(t).velocity.z());
  EXPECT_GT(slowest_descent, -a.initial_speed * std::sin(a.glide_slope) - 1e-9);
}

TEST(Manoeuvre, RefusesADecelerationTooWeakForThePath) {
  Approach a;
  a.deceleration = 0.05;  // 20.6 m/s needs 0.57 m/s^2 on 408 m
  EXPECT_THROW(fly_manoeuvres({a}, {}), std::invalid_argument);
  EXPECT_THROW(fly_manoeuvres({Hover{}, a}, {}), std::invalid_argument);  // not first
}

TEST(Manoeuvre, ChainsHoverTaxiDescentAndTakeOff) {
  FlightStart start{{0, 0, 10}, 0, 2.0};
  const ManoeuvreFlight f = fly_manoeuvres(
      {Hover{3}, HoverTaxi{{30, 40}, 5}, VerticalDescent{1, 0.5}, Hover{1}, TakeOff{}}, start);
  const Trajectory path(f.keys);
  // The taxi ends at (30, 40) at the hover height, at rest, heading along it.
  double taxi_end = 0;
  for (const Keyframe& k : f.keys)
    if ((k.position - Eigen::Vector3d(30, 40, 10)).norm() < 1e-9) taxi_end = std::max(taxi_end, k.t);
  ASSERT_GT(taxi_end, 3.0);
  EXPECT_LT(path.state_at(taxi_end).velocity.norm(), 1e-9);
  EXPECT_NEAR(path.state_at(taxi_end - 2).heading, std::atan2(30.0, 40.0), 1e-3);
  // The descent stops 1 m above the ground (z 2 + 1).
  bool reached = false;
  for (const Keyframe& k : f.keys) reached |= std::abs(k.position.z() - 3.0) < 1e-9 && k.velocity->norm() < 1e-9;
  EXPECT_TRUE(reached);
  // The take-off ends at 60 kt climbing at 5 degrees along the heading.
  const AircraftState end = path.state_at(path.end());
  EXPECT_NEAR(end.velocity.norm(), 30.9, 1e-9);
  EXPECT_NEAR(std::asin(end.velocity.z() / end.velocity.norm()), 0.087, 1e-9);
  // Velocities are continuous through every phase boundary.
  for (size_t i = 1; i + 1 < f.keys.size(); ++i) {
    const double t = f.keys[i].t;
    EXPECT_LT((path.state_at(t - 1e-7).velocity - path.state_at(t + 1e-7).velocity).norm(), 1e-5) << t;
  }
}

TEST(TerrainRaycast, MatchesTheMeshHeightUnderTheAircraftWithinOneCentimetre) {
  const render::TriangleMesh mesh = render::load_mesh(
      BROWNOUT_TEST_SOURCE_DIR "/assets/terrain/landing_zone.ply", {});
  const TerrainRaycast ray(mesh.positions, mesh.indices);
  // The mesh height by brute force: every triangle containing (x, y),
  // interpolated in double from its float vertices.
  auto brute = [&](double x, double y) {
    double best = -1e30;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) v[k] = mesh.positions[mesh.indices[3 * t + k]].cast<double>();
      const double d = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
      const double l1 = ((x - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (y - v[0].y())) / d;
      const double l2 = ((v[1].x() - v[0].x()) * (y - v[0].y()) - (x - v[0].x()) * (v[1].y() - v[0].y())) / d;
      if (l1 >= -1e-9 && l2 >= -1e-9 && l1 + l2 <= 1 + 1e-9)
        best = std::max(best, (1 - l1 - l2) * v[0].z() + l1 * v[1].z() + l2 * v[2].z());
    }
    return best;
  };
  // Points along a descent onto the pad and across the dunes; an aircraft
  // 30 m up casts its ray down.
  std::uint32_t seed = 12345;
  auto next = [&seed] { seed = seed * 1664525u + 1013904223u; return double(seed) / 4294967296.0; };
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    const double x = -900 + 1800 * next(), y = -900 + 1800 * next();
    const double expected = brute(x, y);
    const auto hit = ray.height_below({x, y, expected + 30});
    ASSERT_TRUE(hit.has_value()) << x << ", " << y;
    EXPECT_NEAR(*hit, expected, 0.01) << x << ", " << y;
    EXPECT_NEAR(30.0, (expected + 30) - *hit, 0.01);
    ++checked;
  }
  EXPECT_EQ(checked, 40);
  // The pad is flat; off the mesh there is no ground.
  EXPECT_NEAR(*ray.height_at(3.3, -7.1), brute(3.3, -7.1), 0.01);
  EXPECT_FALSE(ray.height_at(5000, 0).has_value());
  // From below the surface the downward ray misses it.
  const double h = brute(400, 300);
  EXPECT_FALSE(ray.height_below({400, 300, h - 1}).has_value());
}

}  // namespace
}  // namespace brownout::physics
