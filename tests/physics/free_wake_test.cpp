// Validation of the free-vortex wake against momentum theory, ground-effect
// data and the invariants other free-wake codes break (docs/model.md, Rotor and
// wake; docs/sources.md).
#include "physics/free_wake.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/wake_probes.h"
#include "wake_test_support.h"

namespace brownout::physics {
namespace {

using testing::hover_state;
using testing::kLbToKg;
using testing::kMassUh60;
using testing::preset;
using testing::run_hover;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

// Time-mean disk inflow of rotor 0 over [from, seconds] of a hover.
double hover_inflow(const AircraftSpec& a, double mass, double hub_over_R, WakeOptions o,
                    double seconds = 4.0, double from = 2.5) {
  FreeWake wake(a, mass, Atmosphere{}, o, Wind{});
  const AircraftState s = hover_state(a, hub_over_R);
  wake.reset(s, s.position.z(), 0.0);
  std::vector<double> samples;
  run_hover(wake, s, seconds, from, 3, [&] { samples.push_back(disk_mean_inflow(wake, 0)); });
  return mean(samples);
}

TEST(Rotor, ThrustCoefficientCirculationAndMomentumInflow) {
  const AircraftSpec a = preset("UH-60M");
  const RotorSpec& r = a.rotors[0];
  EXPECT_NEAR(r.radius, 8.178, 1e-3);  // 26.83 ft
  const double thrust = kMassUh60 * kGravity;
  const double ct = thrust_coefficient(r, thrust, Atmosphere{});
  EXPECT_NEAR(ct, thrust / (1.225 * M_PI * r.radius * r.radius * std::pow(r.tip_speed(), 2)), 1e-15);
  // Gamma = 2 pi C_T Omega R^2 / Nb, and T = Nb rho Omega Gamma R^2 / 2 back.
  const double gamma = bound_circulation(r, thrust, Atmosphere{});
  EXPECT_NEAR(r.blades * 1.225 * r.omega() * gamma * r.radius * r.radius / 2, thrust, 1e-6 * thrust);
  // docs/sources.md: v_i = 13.79 m/s for the UH-60M at 22,000 lb.
  EXPECT_NEAR(momentum_inflow(r, thrust, Atmosphere{}), 13.79, 0.01);
  // Thrust shares and vertical acceleration.
  const AircraftSpec ch47 = preset("CH-47F");
  const auto t = rotor_thrusts(ch47, 1000.0, 1.0);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0] + t[1], 1000.0 * (kGravity + 1.0), 1e-9);
  EXPECT_NEAR(t[0], t[1], 1e-9);
}

TEST(FreeWake, GroundNormalVelocityIsZeroOnTheGround) {
  const AircraftSpec a = preset("UH-60M");
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  run_hover(wake, s, 1.5, 1e9, 1, nullptr);
  std::vector<Eigen::Vector3d> points, u;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) points.emplace_back(i * 2.5, j * 2.5, 0.0);
  u.resize(points.size());
  wake.induced_velocity(points, u);
  const double vi = momentum_inflow(a.rotors[0], kMassUh60 * kGravity, Atmosphere{});
  double worst = 0, tangential = 0;
  for (const auto& v : u) {
    worst = std::max(worst, std::abs(v.z()));
    tangential = std::max(tangential, v.head<2>().norm());
  }
  EXPECT_LT(worst, 1e-9 * vi);
  EXPECT_GT(tangential, 0.3 * vi);  // the outwash is there
}

TEST(FreeWake, HoverOutOfGroundEffectMatchesMomentumTheoryAndContracts) {
  // Hub 6 R up. Out of ground effect the wake has nowhere to end, so it is
  // kept 8 revolutions (about 2 R deep) to represent the far wake.
  const AircraftSpec a = preset("UH-60M");
  WakeOptions o;
  FreeWake wake(a, kMassUh60, Atmosphere{}, o, Wind{});
  const AircraftState s = hover_state(a, 6.0);
  wake.reset(s, s.position.z(), 0.0);
  std::vector<double> inflow, contraction;
  const double R = a.rotors[0].radius;
  run_hover(wake, s, 5.0, 3.0, 3, [&] {
    inflow.push_back(disk_mean_inflow(wake, 0));
    const double r = wake_radius_at_depth(wake, 0, R);
    if (std::isfinite(r)) contraction.push_back(r / R);
  });
  const double vi = momentum_inflow(a.rotors[0], kMassUh60 * kGravity, Atmosphere{});
  std::printf("OGE: disk-mean inflow %.3f m/s = %.3f v_i (v_i %.2f); contraction at 1 R %.3f R\n",
              mean(inflow), mean(inflow) / vi, vi, mean(contraction));
  EXPECT_NEAR(mean(inflow) / 13.8, 1.0, 0.10);
  ASSERT_GT(contraction.size(), 10u);
  EXPECT_GE(mean(contraction), 0.72);
  EXPECT_LE(mean(contraction), 0.85);
}

