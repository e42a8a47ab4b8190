// The outwash in ground effect at default settings, tested as the laws of a
// wall jet (docs/model.md, Far wake): decay with distance, thickening, a
// peak above the ground with Verhoff's / Glauert's shape, dynamic pressure
// set by the thrust and not the disk loading; numerical knobs converged;
// the induced power against Cheeseman-Bennett and Hayden's flight data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/free_wake.h"
#include "physics/wake_probes.h"
#include "physics/wall_jet.h"
#include "wake_test_support.h"

namespace brownout::physics {
namespace {

using testing::hover_state;
using testing::kLbToKg;
using testing::kMassUh60;
using testing::preset;
using testing::run_hover;

// Time-mean, azimuth-averaged radial outwash on a column of heights at each
// radius, its peak over time, and the disk inflow, over a hover.
struct Survey {
  std::vector<double> radii, heights;  // m from the hub axis, m above ground
  std::vector<std::vector<double>> mean, peak;  // [radius][height], m/s
  double inflow = 0;                             // time-mean disk inflow, rotor 0, m/s

  // Largest time-mean speed on the column (m/s) and its height (m).
  double u_max(size_t r, double* at = nullptr) const {
    size_t best = 0;
    for (size_t h = 0; h < heights.size(); ++h)
      if (mean[r][h] > mean[r][best]) best = h;
    if (at) *at = heights[best];
    return mean[r][best];
  }
  // Height above the peak where the time-mean speed falls to half of it (m),
  // interpolated between samples.
  double z_half(size_t r) const {
    double at = 0;
    const double m = u_max(r, &at);
    for (size_t h = 1; h < heights.size(); ++h)
      if (heights[h] > at && mean[r][h] < 0.5 * m) {
        const double a = mean[r][h - 1], b = mean[r][h];
        return heights[h - 1] + (a - 0.5 * m) / (a - b) * (heights[h] - heights[h - 1]);
      }
    return std::nan("");
  }
};

Survey survey(const AircraftSpec& a, double mass, double hub_over_R, const WakeOptions& o,
              const std::vector<double>& radii_over_R, double seconds = 6.0, double from = 3.0) {
  FreeWake wake(a, mass, Atmosphere{}, o, Wind{});
  const AircraftState s = hover_state(a, hub_over_R);
  wake.reset(s, s.position.z(), 0.0);
  const double R = a.rotors[0].radius;
  Survey out;
  for (double r : radii_over_R) out.radii.push_back(r * R);
  // 5 cm to 1.2 R, 8 % apart: the jet's inner layer and its thickness.
  for (double h = 0.05; h <= 1.2 * R; h *= 1.08) out.heights.push_back(h);
  // Nine azimuths: their mean removes every mode of the wall jet's gusts
  // exactly (no azimuthal number round(N_b 2^(q/4)) 2^p is a multiple of
  // 9), so the time mean over a few seconds is the mean flow's.
  const int azimuths = 9;
  std::vector<Eigen::Vector3d> points, u;
  std::vector<Eigen::Vector2d> directions;
  const Eigen::Vector3d c = wake.hub(0);
  for (double r : out.radii)
    for (double h : out.heights)
      for (int k = 0; k < azimuths; ++k) {
        const double az = 2 * std::numbers::pi * (k + 0.5) / azimuths;
        const Eigen::Vector2d d(std::sin(az), std::cos(az));
        points.emplace_back(c.x() + r * d.x(), c.y() + r * d.y(), h);
        directions.push_back(d);
      }
  std::vector<double> sum(points.size(), 0.0), peak(points.size(), -1e9);
  u.resize(points.size());
  int n = 0;
  double inflow = 0;
  run_hover(wake, s, seconds, from, 1, [&] {
    wake.velocity(points, u);
    for (size_t k = 0; k < points.size(); ++k) {
      const double v = u[k].head<2>().dot(directions[k]);
      sum[k] += v;
      peak[k] = std::max(peak[k], v);
    }
    inflow += disk_mean_inflow(wake, 0);
    ++n;
  });
  out.inflow = inflow / n;
  size_t k = 0;
  out.mean.assign(out.radii.size(), std::vector<double>(out.heights.size(), 0.0));
  out.peak = out.mean;
  for (size_t r = 0; r < out.radii.size(); ++r)
    for (size_t h = 0; h < out.heights.size(); ++h)
      for (int a2 = 0; a2 < azimuths; ++a2, ++k) {
        out.mean[r][h] += sum[k] / n / azimuths;
        out.peak[r][h] += peak[k] / azimuths;
      }
  return out;
}

// Least-squares slope of log y against log x.
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    mx += std::log(x[i]) / x.size();
    my += std::log(y[i]) / x.size();
  }
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += std::pow(std::log(x[i]) - mx, 2);
  }
  return sxy / sxx;
}

