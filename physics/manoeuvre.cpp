#include "physics/manoeuvre.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/deterministic_math.h"

namespace brownout::physics {
namespace {

// Accumulates constant-acceleration phases as keyframes with exact
// positions and velocities.
class PathBuilder {
 public:
  static constexpr double kMaxSeconds = 86400.0;  // a day: anything longer is a slip of units

  PathBuilder(const Eigen::Vector3d& p, const Eigen::Vector3d& v) : p_(p), v_(v) { emit(); }

  // A phase of constant acceleration a for `duration` s, knots every second.
  void phase(const Eigen::Vector3d& a, double duration) {
    if (duration <= 0) return;
    if (!(t_ + duration <= kMaxSeconds) || !a.allFinite())
      throw std::invalid_argument("the manoeuvres would last longer than a day (" + std::to_string(t_ + duration) + " s)");
    const int steps = std::max(1, int(std::ceil(duration - 1e-9)));
    const Eigen::Vector3d p0 = p_, v0 = v_;
    const double t0 = t_;
    for (int i = 1; i <= steps; ++i) {
      const double s = duration * i / steps;
      p_ = p0 + v0 * s + 0.5 * a * s * s;
      v_ = v0 + a * s;
      t_ = t0 + s;
      emit();
    }
  }
  // Straight move of `distance` along unit `dir` from rest to rest:
  // accelerate at `accel`, hold `speed`, decelerate (a triangle if short).
  void move(const Eigen::Vector3d& dir, double distance, double speed, double accel) {
    if (distance <= 0) return;
    const double ramp = speed * speed / accel;  // distance of both ramps
    const double peak = ramp <= distance ? speed : std::sqrt(distance * accel);
    const double t_ramp = peak / accel;
    phase(dir * accel, t_ramp);
    phase(Eigen::Vector3d::Zero(), (distance - peak * t_ramp) / peak);
    phase(-dir * accel, t_ramp);
    v_ = Eigen::Vector3d::Zero();  // exactly at rest (no rounding left over)
    keys_.back().velocity = v_;
  }
  const Eigen::Vector3d& position() const { return p_; }
  std::vector<Keyframe> take() { return std::move(keys_); }