TEST(FreeWake, InflowFallsInGroundEffectLikeCheesemanBennett) {
  const AircraftSpec a = preset("UH-60M");
  const double oge = hover_inflow(a, kMassUh60, 6.0, WakeOptions{});
  double previous = oge;
  for (double z : {2.0, 1.5, 1.0, 0.75, 0.5}) {
    const double ige = hover_inflow(a, kMassUh60, z, WakeOptions{});
    // At equal thrust the induced power is T v: a constant-power rotor lifts
    // T_IGE / T_OGE = v_OGE / v_IGE more (Cheeseman & Bennett 1957).
    const double ratio = oge / ige, cb = 1.0 / (1.0 - std::pow(1.0 / (4.0 * z), 2));
    std::printf("z/R %.2f: inflow %.3f m/s, v_OGE/v_IGE %.3f, Cheeseman-Bennett %.3f\n", z, ige,
                ratio, cb);
    EXPECT_LT(ige, previous) << "inflow must fall as the rotor comes down (z/R " << z << ")";
    previous = ige;
    if (z == 1.0 || z == 0.5) {
      EXPECT_NEAR(ratio / cb, 1.0, 0.15) << "z/R " << z;
    }
  }
}

// Time-mean horizontal radial speed at radius r (m) from the hub axis and
// height z above the ground, averaged over `azimuths` directions.
struct OutwashSampler {
  const FreeWake& wake;
  Eigen::Vector3d centre;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> directions;
  std::vector<double> sum;
  int samples = 0;

  OutwashSampler(const FreeWake& w, Eigen::Vector3d c, const std::vector<double>& radii,
                 const std::vector<double>& heights, const std::vector<double>& azimuths)
      : wake(w), centre(c) {
    for (double r : radii)
      for (double h : heights)
        for (double az : azimuths) {
          const Eigen::Vector2d d(std::sin(az), std::cos(az));
          points.emplace_back(c.x() + r * d.x(), c.y() + r * d.y(), h);
          directions.push_back(d);
        }
    sum.assign(points.size(), 0.0);
  }
  void sample() {
    std::vector<Eigen::Vector3d> u(points.size());
    wake.velocity(points, u);
    for (size_t k = 0; k < u.size(); ++k) sum[k] += u[k].head<2>().dot(directions[k]);
    ++samples;
  }
  double at(size_t k) const { return sum[k] / samples; }
};

TEST(FreeWake, HoverInGroundEffectTurnsIntoARadialWallJet) {
  const AircraftSpec a = preset("UH-60M");
  const double R = a.rotors[0].radius;
  WakeOptions o;
  FreeWake wake(a, kMassUh60, Atmosphere{}, o, Wind{});
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  std::vector<double> heights;
  for (double h = 0.02; h <= 1.2; h += 0.04) heights.push_back(h * R);
  std::vector<double> azimuths;
  for (int k = 0; k < 8; ++k) azimuths.push_back(k * std::numbers::pi / 4);
  OutwashSampler sampler(wake, wake.hub(0), {2.0 * R, 2.5 * R, 3.0 * R}, heights, azimuths);
  run_hover(wake, s, 6.0, 3.0, 4, [&] { sampler.sample(); });
  double peak[3] = {0, 0, 0}, peak_height[3] = {0, 0, 0};
  size_t k = 0;
  for (int ri = 0; ri < 3; ++ri)
    for (size_t hi = 0; hi < heights.size(); ++hi) {
      double mean_az = 0;
      for (size_t ai = 0; ai < azimuths.size(); ++ai) mean_az += sampler.at(k++) / azimuths.size();
      if (mean_az > peak[ri]) {
        peak[ri] = mean_az;
        peak_height[ri] = heights[hi];
      }
    }
  std::printf("outwash peak: r=2R %.2f m/s at %.2f R; 2.5R %.2f; 3R %.2f m/s\n", peak[0],
              peak_height[0] / R, peak[1], peak[2]);
  EXPECT_GT(peak[0], 5.0);
  EXPECT_LE(peak_height[0], 0.3 * R);
  EXPECT_LT(peak[1], peak[0]);
  EXPECT_LT(peak[2], peak[1]);
}

