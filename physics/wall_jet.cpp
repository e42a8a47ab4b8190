#include "physics/wall_jet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "common/splitmix64.h"
#include "physics/deterministic_math.h"
#include "physics/smoothstep.h"

namespace brownout::physics {

namespace {

// Verhoff (1963): u/U_m = 1.48 eta^(1/7) [1 - erf(0.68 eta)].
double verhoff_profile(double eta) {
  if (eta <= 0) return 0.0;
  // Near the wall (where the table does not reach and clusters settle)
  // erfc by its series, 1 - (2/sqrt(pi)) x (1 - x^2/3 + x^4/10 - x^6/42 +
  // x^8/216), whose next term is below 1e-16 of it for x < 0.05: the
  // deterministic erfc and pow cost 40-80 ns each.
  const double x = 0.68 * eta, x2 = x * x;
  const double erfc_x =
      x < 0.05 ? 1.0 - 2.0 / std::sqrt(std::numbers::pi) * x *
                           (1.0 + x2 * (-1.0 / 3.0 + x2 * (1.0 / 10.0 + x2 * (-1.0 / 42.0 + x2 / 216.0))))
               : dmath::erfc(x);
  return 1.48 * dmath::seventh_root(eta) * erfc_x;
}

// Cumulative integral of the profile on a fine grid, built once: the
// vertical velocity needs int_0^eta f at every evaluation.
struct ProfileTable {
  static constexpr double kStep = 1e-3, kEnd = 12.0;  // f(12) = 1.8e-30: the jet is over
  static constexpr double kPerStep = 1e3;             // 1 / kStep
  // Below this the profile is evaluated, not interpolated: its eta^(1/7)
  // has no bounded second derivative at the wall. Above it linear
  // interpolation errs by at most kStep^2 / 8 max|f''| = 6.2e-6 (at
  // eta = 0.05, f'' = -50: -47 from eta^(1/7), the rest from the erfc).
  static constexpr double kExactBelow = 0.05;
  std::vector<double> cumulative, profile;
  double i1 = 0, i2 = 0, inv_i2 = 0, peak_eta = 0;

  ProfileTable() {
    const size_t n = size_t(kEnd / kStep) + 1;
    cumulative.resize(n);
    profile.resize(n);
    for (size_t k = 0; k < n; ++k) profile[k] = verhoff_profile(k * kStep);
    // First cell exactly: near the wall f ~ 1.48 eta^(1/7), int = 1.295 eta^(8/7).
    cumulative[0] = 0.0;
    cumulative[1] = 1.48 * 7.0 / 8.0 * dmath::pow(kStep, 8.0 / 7.0);
    double sq = 0.5 * kStep * profile[1] * profile[1], best = 0;
    for (size_t k = 2; k < n; ++k) {
      const double a = profile[k - 1], b = profile[k];
      cumulative[k] = cumulative[k - 1] + 0.5 * kStep * (a + b);
      sq += 0.5 * kStep * (a * a + b * b);
      if (b > best) {
        best = b;
        peak_eta = k * kStep;
      }
    }
    i1 = cumulative.back();
    i2 = sq;
    inv_i2 = 1.0 / i2;
  }

  double integral(double eta) const {
    if (!(eta > 0)) return 0.0;
    if (!(eta < kEnd)) return i1;
    return interpolate(cumulative, eta);
  }

  double value(double eta) const {
    if (eta >= kEnd) return 0.0;  // above the jet, f < 2e-30: 0 (a cluster high over a thin jet)
    if (!(eta >= kExactBelow)) return verhoff_profile(eta);  // NaN too
    return interpolate(profile, eta);
  }

