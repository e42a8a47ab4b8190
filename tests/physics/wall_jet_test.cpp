// The far wall jet on its own (physics/wall_jet.h): Verhoff's profile, the
// momentum it carries, continuity, and the far-field laws that follow.
#include "physics/wall_jet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace brownout::physics {
namespace {

constexpr double kRho = 1.225, kNu = 1.48e-5;

// The profile is read from a table (linear between points 1e-3 apart in
// eta, evaluated exactly near the wall): within 1e-5 of Verhoff's formula
// everywhere, at points off the table's grid.
TEST(WallJet, TheTabulatedProfileIsVerhoffsWithin1e5) {
  double worst = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double eta = 12.5 * i / 200000.0 + 3.1e-5;
    const double exact = 1.48 * std::pow(eta, 1.0 / 7.0) * std::erfc(0.68 * eta);
    worst = std::max(worst, std::abs(wall_jet_profile(eta) - exact));
  }
  std::printf("tabulated wall-jet profile: worst error %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(wall_jet_profile(0.0), 0.0);
  EXPECT_EQ(wall_jet_profile(-1.0), 0.0);
  // Near the wall, below the table, it is the formula itself (its erfc
  // summed as a series there): to 1e-14, relative.
  double worst_near = 0;
  for (int i = 1; i <= 10000; ++i) {
    const double eta = 0.05 * i / 10000.0;
    const double exact = 1.48 * std::pow(eta, 1.0 / 7.0) * std::erfc(0.68 * eta);
    worst_near = std::max(worst_near, std::abs(wall_jet_profile(eta) / exact - 1.0));
  }
  EXPECT_LT(worst_near, 1e-14);
}

TEST(WallJetProfile, PeaksNearTheWallAndHalvesAtTheHalfHeight) {
  // Verhoff's fit: zero at the wall, 1 at its peak, 0.5 at eta = 1 (the
  // definition of z_1/2) within the fit's rounding.
  EXPECT_EQ(wall_jet_profile(0.0), 0.0);
  EXPECT_NEAR(wall_jet_profile(1.0), 0.5, 0.005);
  const double peak = wall_jet_peak_eta();
  EXPECT_GT(peak, 0.1);
  EXPECT_LT(peak, 0.25);
  EXPECT_NEAR(wall_jet_profile(peak), 1.0, 0.01);
  // Integrals against a fine midpoint sum done here.
  double i1 = 0, i2 = 0;
  const double d = 1e-5;
  for (double eta = 0.5 * d; eta < 12.0; eta += d) {
    i1 += wall_jet_profile(eta) * d;
    i2 += std::pow(wall_jet_profile(eta), 2) * d;
  }
  // The tables' trapezoid rule on a 1e-3 grid: good to a few 1e-4.
  EXPECT_NEAR(wall_jet_profile_i1(), i1, 3e-4 * i1);
  EXPECT_NEAR(wall_jet_profile_i2(), i2, 3e-4 * i2);
}

TEST(WallJet, CarriesTheThrustsMomentumAndTheSlipstreamsVolumeAtTheHandoff) {
  // UH-60M: 22,000 lb, R = 8.18 m.
  const double thrust = 22000 * 0.45359237 * 9.80665, area = std::numbers::pi * 8.18 * 8.18;
  const double rh = 1.5 * 8.18;
  const WallJet jet = make_wall_jet(thrust, area, kRho, kNu, {0, 0}, rh, 1.0);
  // Integrate rho u^2 and u over a column at r_h: M = T, Q = A v_i.
  double momentum = 0, volume = 0;
  const double dz = 1e-3;
  for (double z = 0.5 * dz; z < 40.0; z += dz) {
    const Eigen::Vector3d u = jet.velocity({rh, 0, z});
    momentum += kRho * u.x() * u.x() * dz;
    volume += u.x() * dz;
  }
  momentum *= 2 * std::numbers::pi * rh;
  volume *= 2 * std::numbers::pi * rh;
  const double vi = std::sqrt(thrust / (2 * kRho * area));
  EXPECT_NEAR(momentum / thrust, 1.0, 0.01);
  EXPECT_NEAR(volume / (area * vi), 1.0, 0.01);
  EXPECT_NEAR(jet.velocity({rh, 0, 0.0}).norm(), 0.0, 1e-12);  // no slip at the wall
}

// Past the hand-off the peak speed is the momentum integral's,
// U_m = sqrt(m_h (z_1/2 / z_1/2(r_h))^-k / (r z_1/2 I2)), out to 50 r_h
// (the friction factor is summed as a short series: within 1e-9 here).
TEST(WallJet, ThePeakSpeedFollowsTheFrictionLawAtEveryDistance) {
  const double thrust = 22000 * 0.45359237 * 9.80665, area = std::numbers::pi * 8.18 * 8.18;
  const double rh = 1.5 * 8.18;
  const WallJet jet = make_wall_jet(thrust, area, kRho, kNu, {0, 0}, rh, 1.0);
  ASSERT_GT(jet.friction_exponent, 0.01);
  for (double r = rh; r <= 50 * rh; r *= 1.1) {
    const double h = jet.half_height(r);
    const double m = jet.momentum * std::pow(h / jet.thickness, -jet.friction_exponent);
    const double expected = std::sqrt(m / (r * h * wall_jet_profile_i2()));
    EXPECT_NEAR(jet.peak_speed(r) / expected, 1.0, 1e-9) << "r = " << r << " m";
  }
}

TEST(WallJet, IsDivergenceFree) {
  const WallJet jet = make_wall_jet(1e5, 210.0, kRho, kNu, {3, -2}, 12.0, 1.0);
  // div u = (1/r) d(r u_r)/dr + dw/dz, by central differences at points in
  // and above the jet (1 cm steps: the profile integral is tabulated on a
  // 1e-3 grid in eta, finer steps see its cells), to 1% of u_r / r: inside
  // the hand-off radius (12 m, no wall friction yet) and past it.
  for (double r : {5.0, 9.0, 14.0, 20.0, 35.0})
    for (double z : {0.3, 1.0, 2.5}) {
      const double h = 1e-2;
      auto ur = [&](double rr, double zz) { return jet.velocity({3 + rr, -2, zz}).x(); };
      auto w = [&](double rr, double zz) { return jet.velocity({3 + rr, -2, zz}).z(); };
      const double div = ((r + h) * ur(r + h, z) - (r - h) * ur(r - h, z)) / (2 * h * r) +
                         (w(r, z + h) - w(r, z - h)) / (2 * h);
      // Each term is of the order of u_r / r.
      EXPECT_LT(std::abs(div), 0.01 * ur(r, z) / r) << "r " << r << " z " << z;
    }
}

TEST(WallJet, FarFieldDynamicPressureDependsOnThrustNotDiskLoading) {
  // Equal thrust, radius R and 1.6 R: far out q_max agrees within a few
  // percent; twice the thrust doubles it.
  const double thrust = 1e5;
  const double r1 = 8.0, r2 = 1.6 * r1;
  const WallJet a = make_wall_jet(thrust, std::numbers::pi * r1 * r1, kRho, kNu, {0, 0}, 1.5 * r1, 1.0);
  const WallJet b = make_wall_jet(thrust, std::numbers::pi * r2 * r2, kRho, kNu, {0, 0}, 1.5 * r2, 1.0);
  const WallJet c = make_wall_jet(2 * thrust, std::numbers::pi * r1 * r1, kRho, kNu, {0, 0}, 1.5 * r1, 1.0);
  const double far = 12 * r2;
  const double qa = std::pow(a.peak_speed(far), 2), qb = std::pow(b.peak_speed(far), 2);
  EXPECT_NEAR(qb / qa, 1.0, 0.05);
  // ... while near the rotor the smaller disk's jet is faster (disk loading).
  EXPECT_GT(a.peak_speed(1.5 * r1), 1.2 * b.peak_speed(1.5 * r2));
  EXPECT_NEAR(std::pow(c.peak_speed(far), 2) / qa, 2.0, 0.1);
}

// The UH-60M's jet (22,000 lb, R = 8.18 m, 4 blades at 258 rpm) with its
// gusts at time t.
WallJet gusty_uh60m(double t, double intensity = kGustIntensity) {
  const double thrust = 22000 * 0.45359237 * 9.80665, area = std::numbers::pi * 8.18 * 8.18;
  WallJet jet = make_wall_jet(thrust, area, kRho, kNu, {0, 0}, 1.5 * 8.18, 1.0);
  jet.gusts = make_wall_jet_gusts(intensity, 4, 258.0 * 2 * std::numbers::pi / 60.0, 7);
  jet.gusts.set_time(t);
  return jet;
}

TEST(WallJetGusts, TravelTimeIsTheIntegralOfTheSlowness) {
  const WallJet jet = gusty_uh60m(0.0);
  const double rh = jet.handoff_radius;
  EXPECT_NEAR(jet.travel_time(rh), 0.0, 1e-12);
  // Central differences of the closed form against the slowness, both
  // sides of where z_1/2 stops being held (r_h - z_1/2(r_h) / (2 beta)).
  for (double r = 0.3 * rh; r < 10 * rh; r *= 1.07) {
    const double d = 1e-4 * r;
    const double numeric = (jet.travel_time(r + d) - jet.travel_time(r - d)) / (2 * d);
    EXPECT_NEAR(numeric / jet.travel_slowness(r), 1.0, 1e-6) << "r " << r;
  }
  // It is the time at the momentum-weighted speed (I2 / I1) U_m.
  const double r = 3 * 8.18;
  EXPECT_NEAR(jet.travel_slowness(r) * wall_jet_profile_i2() / wall_jet_profile_i1() * jet.peak_speed(r), 1.0,
              0.03);
}

TEST(WallJetGusts, AreDivergenceFreeAndZeroAtTheGround) {
  for (double t : {0.0, 0.37, 5.1}) {
    const WallJet jet = gusty_uh60m(t);
    const WallJet steady = gusty_uh60m(t, 0.0);
    for (double r : {9.0, 14.0, 20.0, 35.0, 60.0})
      for (double az : {0.3, 2.0, 4.4})
        for (double z : {0.3, 1.0, 2.5, 6.0}) {
          const Eigen::Vector2d e(std::cos(az), std::sin(az));
          const double h = 1e-3;
          auto at = [&](double rr, double zz) { return jet.velocity(Eigen::Vector3d(rr * e.x(), rr * e.y(), zz)); };
          auto ur = [&](double rr, double zz) { return at(rr, zz).head<2>().dot(e); };
          const double div = ((r + h) * ur(r + h, z) - (r - h) * ur(r - h, z)) / (2 * h * r) +
                             (at(r, z + h).z() - at(r, z - h).z()) / (2 * h);
          const double scale = steady.peak_speed(r) / r + std::abs(ur(r, z)) / r;
          EXPECT_LT(std::abs(div), 0.01 * scale) << "t " << t << " r " << r << " az " << az << " z " << z;
          // Radial with the jet: no swirl.
          EXPECT_NEAR(at(r, z).head<2>().dot(Eigen::Vector2d(-e.y(), e.x())), 0.0, 1e-9);
        }
    EXPECT_NEAR(jet.velocity({20.0, 3.0, 0.0}).norm(), 0.0, 1e-12);
  }
}

// Sampled at 30 Hz over 60 s, at 8 azimuths: the time mean is the steady
// jet's; the RMS in the lower jet is the intensity times the local mean, at
// every distance (the gusts are self-similar with the jet), from both ends
// of the range wall jets show; they die out above it.
TEST(WallJetGusts, KeepTheMeanAndCarryTheIntensityAtEveryDistance) {
  // The rms share of F_u(k) ~ (1 + x^2)^(-5/6), x = 1.339 k L, that modes
  // within kGustOctaves of k F_u's peak (x = sqrt(3/2)) carry, tapered by
  // smoothstep to 0 an octave further: summed here in log x.
  double all = 0, kept = 0;
  for (double lx = -20; lx < 20; lx += 1e-4) {
    const double x = std::exp(lx), w = x * std::pow(1 + x * x, -5.0 / 6.0);
    const double t = std::clamp(std::abs(std::log2(x / std::sqrt(1.5))) - kGustOctaves, 0.0, 1.0);
    const double taper = 1 - t * t * (3 - 2 * t);
    all += w;
    kept += w * taper * taper;
  }
  const double carried = std::sqrt(kept / all);
  std::printf("modes carry %.3f of the spectrum's rms\n", carried);
  for (double intensity : {0.15, 0.25}) {
    for (double r_over_R : {2.0, 3.0, 5.0, 8.0}) {
      const double r = r_over_R * 8.18;
      const WallJet steady = gusty_uh60m(0, 0.0);
      const double h = steady.half_height(r);
      for (double eta : {0.17, 0.6, 3.0}) {
        double sum = 0, sq = 0;
        int n = 0;
        const double mean = steady.velocity({r, 0, eta * h}).x();
        for (int i = 0; i < 1800; ++i) {
          const WallJet jet = gusty_uh60m(i / 30.0, intensity);
          for (int a = 0; a < 8; ++a) {
            const double az = 2 * std::numbers::pi * (a + 0.5) / 8;
            const Eigen::Vector2d e(std::cos(az), std::sin(az));
            const double u = jet.velocity(Eigen::Vector3d(r * e.x(), r * e.y(), eta * h)).head<2>().dot(e);
            sum += u;
            sq += u * u;
            ++n;
          }
        }
        const double m = sum / n, rms = std::sqrt(std::max(sq / n - m * m, 0.0));
        std::printf("I %.2f r/R %.0f eta %.2f: mean/steady %.4f, u'_rms / U %.3f\n", intensity, r_over_R, eta,
                    m / mean, rms / mean);
        if (eta < 1) {
          EXPECT_NEAR(m / mean, 1.0, 0.02);
          // The share of the von Karman variance the modes carry, within
          // the half-octave ladder's sampling of the spectrum.
          EXPECT_NEAR(rms / mean / intensity, carried, 0.05);
        } else {
          EXPECT_LT(rms, 0.5 * intensity * steady.peak_speed(r));
        }
      }
    }
  }
}

TEST(WallJet, NoStrengthNoJet) {
  const WallJet jet = make_wall_jet(1e5, 210.0, kRho, kNu, {0, 0}, 12.0, 0.0);
  EXPECT_EQ(jet.velocity({20, 0, 1}).norm(), 0.0);
}

}  // namespace
}  // namespace brownout::physics