TEST(FreeWake, HoverOutwashIsAxisymmetricWithoutWind) {
  const AircraftSpec a = preset("UH-60M");
  const double R = a.rotors[0].radius;
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  std::vector<double> azimuths;
  for (int k = 0; k < 8; ++k) azimuths.push_back(k * std::numbers::pi / 4);
  OutwashSampler sampler(wake, wake.hub(0), {1.5 * R}, {0.1 * R}, azimuths);
  run_hover(wake, s, 5.0, 2.0, 2, [&] { sampler.sample(); });
  double m = 0;
  for (size_t i = 0; i < azimuths.size(); ++i) m += sampler.at(i) / azimuths.size();
  for (size_t i = 0; i < azimuths.size(); ++i)
    EXPECT_NEAR(sampler.at(i) / m, 1.0, 0.10) << "azimuth " << azimuths[i];
}

TEST(FreeWake, WindSkewsTheWakeDownwind) {
  const AircraftSpec a = preset("UH-60M");
  const double R = a.rotors[0].radius;
  Wind wind;
  wind.speed = 5.0;
  wind.from_rad = 1.5 * std::numbers::pi;  // from the west: blows towards +x
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, wind);
  const AircraftState s = hover_state(a, 3.0);
  wake.reset(s, s.position.z(), 0.0);
  run_hover(wake, s, 3.0, 1e9, 1, nullptr);
  // Mean offset of the markers more than 0.5 R below the hub.
  const Eigen::Vector3d hub = wake.hub(0);
  double dx = 0, dy = 0;
  int n = 0;
  for (const auto& f : wake.filaments(0))
    for (const auto& m : f)
      if (hub.z() - m.z() > 0.5 * R) {
        dx += m.x() - hub.x();
        dy += m.y() - hub.y();
        ++n;
      }
  ASSERT_GT(n, 50);
  std::printf("wind 5 m/s from the west: deep wake offset %.2f m east, %.2f m north\n", dx / n, dy / n);
  EXPECT_GT(dx / n, 0.1 * R);
  EXPECT_LT(std::abs(dy / n), dx / n);
}

