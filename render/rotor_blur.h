#pragma once
// A turning rotor as a camera sees it: each blade, a strip of its chord
// from the hub to the tip, turns through Omega x shutter while the shutter
// is open, and a point of the disc is as opaque as the fraction of that
// time a blade covers it. Short shutters freeze the blades; a shutter of a
// blade's period (2 pi / (N Omega)) leaves the time mean, an even disc of
// the local solidity N c / (2 pi r): dense at the hub, faint at the tips,
// as a rotor looks to the eye. shaders/rotor_blur.glsl computes the same.

#include "physics/rotor.h"

namespace brownout::render {

struct BladeSweep {
  int blades = 4;
  double chord_m = 0.5;
  // Blade 0's azimuth as the shutter opens, in the rotation's sense, rad,
  // wrapped to [0, 2 pi / blades) (so that floats can hold it a day in).
  double phase_rad = 0;
  double swept_rad = 0;  // the angle each blade turns while the shutter is open, >= 0
};

// The sweep of `rotor`'s blades for a shutter open from `time_s` for `shutter_s`.
BladeSweep blade_sweep(const physics::RotorSpec& rotor, double time_s, double shutter_s);

// The fraction of the shutter time that the disc point at radius r (m) and
// azimuth psi (rad, in the rotation's sense, from the azimuth origin) lies
// under a blade, also averaged over `footprint_rad` of azimuth centred on
// psi (a pixel's width: a frozen blade's edge is then anti-aliased; the
// footprint widens the swept arc, exact when either is zero, a
// trapezoid's mean otherwise).
double blade_coverage(const BladeSweep& sweep, double r, double psi, double footprint_rad = 0);

// The mean of blade_coverage over azimuth: N 2 asin(c / 2r) / (2 pi), the
// chord as the hub sees it, N c / (2 pi r) but near the hub; at most 1.
double local_solidity(int blades, double chord_m, double r);

// The tail rotor drawn beside a single main rotor's fin: a fifth of the
// main rotor's radius at the main rotor's tip speed, four blades at
// solidity 0.19. The UH-60A's: radius 5.5 ft against 26.83 ft, 1190 rpm
// (tip 209 m/s against 221), solidity 0.1875 (Howlett 1981, NASA
// CR-166309, "UH-60A Black Hawk engineering simulation program", vol. 1).
physics::RotorSpec tail_rotor(const physics::RotorSpec& main);

}  // namespace brownout::render