// Decay and thickening at r/R = 2-5, the profile at 3 R, for one hover.
void expect_wall_jet_laws(const char* name, double mass, double hub_over_R) {
  const AircraftSpec a = preset(name);
  const double R = a.rotors[0].radius;
  const Survey s = survey(a, mass, hub_over_R, WakeOptions{}, {2, 3, 4, 5});
  std::vector<double> r, u, zh;
  for (size_t i = 0; i < s.radii.size(); ++i) {
    r.push_back(s.radii[i]);
    u.push_back(s.u_max(i));
    zh.push_back(s.z_half(i));
    std::printf("%s z/R %.2f: r/R %.0f U_max %.2f m/s, z_1/2 %.2f m\n", name, hub_over_R,
                s.radii[i] / R, u.back(), zh.back());
  }
  const double n = -log_slope(r, u), thickening = log_slope(r, zh);
  std::printf("%s z/R %.2f: U_max ~ r^-%.3f, z_1/2 ~ r^%.3f\n", name, hub_over_R, n, thickening);
  // Radial wall jets, model rotors and full-scale surveys: n = 1.0-1.2
  // beyond about 1.5-2 R, z_1/2 ~ r^(0.9-1.0) (docs/model.md, Far wake).
  EXPECT_GE(n, 1.0);
  EXPECT_LE(n, 1.25);
  EXPECT_GE(thickening, 0.8);
  EXPECT_LE(thickening, 1.2);

  // The profile at 3 R: the peak a little above the ground, slower toward
  // the ground below it, Glauert's shape (Verhoff's fit) above it.
  double at = 0;
  const double peak = s.u_max(1, &at), half = s.z_half(1);
  EXPECT_GE(at, 0.05 * half);
  EXPECT_LE(at, 0.3 * half);
  for (size_t h = 0; h + 1 < s.heights.size() && s.heights[h + 1] <= at; ++h)
    EXPECT_LT(s.mean[1][h], s.mean[1][h + 1]) << "the speed must fall toward the ground";
  EXPECT_LT(s.mean[1][0], 0.95 * peak);
  double worst = 0;
  for (size_t h = 0; h < s.heights.size(); ++h)
    if (s.heights[h] > at && s.heights[h] < 3 * half)
      worst = std::max(worst, std::abs(s.mean[1][h] / peak - wall_jet_profile(s.heights[h] / half)));
  std::printf("%s z/R %.2f: 3 R profile peak at %.2f z_1/2, worst departure from Glauert %.3f U_max\n",
              name, hub_over_R, at / half, worst);
  EXPECT_LT(worst, 0.15);
}

TEST(Outwash, DecaysAndThickensLikeAWallJetUh60mAtOneRadius) {
  expect_wall_jet_laws("UH-60M", kMassUh60, 1.0);
}
TEST(Outwash, DecaysAndThickensLikeAWallJetUh60mAtOneAndAHalfRadii) {
  expect_wall_jet_laws("UH-60M", kMassUh60, 1.5);
}
TEST(Outwash, DecaysAndThickensLikeAWallJetBell407) {
  expect_wall_jet_laws("Bell-407", 5000 * kLbToKg, 1.0);
}