 private:
  void emit() {
    Keyframe k;
    k.t = t_;
    k.position = p_;
    k.velocity = v_;
    keys_.push_back(k);
  }
  Eigen::Vector3d p_, v_;
  double t_ = 0;
  std::vector<Keyframe> keys_;
};

// Acceleration of the vertical and hover-taxi moves, m/s^2: gentle, as a
// pilot flies near the ground.
constexpr double kGentleAccel = 0.5;

[[noreturn]] void refuse(size_t index, const std::string& what) {
  throw std::invalid_argument("manoeuvre " + std::to_string(index + 1) + ": " + what);
}

void require_positive(size_t index, const char* name, double v) {
  if (!(v > 0) || !std::isfinite(v)) refuse(index, std::string(name) + " must be > 0");
}

}  // namespace

ManoeuvreFlight fly_manoeuvres(const std::vector<Manoeuvre>& manoeuvres, const FlightStart& start) {
  if (manoeuvres.empty()) throw std::invalid_argument("no manoeuvres");
  ManoeuvreFlight flight;
  flight.initial_heading = start.heading;
  double ground = start.ground_z;
  double heading = start.heading;
  std::unique_ptr<PathBuilder> path;

  // The approach: derive its start by walking back from the hover point.
  if (const auto* a = std::get_if<Approach>(&manoeuvres.front())) {
    require_positive(0, "glide_slope", a->glide_slope);
    require_positive(0, "initial_speed", a->initial_speed);
    require_positive(0, "descent_rate", a->descent_rate);
    if (!(a->flare_height >= 0)) refuse(0, "flare_height must be >= 0");
    if (!(a->initial_height > a->flare_height)) refuse(0, "initial_height must be above flare_height");
    if (!(a->deceleration >= 0)) refuse(0, "deceleration must be >= 0");
    if (!(a->hover_time >= 0)) refuse(0, "hover_time must be >= 0");
    const double length = (a->initial_height - a->flare_height) / dmath::sin(a->glide_slope);
    const double v = a->initial_speed;
    const double decel = a->deceleration > 0 ? a->deceleration : v * v / (2 * length);
    const double braking = v * v / (2 * decel);
    if (braking > length * (1 + 1e-12))
      refuse(0, "deceleration " + std::to_string(decel) + " m/s^2 cannot stop from " + std::to_string(v) +
                    " m/s within the glide path's " + std::to_string(length) + " m (needs " +
                    std::to_string(v * v / (2 * length)) + ")");
    const Eigen::Vector3d along(dmath::sin(a->course) * dmath::cos(a->glide_slope),
                                dmath::cos(a->course) * dmath::cos(a->glide_slope), -dmath::sin(a->glide_slope));
    const Eigen::Vector3d hover_point = a->touchdown + Eigen::Vector3d(0, 0, a->flare_height);
    const Eigen::Vector3d entry = hover_point - along * length;
    path = std::make_unique<PathBuilder>(entry, along * v);
    path->phase(Eigen::Vector3d::Zero(), (length - braking) / v);
    path->phase(-along * decel, v / decel);
    path->phase(Eigen::Vector3d::Zero(), a->hover_time);
    path->move(-Eigen::Vector3d::UnitZ(), a->flare_height, a->descent_rate, kGentleAccel);
    ground = a->touchdown.z();
    heading = flight.initial_heading = a->course;
  } else {
    path = std::make_unique<PathBuilder>(start.position, Eigen::Vector3d::Zero());
  }

  for (size_t i = 0; i < manoeuvres.size(); ++i) {
    const Manoeuvre& m = manoeuvres[i];
    const Eigen::Vector3d p = path->position();
    if (std::holds_alternative<Approach>(m)) {
      if (i != 0) refuse(i, "an approach starts the flight (it sets its own start point); put it first");
    } else if (const auto* d = std::get_if<VerticalDescent>(&m)) {
      require_positive(i, "rate", d->rate);
      const double drop = p.z() - (ground + d->to_height);
      if (!(d->to_height >= 0)) refuse(i, "to_height must be >= 0");
      if (drop < 0) refuse(i, "to_height is above the aircraft (a descent goes down)");
      path->move(-Eigen::Vector3d::UnitZ(), drop, d->rate, kGentleAccel);
    } else if (const auto* h = std::get_if<Hover>(&m)) {
      require_positive(i, "duration", h->duration);
      path->phase(Eigen::Vector3d::Zero(), h->duration);
    } else if (const auto* x = std::get_if<HoverTaxi>(&m)) {
      require_positive(i, "speed", x->speed);
      const Eigen::Vector2d d = x->to - p.head<2>();
      if (d.norm() < 1e-6) refuse(i, "to is where the aircraft already is");
      path->move(Eigen::Vector3d(d.x(), d.y(), 0).normalized(), d.norm(), x->speed, kGentleAccel);
      heading = dmath::atan2(d.x(), d.y());
    } else if (const auto* o = std::get_if<TakeOff>(&m)) {
      require_positive(i, "climb_rate", o->climb_rate);
      require_positive(i, "speed", o->speed);
      require_positive(i, "acceleration", o->acceleration);
      if (!(o->hover_height > 0)) refuse(i, "hover_height must be > 0");
      if (!(o->climb_angle >= 0 && o->climb_angle < 1.4)) refuse(i, "climb_angle must be 0 to 80 deg");
      const double rise = ground + o->hover_height - p.z();
      if (rise > 0) path->move(Eigen::Vector3d::UnitZ(), rise, o->climb_rate, kGentleAccel);
      path->phase(Eigen::Vector3d::Zero(), 1.0);
      const Eigen::Vector3d climb(dmath::sin(heading) * dmath::cos(o->climb_angle),
                                  dmath::cos(heading) * dmath::cos(o->climb_angle), dmath::sin(o->climb_angle));
      path->phase(climb * o->acceleration, o->speed / o->acceleration);
    }
  }
  flight.keys = path->take();
  return flight;
}

}  // namespace brownout::physics
