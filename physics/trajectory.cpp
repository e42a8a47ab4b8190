#include "physics/trajectory.h"

#include <algorithm>

namespace brownout::physics {

Trajectory::Trajectory(std::vector<Keyframe> keys) : keys_(std::move(keys)) {
  const size_t n = keys_.size();
  tangents_.assign(n, Eigen::Vector3d::Zero());
  // Monotone cubic tangents (Fritsch & Carlson 1980), per axis: the path
  // never overshoots a keyframe, so it cannot dip below a keyframed ground
  // contact. Zero at the ends (start and stop at rest) and at extrema.
  for (size_t i = 1; i + 1 < n; ++i)
    for (int a = 0; a < 3; ++a) {
      const double d0 = (keys_[i].position[a] - keys_[i - 1].position[a]) / (keys_[i].t - keys_[i - 1].t);
      const double d1 = (keys_[i + 1].position[a] - keys_[i].position[a]) / (keys_[i + 1].t - keys_[i].t);
      if (d0 * d1 <= 0) continue;
      // Weighted harmonic mean of the neighbouring slopes.
      const double h0 = keys_[i].t - keys_[i - 1].t, h1 = keys_[i + 1].t - keys_[i].t;
      const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
      tangents_[i][a] = (w0 + w1) / (w0 / d0 + w1 / d1);
    }
}

AircraftState Trajectory::state_at(double t) const {
  AircraftState s;
  // Before the first and after the last keyframe: at rest there.
  auto at_rest = [&s](const Keyframe& k) {
    s.position = k.position;
    s.heading = k.heading;
    s.pitch = k.pitch;
    s.roll = k.roll;
    return s;
  };
  if (t <= keys_.front().t || keys_.size() == 1) return at_rest(keys_.front());
  if (t >= keys_.back().t) return at_rest(keys_.back());
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](double v, const Keyframe& k) { return v < k.t; });
  const size_t i = size_t(it - keys_.begin()) - 1;
  const Keyframe &a = keys_[i], &b = keys_[i + 1];
  const double h = b.t - a.t, u = (t - a.t) / h;
  // Cubic Hermite basis and its derivatives.
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = -6 * u * u + 6 * u, d11 = 3 * u * u - 2 * u;
  const double a00 = 12 * u - 6, a10 = 6 * u - 4, a01 = -12 * u + 6, a11 = 6 * u - 2;
  const Eigen::Vector3d ma = tangents_[i] * h, mb = tangents_[i + 1] * h;
  s.position = h00 * a.position + h10 * ma + h01 * b.position + h11 * mb;
  s.velocity = (d00 * a.position + d10 * ma + d01 * b.position + d11 * mb) / h;
  s.acceleration = (a00 * a.position + a10 * ma + a01 * b.position + a11 * mb) / (h * h);
  // Attitude: linear between keyframes.
  s.heading = a.heading + u * (b.heading - a.heading);
  s.pitch = a.pitch + u * (b.pitch - a.pitch);
  s.roll = a.roll + u * (b.roll - a.roll);
  return s;
}

}  // namespace brownout::physics
