#include "render/rotor_blur.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brownout::render {
namespace {

constexpr double kPi = std::numbers::pi;

// The blade's angular half-width at r: half its chord seen from the hub.
double half_width(double chord_m, double r) { return std::asin(std::min(1.0, 0.5 * chord_m / std::max(r, 1e-9))); }

}  // namespace

BladeSweep blade_sweep(const physics::RotorSpec& rotor, double time_s, double shutter_s) {
  BladeSweep s;
  s.blades = rotor.blades;
  s.chord_m = rotor.chord;
  const double spacing = 2 * kPi / rotor.blades;
  // In the rotation's sense blade k sits at Omega t + k spacing (whatever
  // the direction: the blades' set is symmetric), from the wake's origin.
  const double phase = rotor.direction * physics::blade_azimuth(rotor, 0, time_s);
  s.phase_rad = phase - spacing * std::floor(phase / spacing);
  s.swept_rad = rotor.omega() * std::max(shutter_s, 0.0);
  return s;
}

double blade_coverage(const BladeSweep& sweep, double r, double psi, double footprint_rad) {
  const double p = 2 * kPi / sweep.blades;
  // Blades that overlap at r cover it all.
  const double h = std::min(half_width(sweep.chord_m, r), 0.5 * p);
  // The blades' covering of azimuth is a train of boxes of width 2h, one a
  // period p, centred on each blade; K is its integral, from -p/2.
  auto integral = [&](double y) {
    const double periods = std::floor(y / p);
    return periods * 2 * h + std::clamp(y - periods * p - (0.5 * p - h), 0.0, 2 * h);
  };
  // A point at psi is under blade 0 while psi - phase - s (s the angle
  // turned since opening) is within h of a period: over s in [0, swept],
  // and the footprint widens that by its half each side.
  const double u = psi - sweep.phase_rad + 0.5 * p;
  const double width = sweep.swept_rad + footprint_rad;
  if (width <= 1e-12) return std::abs(std::remainder(psi - sweep.phase_rad, p)) < h ? 1.0 : 0.0;
  return std::clamp((integral(u + 0.5 * footprint_rad) - integral(u - sweep.swept_rad - 0.5 * footprint_rad)) / width,
                    0.0, 1.0);
}

double local_solidity(int blades, double chord_m, double r) {
  return std::min(1.0, blades * 2 * half_width(chord_m, r) / (2 * kPi));
}

physics::RotorSpec tail_rotor(const physics::RotorSpec& main) {
  physics::RotorSpec t = main;
  t.name = main.name + " tail";
  t.radius = 0.2 * main.radius;
  t.rpm = main.rpm / 0.2;  // the main rotor's tip speed
  t.blades = 4;
  t.chord = 0.19 * kPi * t.radius / t.blades;  // solidity N c / (pi R)
  t.direction = 1;
  return t;
}

}  // namespace brownout::render
