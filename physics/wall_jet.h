#pragma once
// The far wake in ground effect: a turbulent radial wall jet whose momentum
// flux is the rotor's thrust (docs/model.md, Far wake).
//
// An inviscid tip-vortex wake with ground images runs out along the ground
// without losing strength: its reach is set by where its markers are cut.
// Real outwash is a turbulent wall jet that mixes, thickens and slows: past
// the hand-off radius the tip vortices give way to it. The jet is the
// momentum-integral solution of a radial wall jet:
//   - at the hand-off radius r_h it carries the slipstream's momentum flux
//     M = T (momentum theory: the ground turns the slipstream; the force on
//     the ground is the thrust) and volume flux Q = A v_i;
//   - its half-velocity height grows linearly, z_1/2 = delta_h + beta (r - r_h);
//   - wall friction (Bradshaw & Gee) slowly removes momentum;
//   - the profile across it is Verhoff's fit to Glauert's wall jet,
//     u / U_m = 1.48 eta^(1/7) [1 - erf(0.68 eta)], eta = z / z_1/2;
//   - the vertical velocity follows from continuity.
// Far from the rotor U_m^2 ~ T / (rho r^2): the dynamic pressure depends on
// the thrust, not on the disk loading (NASA 1961 full-scale surveys).

#include <Eigen/Dense>
#include <array>
#include <cstdint>

namespace brownout::physics {

// Verhoff (1963) wall-jet profile u / U_m at eta = z / z_1/2 (0 at the wall,
// 1 at eta = 0.17, 0.5 at eta = 1), and its integral from 0 to eta.
double wall_jet_profile(double eta);
double wall_jet_profile_integral(double eta);
// Integrals over the whole jet: I1 = int f, I2 = int f^2 (d eta, 0 to infinity).
double wall_jet_profile_i1();
double wall_jet_profile_i2();
// Where the profile peaks (eta = z / z_1/2).
double wall_jet_peak_eta();

// Radial wall-jet spread rate d z_1/2 / dr. Impinging-jet radial wall jets
// grow at 0.075-0.09 (Poreh, Tsuei & Cermak 1967; Launder & Rodi 1983);
// plane wall jets at 0.073.
inline constexpr double kWallJetSpreadRate = 0.08;

// The jet's gusts (docs/model.md, Far wake: gusts): travelling modes of a
// divergence-free stream function whose energy follows the von Karman
// longitudinal spectrum, integral scale z_1/2, convected at the jet's
// momentum-weighted speed. A fixed ladder of frequencies, half an octave
// apart from the blade-passage frequency down, so that no phase jumps when
// the jet's strength or thrust changes.
inline constexpr int kGustModes = 32;  // 16 octaves below the blade passage: the band is whole out to ~40 R
inline constexpr double kGustIntensity = 0.2;  // u'_rms / U in the lower jet (wall jets: 0.15-0.25)
// The band of the spectrum the modes span: within this many octaves of
// its peak in full, tapered to nothing one octave further. A numerical
// cut-off: one octave more changes the outwash's peak over two revolutions
// at 2-4 R by < 3% of its mean (tests/physics/outwash_test.cpp).
inline constexpr double kGustOctaves = 3.0;

struct WallJetGusts {
  double intensity = 0;       // u'_rms / U below z_1/2; 0: a steady jet
  double top_frequency = 0;   // rad/s: the ladder's first mode, N_b Omega
  double octaves = kGustOctaves;  // the band about the spectrum's peak
  std::array<double, kGustModes> frequency{};  // rad/s, each mode's: top_frequency 2^(-j/2)
  std::array<double, kGustModes> phase{};  // rad, each mode's, from the seed
  std::array<int, kGustModes> azimuthal{};  // each mode's azimuthal wavenumber; m_{j+4} = 2 m_j
  // e^(i (phase_j - omega_j t)) at the time t last set: what of each
  // mode's phase is the same at every point.
  std::array<double, kGustModes> cos_now{}, sin_now{};

  void set_time(double t);
};

// The gusts of a rotor with `blades` blades at `omega` rad/s, phases from
// `seed` (SplitMix64: the same on every machine), at time 0.
WallJetGusts make_wall_jet_gusts(double intensity, int blades, double omega, uint64_t seed,
                                 double octaves = kGustOctaves);

struct WallJet {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // ground point below the hub, m
  double strength = 0;        // fraction of the thrust's momentum the jet carries (0-1)
  double momentum = 0;        // m_h = M / (2 pi rho) at r_h: r U_m^2 z_1/2 I2, m^4/s^2
  double handoff_radius = 0;  // r_h, m
  double thickness = 0;       // z_1/2 at r_h, m
  double friction_exponent = 0;  // k: m(r) = m_h (z_1/2 / z_1/2(r_h))^-k
  WallJetGusts gusts;            // none unless set
  // int sqrt(r z_1/2) dr's pieces, set with the jet: where z_1/2 stops
  // being held (m), the integral's closed form there and at r_h.
  double travel_rc = 0, travel_at_rc = 0, travel_at_rh = 0;
  double travel_scale = 0;  // sqrt(I2 / m_h) I1 / I2: the slowness is sqrt(r z_1/2) times it

  // Time (s) a gust takes from the hand-off to radius r (m), convected at
  // the momentum-weighted speed (I2 / I1) U_m of the jet without wall
  // friction (which changes it by < 3% inside 10 R); negative inside r_h.
  double travel_time(double r) const;
  // d travel_time / dr (s/m): 1 / the convection speed.
  double travel_slowness(double r) const;

  // Half-velocity height z_1/2 (m) and peak speed U_m (m/s) at radius r (m).
  double half_height(double r) const;
  double peak_speed(double r) const;
  // Velocity (m/s) at a point given relative to the ground (z = height above it).
  Eigen::Vector3d velocity(const Eigen::Vector3d& ground_relative) const;
  // The same, given the point's horizontal offset from the origin, its
  // length (what a caller that has it already need not compute again) and
  // the height z.
  Eigen::Vector3d velocity(const Eigen::Vector2d& offset, double distance, double z) const;

 private:
  double peak_speed(double r, double h, double inv_rh) const;  // at r, h = half_height(r), inv_rh = 1 / (r h)
  // The travel time at r given sqrt(r half_height(r)).
  double travel_time(double r, double root_rh) const;
  // The jet at a point as velocity() finds it: radius and its inverse,
  // eta = z / z_1/2, h = z_1/2 and its inverse, U_m, h' and the friction
  // exponent in force there, the profile f(eta) and its integral F(eta).
  struct Local {
    double r, inv_r, eta, h, inv_h, um, dh, k, f, big_f;
  };
  // The gusts' radial and vertical velocity there, at azimuth (cos, sin) = er.
  Eigen::Vector2d gust(const Eigen::Vector2d& er, const Local& at) const;
};

// The jet of a rotor of thrust `thrust` (N) and disk area `disk_area` (m^2),
// handed off at `handoff_radius` (m) from `origin`, carrying `strength` of
// the thrust's momentum (the fraction of the tip vortices that reached the
// ground there). `rho` (kg/m^3), `nu` (m^2/s).
WallJet make_wall_jet(double thrust, double disk_area, double rho, double nu,
                      const Eigen::Vector2d& origin, double handoff_radius, double strength);

}  // namespace brownout::physics
