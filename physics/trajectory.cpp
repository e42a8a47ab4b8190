#include "physics/trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "physics/deterministic_math.h"
#include "physics/smoothstep.h"

namespace brownout::physics {
namespace {

constexpr double kGravity = 9.81;  // m/s^2 (docs/sources.md, standard conditions)

// An angle brought into [-pi, pi].
double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

double smoothstep(double e0, double e1, double x) { return physics::smoothstep((x - e0) / (e1 - e0)); }

// Gaussian smoothing of a sampled series (sigma in samples), ends held.
template <class T>
std::vector<T> smoothed(const std::vector<T>& v, double sigma) {
  if (sigma < 0.5 || v.size() < 3) return v;
  const int half = int(std::ceil(3 * sigma));
  std::vector<double> w(size_t(2 * half + 1));
  for (int j = -half; j <= half; ++j) w[size_t(j + half)] = dmath::exp(-0.5 * j * j / (sigma * sigma));
  std::vector<T> out(v.size());
  const long n = long(v.size());
  for (long i = 0; i < n; ++i) {
    T sum = v[0] * 0.0;
    double total = 0;
    for (int j = -half; j <= half; ++j) {
      const long k = std::clamp(i + j, 0L, n - 1);
      sum += w[size_t(j + half)] * v[size_t(k)];
      total += w[size_t(j + half)];
    }
    out[size_t(i)] = sum / total;
  }
  return out;
}

}  // namespace

Trajectory::Trajectory(std::vector<Keyframe> keys, AttitudeOptions attitude) : keys_(std::move(keys)) {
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
  for (size_t i = 0; i < n; ++i)
    if (keys_[i].velocity) tangents_[i] = *keys_[i].velocity;
  build_attitude_table(attitude);
}

Trajectory::Kinematics Trajectory::kinematics(double t) const {
  if (t <= keys_.front().t || keys_.size() == 1)
    return {keys_.front().position, tangents_.front(), Eigen::Vector3d::Zero()};
  if (t >= keys_.back().t) return {keys_.back().position, tangents_.back(), Eigen::Vector3d::Zero()};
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
  return {h00 * a.position + h10 * ma + h01 * b.position + h11 * mb,
          (d00 * a.position + d10 * ma + d01 * b.position + d11 * mb) / h,
          (a00 * a.position + a10 * ma + a01 * b.position + a11 * mb) / (h * h)};
}

void Trajectory::build_attitude_table(const AttitudeOptions& o) {
  const bool all_keyed = std::all_of(keys_.begin(), keys_.end(), [](const Keyframe& k) {
    return k.heading && k.pitch && k.roll;
  });
  if (all_keyed) return;
  table_dt_ = std::max(0.02, (end() - start()) / 200000.0);
  const size_t count = size_t(std::ceil((end() - start()) / table_dt_)) + 1;
  std::vector<Kinematics> kin(count);
  for (size_t i = 0; i < count; ++i) kin[i] = kinematics(start() + double(i) * table_dt_);

  // Heading along the ground track, blended towards it only as the ground
  // speed rises through 0.5-2 m/s (so hover and touchdown hold it), then
  // unwrapped and smoothed.
  double heading = 0;
  if (o.initial_heading) {
    heading = *o.initial_heading;
  } else {
    for (const Kinematics& k : kin)
      if (k.velocity.head<2>().norm() > 2.0) {
        heading = dmath::atan2(k.velocity.x(), k.velocity.y());
        break;
      }
  }
  std::vector<double> headings(count);
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d v = kin[i].velocity.head<2>();
    const double w = smoothstep(0.5, 2.0, v.norm());
    if (w > 0) heading += w * wrap(dmath::atan2(v.x(), v.y()) - heading);
    headings[i] = heading;
  }
  const double sigma = o.smoothing_s / table_dt_;
  headings = smoothed(headings, sigma);

  std::vector<Eigen::Vector3d> accel(count);
  for (size_t i = 0; i < count; ++i) accel[i] = kin[i].acceleration;
  accel = smoothed(accel, sigma);

  table_.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const double h = headings[i];
    const Eigen::Vector3d forward(dmath::sin(h), dmath::cos(h), 0), right(dmath::cos(h), -dmath::sin(h), 0);
    // The rotor carries weight plus the vertical acceleration; its tilt
    // makes the horizontal part (small-angle trim, no fuselage drag).
    const double lift = std::max(kGravity + accel[i].z(), 0.2 * kGravity);
    const double pitch = o.trim_pitch - dmath::atan2(accel[i].dot(forward), lift);
    const double roll = dmath::atan2(accel[i].dot(right), lift);
    table_[i] = {h, pitch, roll};
  }
}

std::optional<double> Trajectory::keyed(double t, std::optional<double> Keyframe::*component,
                                        bool angle) const {
  // A keyed value holds before the first and after the last keyframe and
  // interpolates linearly between two keyframes that both give it.
  if (t <= keys_.front().t) return keys_.front().*component;
  if (t >= keys_.back().t) return keys_.back().*component;
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), t,
                                   [](double v, const Keyframe& k) { return v < k.t; });
  const Keyframe &a = *(it - 1), &b = *it;
  if (!(a.*component) || !(b.*component)) return std::nullopt;
  const double u = (t - a.t) / (b.t - a.t);
  const double va = *(a.*component), vb = *(b.*component);
  return angle ? va + u * wrap(vb - va) : va + u * (vb - va);
}

AircraftState Trajectory::state_at(double t) const {
  const Kinematics k = kinematics(t);
  AircraftState s;
  s.position = k.position;
  s.velocity = k.velocity;
  s.acceleration = k.acceleration;
  Eigen::Vector3d derived = Eigen::Vector3d::Zero();
  if (table_.size() == 1) {
    derived = table_[0];
  } else if (!table_.empty()) {
    const double x = std::clamp((t - start()) / table_dt_, 0.0, double(table_.size() - 1));
    const size_t i = std::min(size_t(x), table_.size() - 2);
    const double u = x - double(i);
    derived = table_[i] * (1 - u) + table_[i + 1] * u;
  }
  s.heading = keyed(t, &Keyframe::heading, true).value_or(derived.x());
  s.pitch = keyed(t, &Keyframe::pitch, false).value_or(derived.y());
  s.roll = keyed(t, &Keyframe::roll, false).value_or(derived.z());
  return s;
}

}  // namespace brownout::physics