  // Linear between grid points, for 0 <= eta < kEnd (the last point is kEnd).
  static double interpolate(const std::vector<double>& at_grid, double eta) {
    const double x = eta * kPerStep;
    const size_t k = std::min(size_t(x), at_grid.size() - 2);
    return at_grid[k] + (x - k) * (at_grid[k + 1] - at_grid[k]);
  }
};

const ProfileTable& table() {
  static const ProfileTable t;
  return t;
}

}  // namespace

double wall_jet_profile(double eta) { return table().value(eta); }
double wall_jet_profile_integral(double eta) { return table().integral(eta); }
double wall_jet_profile_i1() { return table().i1; }
double wall_jet_profile_i2() { return table().i2; }
double wall_jet_peak_eta() { return table().peak_eta; }

double WallJet::half_height(double r) const {
  // Linear growth from the hand-off; inside it (where the jet is only
  // blended in) held at no less than half its hand-off thickness.
  return std::max(0.5 * thickness, thickness + kWallJetSpreadRate * (r - handoff_radius));
}

double WallJet::peak_speed(double r) const {
  if (momentum <= 0) return 0.0;
  r = std::max(r, 0.25 * handoff_radius);
  const double h = half_height(r);
  return peak_speed(r, h, 1.0 / (r * h));
}

namespace {

// e^y for the friction's small exponents: Taylor to y^9 (error below
// |y|^10 / 10! = 2.7e-10 for |y| <= 0.5, against 12 ns for the library's
// exp at every cluster); beyond, the library's.
double exp_small(double y) {
  if (!(std::abs(y) <= 0.5)) return dmath::exp(y);
  double p = 1.0 / 362880.0;  // 1/9!
  for (double c : {1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0})
    p = p * y + c;
  return p;
}

}  // namespace

double WallJet::peak_speed(double r, double h, double inv_rh) const {
  // Momentum lost to wall friction past the hand-off (momentum integral
  // with a constant skin friction coefficient: dm/dr = -c_f m / (2 z_1/2 I2)),
  // m = m_h (h / z_1/2(r_h))^-k, as exp(-k ln(h / z_1/2(r_h))); k is about
  // 0.03, so the exponent is small (0.06 at r = 10 R).
  const double m =
      r > handoff_radius ? momentum * exp_small(-friction_exponent * dmath::log(h / thickness)) : momentum;
  return std::sqrt(m * inv_rh * table().inv_i2);
}

Eigen::Vector3d WallJet::velocity(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d d = p.head<2>() - origin;
  return velocity(d, d.norm(), p.z());
}

Eigen::Vector3d WallJet::velocity(const Eigen::Vector2d& d, double rho, double height) const {
  if (momentum <= 0) return Eigen::Vector3d::Zero();
  // Three divisions (1/rho, 1/r, 1/h) serve most quotients below: this
  // runs at every cluster each step.
  const double z = std::max(height, 0.0);
  const double r = std::max(rho, 0.25 * handoff_radius);
  const double inv_r = 1.0 / r;
  const Eigen::Vector2d er = rho > 1e-9 ? Eigen::Vector2d(d * (1.0 / rho)) : Eigen::Vector2d::Zero();
  const double h = half_height(r);
  const double inv_h = 1.0 / h;
  const double um = peak_speed(r, h, inv_r * inv_h);
  const double eta = z * inv_h;
  const double f = wall_jet_profile(eta);
  const double u = um * f;
  // Continuity in cylindrical coordinates: w(z) = -(1/r) d/dr [r U_m z_1/2 F(eta)],
  // F(eta) = int_0^eta f, eta = z / z_1/2, differentiated in closed form.
  // With h' = d z_1/2 / dr and, from U_m^2 = m / (r z_1/2 I2),
  // U_m'/U_m = (m'/m - 1/r - h'/h) / 2, where m'/m = -k h'/h past the
  // hand-off (the wall friction) and 0 inside it:
  //   d/dr [r U_m h F] = U_m h F (1/2 + r (h'/h) (1 - k) / 2) - r U_m f(eta) eta h'.
  // (h' = 0 where half_height holds z_1/2 at half its hand-off value.)
  const double dh = h > 0.5 * thickness ? kWallJetSpreadRate : 0.0;
  const double k = r > handoff_radius ? friction_exponent : 0.0;
  const double big_f = wall_jet_profile_integral(eta);
  const double dflux = um * h * big_f * (0.5 + 0.5 * r * dh * inv_h * (1.0 - k)) - r * u * eta * dh;
  Eigen::Vector3d out(u * er.x(), u * er.y(), -dflux * inv_r);
  if (gusts.intensity > 0 && um > 0) {
    const Eigen::Vector2d g = gust(er, Local{r, inv_r, eta, h, inv_h, um, dh, k, f, big_f});
    out += Eigen::Vector3d(g.x() * er.x(), g.x() * er.y(), g.y());
  }
  return out;
}

namespace {

// The longitudinal von Karman spectrum's constant: F_u(k) = (2 sigma^2 L / pi)
// / (1 + (1.339 k L)^2)^(5/6) (von Karman 1948; the form of MIL-F-8785C's
// gust model), whose k F_u peaks at 1.339 k L = sqrt(3/2).
constexpr double kVonKarman = 1.339;
constexpr double kVonKarmanPeak = 1.2247448713915890;  // sqrt(3/2)
constexpr double kLn2 = 0.69314718055994531;
// 2^(-j/2), the ladder's frequencies over the first.
const std::array<double, kGustModes>& ladder() {
  static const std::array<double, kGustModes> l = [] {
    std::array<double, kGustModes> a{};
    for (int j = 0; j < kGustModes; ++j) a[j] = std::ldexp(j % 2 ? std::numbers::sqrt2 / 2 : 1.0, -(j / 2));
    return a;
  }();
  return l;
}

// sqrt(x (1 + x^2)^(-5/6)), x = sqrt(3/2) 2^l, the modes' amplitude shape,
// tabulated in l (octaves from the spectrum's peak) 1/64 octave apart over
// +-8 octaves: a mode is half an octave (32 steps) from the next, so every
// mode at a point reads the same fraction of a step. Linear between
// entries, its slope the derivative (so the stream function's r
// derivative is exactly that of what is summed).
struct GustShape {
  static constexpr int kPerOctave = 64, kOctaves = 8;
  std::array<double, 2 * kOctaves * kPerOctave + 1> value{};
  GustShape() {
    for (size_t i = 0; i < value.size(); ++i) {
      const double l = double(int(i) - kOctaves * kPerOctave) / kPerOctave;
      const double x = kVonKarmanPeak * dmath::exp(l * kLn2);
      value[i] = std::sqrt(x * dmath::exp(-5.0 / 6.0 * dmath::log(1.0 + x * x)));
    }
  }
};
const GustShape& gust_shape() {
  static const GustShape g;
  return g;
}

// Complex numbers as (re, im) pairs: std::complex's product calls
// __muldc3 for its NaN rules unless built with -fcx-limited-range.
Eigen::Vector2d complex_product(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return Eigen::Vector2d(a.x() * b.x() - a.y() * b.y(), a.x() * b.y() + a.y() * b.x());
}
Eigen::Vector2d complex_square(const Eigen::Vector2d& a) {
  return Eigen::Vector2d(a.x() * a.x() - a.y() * a.y(), 2.0 * a.x() * a.y());
}

// z^m for m >= 0 by squaring.
Eigen::Vector2d complex_power(Eigen::Vector2d z, int m) {
  Eigen::Vector2d out(1.0, 0.0);
  while (m > 0) {
    if (m & 1) out = complex_product(out, z);
    z = complex_square(z);
    m >>= 1;
  }
  return out;
}

// The friction-free jet's int sqrt(r h(r)) dr where h = beta r + c
// (a table integral: int sqrt(a x^2 + b x) dx), given root = sqrt(r h).
double travel_integral(double r, double c, double root) {
  const double b = kWallJetSpreadRate;
  return (2.0 * b * r + c) * root / (4.0 * b) -
         c * c / (8.0 * b * std::sqrt(b)) * dmath::log(2.0 * b * r + c + 2.0 * std::sqrt(b) * root);
}
double travel_integral(double r, double c) { return travel_integral(r, c, std::sqrt(r * (kWallJetSpreadRate * r + c))); }

}  // namespace

double WallJet::travel_slowness(double r) const {
  // 1 / ((I2 / I1) U_m) with U_m = sqrt(m_h / (r z_1/2 I2)): 0 with no jet.
  r = std::max(r, 0.25 * handoff_radius);
  return std::sqrt(r * half_height(r)) * travel_scale;
}

double WallJet::travel_time(double r) const {
  r = std::max(r, 0.25 * handoff_radius);
  return travel_time(r, std::sqrt(r * half_height(r)));
}

double WallJet::travel_time(double r, double root_rh) const {
  if (momentum <= 0) return 0.0;
  // h = z_1/2 is linear in r down to r_c, where it is held at half its
  // hand-off value: int sqrt(r h) dr in two pieces, from r_h.
  const double integral =
      r >= travel_rc ? travel_integral(r, thickness - kWallJetSpreadRate * handoff_radius, root_rh)
                     : travel_at_rc - 2.0 / 3.0 * std::sqrt(half_height(r)) *
                                          (travel_rc * std::sqrt(travel_rc) - r * std::sqrt(r));
  return (integral - travel_at_rh) * travel_scale;
}

Eigen::Vector2d WallJet::gust(const Eigen::Vector2d& er, const Local& at) const {
  const double intensity = gusts.intensity;
  if (gusts.top_frequency <= 0) return Eigen::Vector2d::Zero();
  const auto [r, inv_r, eta, h, inv_h, um, dh, k, f, big_f] = at;
  // Each mode j travels out at the convection speed: phase
  // omega_j (tau(r) - t) + m_j theta + phi_j, its local wavenumber
  // k_j = omega_j tau'(r); its energy the von Karman spectrum's at k_j with
  // the integral scale L = z_1/2, over the half octave it stands for.
  const double root_rh = std::sqrt(r * h);
  const double slowness = root_rh * travel_scale, tau = travel_time(r, root_rh);
  const double x0 = kVonKarman * gusts.top_frequency * slowness * h;  // 1.339 k_0 L
  const double l0 = dmath::log(x0 / kVonKarmanPeak) / kLn2;  // octaves of mode 0 above the spectrum's peak
  // d l / dr: tau' ~ sqrt(r h), L = h, l = log2 x.
  const double dl = (0.5 * (inv_r + dh * inv_h) + dh * inv_h) / kLn2;
  const double reach = gusts.octaves + 1.0;
  const int lo = std::max(0, int(std::ceil(2.0 * (l0 - reach)))),
            hi = std::min(kGustModes - 1, int(std::floor(2.0 * (l0 + reach))));
  if (lo > hi) return Eigen::Vector2d::Zero();
  // The table's step and fraction for mode 0; mode j is 32 j steps lower.
  const GustShape& shape = gust_shape();
  const double at0 = (l0 + GustShape::kOctaves) * GustShape::kPerOctave;
  const int step0 = int(std::floor(at0));
  const double frac = at0 - step0;
  const double amplitude = intensity * std::sqrt(2.0 * kLn2 / (kVonKarman * std::numbers::pi));
  // e^(i m_j theta): directly for the first four modes, then each the
  // square of the one four before (m_{j+4} = 2 m_j).
  std::array<Eigen::Vector2d, kGustModes> turn;
  for (int j = lo; j <= hi; ++j)
    turn[j] = j < lo + 4 ? complex_power(er, gusts.azimuthal[j]) : complex_square(turn[j - 4]);
  // e^(i omega_j tau): directly for the two slowest, then each the square
  // of the one two after (omega_j = 2 omega_{j+2}).
  std::array<Eigen::Vector2d, kGustModes> wave;
  double sum = 0, dsum = 0;  // S and dS/dr
  for (int j = hi; j >= lo; --j) {
    const double omega = gusts.frequency[j];
    wave[j] = j > hi - 2 ? Eigen::Vector2d(dmath::cos(omega * tau), dmath::sin(omega * tau)) : complex_square(wave[j + 2]);
    // Modes within `octaves` of the peak in full, tapered to 0 an octave
    // further: at 3 octaves, 81% of the spectrum's variance (the rest mostly
    // in eddies shorter than 0.9 z_1/2, which the ground cells do not resolve).
    const double l = l0 - 0.5 * j, t = std::abs(l) - gusts.octaves;
    const double taper = 1.0 - smoothstep(t);
    if (taper <= 0) continue;
    const double dtaper = -smoothstep_slope(t) * (l > 0 ? 1.0 : -1.0);  // d taper / d l
    const int i = step0 - GustShape::kPerOctave / 2 * j;
    if (i < 0 || i + 1 >= int(shape.value.size())) continue;  // beyond +-8 octaves: the taper is 0 there
    const double a = amplitude * (shape.value[i] + frac * (shape.value[i + 1] - shape.value[i]));
    const double da = amplitude * (shape.value[i + 1] - shape.value[i]) * GustShape::kPerOctave;  // d a / d l
    // cos and sin of omega_j tau + m_j theta + (phi_j - omega_j t).
    const Eigen::Vector2d phase =
        complex_product(complex_product(wave[j], turn[j]), Eigen::Vector2d(gusts.cos_now[j], gusts.sin_now[j]));
    const double cphi = phase.x(), sphi = phase.y();
    sum += a * taper * cphi;
    dsum += (da * taper + a * dtaper) * dl * cphi - a * taper * sphi * omega * slowness;
  }
  // Across the jet: psi' = r U_m z_1/2 G(eta) S, G = F(eta) T(eta), the jet's
  // own flux shape up to eta = 1 (the lower jet pulses as a whole, u'/u the
  // same at every height there), tapered to 0 by eta = 4 (the return flow
  // over it). u_r' = (1/r) d psi'/dz, u_z' = -(1/r) d psi'/dr: divergence-free.
  const double s = (eta - 1.0) / 3.0;
  const double te = 1.0 - smoothstep(s), dte = -smoothstep_slope(s) / 3.0;  // d/d eta
  const double g = big_f * te, dg = f * te + big_f * dte;
  // d ln (r U_m h) / dr with U_m'/U_m = (m'/m - 1/r - h'/h) / 2, m'/m = -k h'/h.
  const double p = 0.5 * (inv_r + (1.0 - k) * dh * inv_h);
  return Eigen::Vector2d(um * dg * sum, -um * h * ((p * g - dg * eta * dh * inv_h) * sum + g * dsum));
}

void WallJetGusts::set_time(double t) {
  for (int j = 0; j < kGustModes; ++j) {
    const double b = phase[j] - frequency[j] * t;
    cos_now[j] = dmath::cos(b);
    sin_now[j] = dmath::sin(b);
  }
}

WallJetGusts make_wall_jet_gusts(double intensity, int blades, double omega, uint64_t seed, double octaves) {
  WallJetGusts g;
  g.intensity = intensity;
  g.top_frequency = blades * omega;
  g.octaves = octaves;
  if (!(octaves >= 0 && octaves + 1.0 <= GustShape::kOctaves))
    throw std::invalid_argument("wall-jet gusts: the band must lie within the spectrum's table (0-7 octaves)");
  for (int j = 0; j < kGustModes; ++j) g.frequency[j] = g.top_frequency * ladder()[j];
  // round(N_b 2^(q/4)) 2^p for j = 4p + q: the azimuthal wavenumber doubles
  // every two octaves down the ladder (docs/model.md), exactly, so that
  // each e^(i m theta) is the square of one four modes before.
  constexpr double kQuarter[4] = {1.0, 1.1892071150027210, 1.4142135623730951, 1.6817928305074290};
  SplitMix64 random{seed};
  for (int j = 0; j < kGustModes; ++j) {
    g.phase[j] = 2.0 * std::numbers::pi * random.uniform();
    g.azimuthal[j] = int(std::lround(blades * kQuarter[j % 4])) << (j / 4);
  }
  g.set_time(0.0);
  return g;
}

WallJet make_wall_jet(double thrust, double disk_area, double rho, double nu,
                      const Eigen::Vector2d& origin, double handoff_radius, double strength) {
  WallJet jet;
  jet.origin = origin;
  jet.handoff_radius = handoff_radius;
  jet.strength = std::clamp(strength, 0.0, 1.0);
  if (thrust <= 0 || jet.strength <= 0) return jet;
  const double i1 = wall_jet_profile_i1(), i2 = wall_jet_profile_i2();
  // Momentum theory: the slipstream carries Q = A v_i at 2 v_i, so M = T.
  const double vi = std::sqrt(thrust / (2.0 * rho * disk_area));
  const double q = disk_area * vi;
  // The jet at r_h carries both: Q = 2 pi r_h U_m z_1/2 I1 and
  // M = 2 pi rho r_h U_m^2 z_1/2 I2, so U_m = 2 v_i I1 / I2.
  const double um = 2.0 * vi * i1 / i2;
  jet.thickness = q / (2.0 * std::numbers::pi * handoff_radius * um * i1);
  // Only the part of the wake that reached the ground feeds the jet: its
  // momentum scales with the strength, its thickness stays.
  jet.momentum = jet.strength * thrust / (2.0 * std::numbers::pi * rho);
  // Bradshaw & Gee (1960) wall-jet skin friction, c_f = 0.0315 Re^-0.182 with
  // Re = U_m z_1/2 / nu, taken at the hand-off (it varies as r^0.2 at most).
  const double cf = 0.0315 * dmath::pow(um * jet.thickness / nu, -0.182);
  jet.friction_exponent = cf / (2.0 * kWallJetSpreadRate * i2);
  const double c = jet.thickness - kWallJetSpreadRate * handoff_radius;
  jet.travel_rc = std::max(handoff_radius - 0.5 * jet.thickness / kWallJetSpreadRate, 0.25 * handoff_radius);
  jet.travel_at_rc = travel_integral(jet.travel_rc, c);
  jet.travel_at_rh = travel_integral(handoff_radius, c);
  jet.travel_scale = std::sqrt(i2 / jet.momentum) * i1 / i2;
  return jet;
}

}  // namespace brownout::physics