TEST(Outwash, FarDynamicPressureFollowsThrustNotDiskLoading) {
  // Two single rotors of equal thrust, radius R and 1.3 R, same tip speed
  // and solidity, hubs at z/R = 1: NASA's 1961 surveys found the far
  // outwash dynamic pressure a function of thrust alone.
  AircraftSpec small = preset("UH-60M");
  AircraftSpec large = small;
  RotorSpec& r = large.rotors[0];
  r.radius *= 1.3;
  r.rpm /= 1.3;
  r.chord *= 1.3;
  r.hub_body *= 1.3;
  const double Rl = r.radius, Rs = small.rotors[0].radius;
  const double ratio = Rl / Rs;
  const Survey s = survey(small, kMassUh60, 1.0, WakeOptions{}, {1.5, 4.0 * ratio});
  const Survey l = survey(large, kMassUh60, 1.0, WakeOptions{}, {1.5 / ratio, 4.0});
  const double q_small = std::pow(s.u_max(1), 2), q_large = std::pow(l.u_max(1), 2);
  const double near_small = std::pow(s.u_max(0), 2), near_large = std::pow(l.u_max(0), 2);
  std::printf("equal thrust, R and 1.3 R: q_max at 4 R_large %.1f / %.1f Pa (ratio %.3f); "
              "at 1.5 R_small %.1f / %.1f Pa (ratio %.3f)\n",
              0.5 * 1.225 * q_small, 0.5 * 1.225 * q_large, q_small / q_large,
              0.5 * 1.225 * near_small, 0.5 * 1.225 * near_large, near_small / near_large);
  EXPECT_NEAR(q_small / q_large, 1.0, 0.15);
  // Near the smaller, more heavily loaded disk the slipstream is faster:
  // the test can tell disk loading from thrust.
  EXPECT_GT(near_small / near_large, 1.15);
}

// Peak over two revolutions against the time mean of the radial outwash at
// z = 1 m, azimuth-averaged, at r/R 1.5, 2, 3, 4, after the wake has settled.
std::vector<double> gust_factors(const WakeOptions& o) {
  const AircraftSpec a = preset("UH-60M");
  const double R = a.rotors[0].radius;
  const double rev = 60.0 / a.rotors[0].rpm;
  const Survey s = survey(a, kMassUh60, 1.0, o, {1.5, 2, 3, 4}, 4.0 + 2 * rev, 4.0);
  size_t h1 = 0;
  for (size_t h = 0; h < s.heights.size(); ++h)
    if (std::abs(s.heights[h] - 1.0) < std::abs(s.heights[h1] - 1.0)) h1 = h;
  std::vector<double> out;
  for (size_t i = 0; i < s.radii.size(); ++i) {
    out.push_back(s.peak[i][h1] / s.mean[i][h1]);
    std::printf("gusts %.2f, octaves %.0f: z = %.2f m, r/R %.1f: peak/mean %.3f\n", o.gust_intensity,
                o.gust_octaves, s.heights[h1], s.radii[i] / R, out.back());
  }
  return out;
}

TEST(Outwash, IsGustyOutToTheFarJet) {
  // Tip-vortex passage makes the outwash gusty where the free vortices run
  // (1.5 R); past the hand-off the wall jet's own gusts carry it on
  // (docs/model.md, Far wake: gusts). Asked of real outwash: >= 1.15 at
  // 2 R, at both ends of the intensity wall jets show (0.15-0.25).
  for (double intensity : {0.15, kGustIntensity, 0.25}) {
    WakeOptions o;
    o.gust_intensity = intensity;
    const std::vector<double> g = gust_factors(o);
    EXPECT_GE(g[0], 1.1);
    EXPECT_GE(g[1], 1.15) << intensity;
    EXPECT_GE(g[2], 1.05) << intensity;
  }
  // Without them the jet is steady past the blend.
  WakeOptions o;
  o.gust_intensity = 0;
  const std::vector<double> g = gust_factors(o);
  EXPECT_LT(g[2], 1.01);
}

TEST(Outwash, GustsAreConvergedInTheirBandwidth) {
  // An octave more of the spectrum each side (13% more of its variance):
  // the peak over two revolutions at 2-4 R moves by less than 3% of the mean.
  WakeOptions o;
  const std::vector<double> base = gust_factors(o);
  o.gust_octaves += 1.0;
  const std::vector<double> wide = gust_factors(o);
  for (size_t i = 1; i < base.size(); ++i) EXPECT_NEAR(wide[i], base[i], 0.03) << i;
}