TEST(FreeWake, ReversedRotationGivesTheMirrorImageFlow) {
  AircraftSpec a = preset("UH-60M");
  AircraftSpec b = a;
  for (auto& r : b.rotors) r.direction = -r.direction;
  const AircraftState s = hover_state(a, 1.0);  // heading north: body y is world x
  FreeWake wa(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  FreeWake wb(b, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  wa.reset(s, s.position.z(), 0.0);
  wb.reset(s, s.position.z(), 0.0);
  run_hover(wa, s, 0.6, 1e9, 1, nullptr);
  run_hover(wb, s, 0.6, 1e9, 1, nullptr);
  std::vector<Eigen::Vector3d> pa, pb, ua, ub;
  for (double x : {-15.0, -6.0, 3.0, 11.0})
    for (double y : {-12.0, 0.0, 9.0})
      for (double z : {0.5, 4.0, 8.0}) {
        pa.emplace_back(x, y, z);
        pb.emplace_back(-x, y, z);
      }
  ua.resize(pa.size());
  ub.resize(pb.size());
  wa.velocity(pa, ua);
  wb.velocity(pb, ub);
  double worst = 0, scale = 0;
  for (size_t k = 0; k < pa.size(); ++k) {
    const Eigen::Vector3d mirrored(-ub[k].x(), ub[k].y(), ub[k].z());
    worst = std::max(worst, (ua[k] - mirrored).norm());
    scale = std::max(scale, ua[k].norm());
  }
  EXPECT_LT(worst, 0.01 * scale);
}

// Stability where other free-wake codes fail: a minute of hover in ground
// effect, every marker finite (the wake throws otherwise) and above ground,
// and the inflow over the last 30 s steady within +-5%.
void expect_stable_hover(double hub_over_R) {
  const AircraftSpec a = preset("UH-60M");
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  const AircraftState s = hover_state(a, hub_over_R);
  wake.reset(s, s.position.z(), 0.0);
  std::vector<double> inflow;
  double lowest = 1e9;
  const int every = int(0.5 / wake.time_step());
  run_hover(wake, s, 60.0, 30.0, every, [&] { inflow.push_back(disk_mean_inflow(wake, 0)); });
  for (const auto& f : wake.filaments(0))
    for (const auto& m : f) lowest = std::min(lowest, m.z());
  const double m = mean(inflow);
  double lo = 1e9, hi = -1e9;
  for (double v : inflow) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::printf("z/R %.1f, 30-60 s: inflow mean %.3f, min %.3f (%.1f%%), max %.3f (%+.1f%%)\n",
              hub_over_R, m, lo, 100 * (lo / m - 1), hi, 100 * (hi / m - 1));
  EXPECT_GE(lowest, 0.0);
  EXPECT_GT(lo, 0.95 * m);
  EXPECT_LT(hi, 1.05 * m);
}

TEST(FreeWakeStability, SixtySecondsHoverAtOneRadius) { expect_stable_hover(1.0); }
TEST(FreeWakeStability, SixtySecondsHoverAtHalfRadius) { expect_stable_hover(0.5); }

TEST(FreeWakeStability, ApproachToLanding) {
  // 20 s from 40 m up and 200 m out at 18 m/s down to a hover with the
  // wheels 1 m over the pad, then 10 s of hover: finite, never below ground.
  const AircraftSpec a = preset("UH-60M");
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  auto state_at = [](double t) {
    AircraftState s;
    const double T = 20.0, u = std::min(t / T, 1.0);
    // Smooth deceleration: distance to go falls as (1 - u)^2.
    s.position = {0.0, -200.0 * (1 - u) * (1 - u), 1.0 + 39.0 * (1 - u) * (1 - u)};
    s.velocity = {0.0, t < T ? 400.0 * (1 - u) / T : 0.0, t < T ? -78.0 * (1 - u) / T : 0.0};
    s.acceleration = {0.0, t < T ? -400.0 / (T * T) : 0.0, t < T ? 78.0 / (T * T) : 0.0};
    return s;
  };
  wake.reset(state_at(0), state_at(0).position.z(), 0.0);
  double lowest = 1e9;
  while (wake.time() < 30.0) {
    const AircraftState s = state_at(wake.time() + wake.time_step());
    wake.step(s, s.position.z());
    for (const auto& f : wake.filaments(0))
      for (const auto& m : f) lowest = std::min(lowest, m.z());
  }
  EXPECT_GE(lowest, 0.0);
  EXPECT_GT(disk_mean_inflow(wake, 0), 0.0);
}

TEST(FreeWake, TandemCh47fHoverReport) {
  // Reported in the closing note: outwash 2 R from the midpoint between the
  // hubs, laterally and longitudinally, and the flow between the rotors.
  const AircraftSpec a = preset("CH-47F");
  const double R = a.rotors[0].radius;
  FreeWake wake(a, 50000 * kLbToKg, Atmosphere{}, WakeOptions{}, Wind{});
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  const Eigen::Vector3d mid = 0.5 * (wake.hub(0) + wake.hub(1));
  std::vector<double> heights;
  for (double h = 0.02; h <= 0.6; h += 0.04) heights.push_back(h * R);
  const double pi = std::numbers::pi;
  // Heading north: longitudinal is +-y, lateral +-x.
  OutwashSampler lateral(wake, mid, {2 * R}, heights, {0.5 * pi, 1.5 * pi});
  OutwashSampler longitudinal(wake, mid, {2 * R}, heights, {0.0, pi});
  std::vector<Eigen::Vector3d> between;
  for (double h = 0.1; h <= 1.0; h += 0.15) between.emplace_back(mid.x(), mid.y(), h * R);
  std::vector<Eigen::Vector3d> between_sum(between.size(), Eigen::Vector3d::Zero());
  int n = 0;
  run_hover(wake, s, 4.0, 2.0, 3, [&] {
    lateral.sample();
    longitudinal.sample();
    std::vector<Eigen::Vector3d> u(between.size());
    wake.velocity(between, u);
    for (size_t k = 0; k < u.size(); ++k) between_sum[k] += u[k];
    ++n;
  });
  auto peak = [&](const OutwashSampler& o, double* at) {
    double best = -1e9;
    for (size_t hi = 0; hi < heights.size(); ++hi) {
      const double v = 0.5 * (o.at(2 * hi) + o.at(2 * hi + 1));
      if (v > best) {
        best = v;
        *at = heights[hi] / R;
      }
    }
    return best;
  };
  double at_lat = 0, at_lon = 0;
  const double lat = peak(lateral, &at_lat), lon = peak(longitudinal, &at_lon);
  std::printf("CH-47F z/R=1: outwash at 2R lateral %.2f m/s (at %.2f R), longitudinal %.2f m/s (at %.2f R)\n",
              lat, at_lat, lon, at_lon);
  for (size_t k = 0; k < between.size(); ++k) {
    const Eigen::Vector3d v = between_sum[k] / n;
    std::printf("  between the rotors at %.2f R: u %.2f v %.2f w %.2f m/s\n", between[k].z() / R,
                v.x(), v.y(), v.z());
    EXPECT_TRUE(v.allFinite());
  }
  EXPECT_GT(lat, 0.0);
  EXPECT_GT(lon, 0.0);
  // The two outwashes meet under the midpoint and run out sideways: the
  // lateral outwash of a tandem is the stronger.
  EXPECT_GT(lat, 1.2 * lon);
}

// The old wake at 2 delta-psi: along every filament of both UH-60M rotors
// (main and tail, at different speeds), markers one step apart in age up
// to coarsen_revolutions, two steps apart past it (never three: no two
// neighbours both removed), whatever time the wake started at; and one
// step apart everywhere when coarsening is off.
TEST(FreeWake, TheOldWakeKeepsEverySecondMarker) {
  const AircraftSpec a = preset("UH-60M");
  const AircraftState s = hover_state(a, 1.0);
  for (double coarsen : {2.0, 0.0})
    for (double start_steps : {0.0, 0.5, 1e4 + 0.37}) {
      WakeOptions o;
      o.coarsen_revolutions = coarsen;
      FreeWake wake(a, kMassUh60, Atmosphere{}, o, Wind{}, nullptr);
      const double dt = wake.time_step();
      wake.reset(s, s.position.z(), start_steps * dt);
      const double main_revolution = 2.0 * std::numbers::pi / a.rotors[0].omega();
      while (wake.time() < start_steps * dt + 3.5 * main_revolution) wake.step(s, s.position.z(), false);
      size_t judged = 0;
      for (size_t i = 0; i < a.rotors.size(); ++i) {
        const double from = coarsen * 2.0 * std::numbers::pi / a.rotors[i].omega();
        const RotorWakeState& w = wake.wake_state().rotors[i];
        for (const std::vector<double>& ages : w.ages) {
          ASSERT_GT(ages.size(), 10u);
          for (size_t j = 1; j < ages.size(); ++j) {
            const long gap = std::lround((ages[j] - ages[j - 1]) / dt);
            // Past the mark by more than a step the spacing is 2; before it, 1.
            const long expected = coarsen > 0 && ages[j - 1] > from + dt ? 2 : 1;
            if (coarsen > 0 && std::abs(ages[j - 1] - from) <= 1.5 * dt) {
              EXPECT_TRUE(gap == 1 || gap == 2) << "rotor " << i << " at the mark, gap " << gap;
              continue;
            }
            EXPECT_EQ(gap, expected) << "rotor " << i << " marker " << j << " age " << ages[j] << " s, start "
                                     << start_steps << " steps, coarsen " << coarsen;
            judged += ages[j - 1] > from + dt && coarsen > 0;
          }
        }
      }
      if (coarsen > 0) {
        EXPECT_GT(judged, 40u);  // the old wake was there to judge
      }
    }
}

// The air is queried where the free wake has a share: past the hand-off
// blend (2 R out, within 1 R of the ground) it is the wall jet's alone, to
// the bit, whatever else is queried with it; inside, what the vortices
// induce by the tree agrees with the direct sum; in the blend the air is
// the two weighted by the hand-off's smoothstep.
TEST(FreeWake, PastTheHandOffTheAirIsTheWallJetsAloneAndTheRestTheBlend) {
  const AircraftSpec a = preset("UH-60M");
  const double R = a.rotors[0].radius;
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  run_hover(wake, s, 3.0, 3.0, 1, nullptr);
  const WallJet& jet = wake.wall_jet(0);
  ASSERT_GT(jet.momentum, 0.0);
  for (size_t i = 1; i < a.rotors.size(); ++i) ASSERT_EQ(wake.wall_jet(i).momentum, 0.0) << "rotor " << i;
  const Eigen::Vector3d hub = wake.hub(0);
  const double ground = wake.ground_height();
  auto ring = [&](double r_over_R, double z_over_R, int k) {
    const double az = 0.37 * k;
    return Eigen::Vector3d(hub.x() + r_over_R * R * std::cos(az), hub.y() + r_over_R * R * std::sin(az),
                           ground + z_over_R * R);
  };
  std::vector<Eigen::Vector3d> past, inside, blend;
  for (int k = 0; k < 4000; ++k) past.push_back(ring(2.05 + 3.0 * (k % 97) / 97.0, 0.02 + 0.9 * (k % 13) / 13.0, k));
  for (int k = 0; k < 200; ++k) inside.push_back(ring(0.3 + 0.6 * (k % 11) / 11.0, 0.05 + 0.5 * (k % 7) / 7.0, k));
  for (int k = 0; k < 200; ++k) blend.push_back(ring(1.05 + 0.9 * (k % 17) / 17.0, 0.05 + 0.4 * (k % 5) / 5.0, k));
  std::vector<Eigen::Vector3d> all = past;
  all.insert(all.end(), inside.begin(), inside.end());
  all.insert(all.end(), blend.begin(), blend.end());
  std::vector<Eigen::Vector3d> u(all.size());
  wake.velocity(all, u);
  for (size_t k = 0; k < past.size(); ++k) {
    const Eigen::Vector3d expected = jet.velocity(Eigen::Vector3d(past[k].x(), past[k].y(), past[k].z() - ground));
    ASSERT_EQ(u[k], expected) << "point " << k << " at " << past[k].transpose();
  }
  // Inside the blend the free wake alone, but for the wall layer near the
  // ground (none of these points is that low): the tree against the direct sum.
  std::vector<Eigen::Vector3d> direct(inside.size());
  wake.induced_velocity(inside, direct, true);
  double err2 = 0, ref2 = 0;
  for (size_t k = 0; k < inside.size(); ++k) {
    err2 += (u[past.size() + k] - direct[k]).squaredNorm();
    ref2 += direct[k].squaredNorm();
  }
  EXPECT_LT(std::sqrt(err2 / ref2), 1e-3);
  // In the blend (1-2 R out, below 1 R: WakeOptions' hand-off) the free
  // wake's share falls as a smoothstep of the distance, w = x^2 (3 - 2x)
  // with x = (r / R - 1) / 1: (1 - w) times what the vortices induce (the
  // direct sum here) plus w times the wall jet.
  std::vector<Eigen::Vector3d> blend_direct(blend.size());
  wake.induced_velocity(blend, blend_direct, true);
  double blend_err2 = 0, blend_ref2 = 0;
  for (size_t k = 0; k < blend.size(); ++k) {
    const Eigen::Vector3d g(blend[k].x() - jet.origin.x(), blend[k].y() - jet.origin.y(), blend[k].z() - ground);
    const double x = std::clamp(g.head<2>().norm() / R - 1.0, 0.0, 1.0), w = x * x * (3.0 - 2.0 * x);
    const Eigen::Vector3d expected =
        (1.0 - w) * blend_direct[k] + w * jet.velocity(Eigen::Vector3d(blend[k].x(), blend[k].y(), g.z()));
    blend_err2 += (u[past.size() + inside.size() + k] - expected).squaredNorm();
    blend_ref2 += expected.squaredNorm();
  }
  EXPECT_LT(std::sqrt(blend_err2 / blend_ref2), 1e-3);
  EXPECT_GT(blend_ref2, 0.0);
}

// The wake's state is plain data: a copy taken mid-flight, restored later,
// makes the wake go on bit for bit as it did from there; a state of another
// aircraft is refused.
TEST(FreeWake, ARestoredCheckpointGoesOnAsTheOriginalDid) {
  const AircraftSpec a = preset("UH-60M");
  FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{}, nullptr);
  const AircraftState s = hover_state(a, 1.0);
  wake.reset(s, s.position.z(), 0.0);
  while (wake.time() < 1.0) wake.step(s, s.position.z());
  const WakeState checkpoint = wake.wake_state();
  for (int k = 0; k < 30; ++k) wake.step(s, s.position.z());
  const auto first = wake.filaments(0);
  const double first_time = wake.time();
  wake.restore(checkpoint);
  EXPECT_EQ(wake.time(), checkpoint.time);
  for (int k = 0; k < 30; ++k) wake.step(s, s.position.z());
  EXPECT_EQ(wake.time(), first_time);
  EXPECT_EQ(wake.filaments(0), first);
  FreeWake other(preset("CH-47F"), 50000 * kLbToKg, Atmosphere{}, WakeOptions{}, Wind{}, nullptr);
  EXPECT_THROW(other.restore(checkpoint), std::invalid_argument);
}

}  // namespace
}  // namespace brownout::physics
