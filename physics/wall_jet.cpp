#include "physics/wall_jet.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "physics/deterministic_math.h"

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
  const double u = um * wall_jet_profile(eta);
  // Continuity in cylindrical coordinates: w(z) = -(1/r) d/dr [r U_m z_1/2 F(eta)],
  // F(eta) = int_0^eta f, eta = z / z_1/2, differentiated in closed form.
  // With h' = d z_1/2 / dr and, from U_m^2 = m / (r z_1/2 I2),
  // U_m'/U_m = (m'/m - 1/r - h'/h) / 2, where m'/m = -k h'/h past the
  // hand-off (the wall friction) and 0 inside it:
  //   d/dr [r U_m h F] = U_m h F (1/2 + r (h'/h) (1 - k) / 2) - r U_m f(eta) eta h'.
  // (h' = 0 where half_height holds z_1/2 at half its hand-off value.)
  const double dh = h > 0.5 * thickness ? kWallJetSpreadRate : 0.0;
  const double k = r > handoff_radius ? friction_exponent : 0.0;
  const double dflux =
      um * h * wall_jet_profile_integral(eta) * (0.5 + 0.5 * r * dh * inv_h * (1.0 - k)) - r * u * eta * dh;
  return Eigen::Vector3d(u * er.x(), u * er.y(), -dflux * inv_r);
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
  return jet;
}

}  // namespace brownout::physics