// 1.5x refinements of every numerical knob change U_max at 2-5 R and the
// disk inflow by less than 3%, at z/R = 1 and (for the wake's age, which
// depends on the height) z/R = 2. U_max at 1.5 R, in the blend where the
// free wake still counts, is reported beside them.
void expect_converged(double hub_over_R, bool all_knobs) {
  const AircraftSpec a = preset("UH-60M");
  const std::vector<double> radii = {1.5, 2, 3, 4, 5};
  const Survey base = survey(a, kMassUh60, hub_over_R, WakeOptions{}, radii);
  auto compare = [&](const char* what, const WakeOptions& o) {
    const Survey s = survey(a, kMassUh60, hub_over_R, o, radii);
    double worst = std::abs(s.inflow / base.inflow - 1);
    std::printf("z/R %.0f, %s: inflow %+.2f%%", hub_over_R, what, 100 * (s.inflow / base.inflow - 1));
    for (size_t i = 0; i < radii.size(); ++i) {
      const double d = s.u_max(i) / base.u_max(i) - 1;
      std::printf(", %.1f R %+.2f%%", radii[i], 100 * d);
      if (radii[i] >= 2.0) worst = std::max(worst, std::abs(d));
    }
    std::printf("\n");
    EXPECT_LT(worst, 0.03) << what;
  };
  WakeOptions o;
  o.age_revolutions *= 1.5;
  compare("age x 1.5", o);
  // The old wake at 2 delta-psi: from 1.5x later, and never.
  o = WakeOptions{};
  o.coarsen_revolutions *= 1.5;
  compare("coarsened 1.5x later", o);
  o.coarsen_revolutions = 0;
  compare("never coarsened", o);
  if (!all_knobs) return;
  o = WakeOptions{};
  o.dpsi_rad = WakeOptions{}.dpsi_rad / 1.5;
  compare("dpsi / 1.5", o);
  o = WakeOptions{};
  o.box_radius *= 1.5;
  o.box_above *= 1.5;
  compare("box x 1.5", o);
  o = WakeOptions{};
  o.handoff_width /= 1.5;
  compare("hand-off width / 1.5", o);
}

TEST(Outwash, DefaultsAreConvergedAtOneRadius) { expect_converged(1.0, true); }
TEST(Outwash, WakeAgeIsConvergedAtTwoRadii) { expect_converged(2.0, false); }

TEST(Outwash, InducedPowerInGroundEffectBetweenCheesemanBennettAndHayden) {
  // At constant thrust the induced power is T v, so P_IGE/P_OGE (induced)
  // is v_IGE / v_OGE. Cheeseman & Bennett (1957): 1 - (R/4z)^2. Hayden
  // (1976) fitted total power from flight data, 1/(0.9926 + 0.03794 (2R/z)^2);
  // its induced part, with the profile power P0 = rho A V_tip^3 sigma Cd0 / 8
  // unchanged in ground effect, is (P_H (P_i + P0) - P0) / P_i with the
  // OGE induced power P_i = T v_OGE.
  const AircraftSpec a = preset("UH-60M");
  const RotorSpec& r = a.rotors[0];
  const double thrust = kMassUh60 * kGravity, rho = 1.225;
  const double sigma = r.blades * r.chord / (std::numbers::pi * r.radius);
  const double cd0 = 0.01;  // mean blade profile drag coefficient (Leishman, Principles, ch. 2)
  const double p0 = rho * r.disk_area() * std::pow(r.tip_speed(), 3) * sigma * cd0 / 8;
  auto inflow = [&](double z) {
    FreeWake wake(a, kMassUh60, Atmosphere{}, WakeOptions{}, Wind{});
    const AircraftState s = hover_state(a, z);
    wake.reset(s, s.position.z(), 0.0);
    double sum = 0;
    int n = 0;
    run_hover(wake, s, 5.0, 3.0, 3, [&] {
      sum += disk_mean_inflow(wake, 0);
      ++n;
    });
    return sum / n;
  };
  const double oge = inflow(6.0);
  const double pi_oge = thrust * oge;
  for (double z : {0.5, 1.0, 1.5, 2.0}) {
    const double ours = inflow(z) / oge;
    const double cb = 1 - std::pow(1 / (4 * z), 2);
    const double hayden_total = 1 / (0.9926 + 0.03794 * std::pow(2 / z, 2));
    const double hayden = (hayden_total * (pi_oge + p0) - p0) / pi_oge;
    std::printf("z/R %.1f: induced P_IGE/P_OGE ours %.3f, Cheeseman-Bennett %.3f, Hayden %.3f "
                "(total %.3f, P0/P_i %.2f)\n",
                z, ours, cb, hayden, hayden_total, p0 / pi_oge);
    const bool between = ours >= std::min(cb, hayden) && ours <= std::max(cb, hayden);
    const bool near = std::abs(ours / cb - 1) <= 0.05 || std::abs(ours / hayden - 1) <= 0.05;
    EXPECT_TRUE(between || near) << "z/R " << z;
  }
}

}  // namespace
}  // namespace brownout::physics
