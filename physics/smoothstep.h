#pragma once
// Hermite smoothstep, 0 -> 1 over [0, 1] with zero slope at both ends: the
// blends of the physics (the wall jet's hand-off, a manoeuvre's turn rate,
// the gusts' tapers).

#include <algorithm>

namespace brownout::physics {

inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Its derivative, d smoothstep / dx (0 outside [0, 1]).
inline double smoothstep_slope(double x) { return x > 0 && x < 1 ? 6.0 * x * (1.0 - x) : 0.0; }

}  // namespace brownout::physics
