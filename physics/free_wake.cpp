#include "physics/free_wake.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "physics/parallel.h"
#include "physics/deterministic_math.h"
#include "physics/smoothstep.h"

namespace brownout::physics {

WakeModel build_wake_model(AircraftSpec aircraft, double mass_kg, Atmosphere air, WakeOptions options, Wind wind,
                           const ExternalFlow* external) {
  WakeModel m;
  m.aircraft = std::move(aircraft);
  m.mass_kg = mass_kg;
  m.air = air;
  m.options = options;
  if (m.options.threads == 0) m.options.threads = default_thread_count();
  m.wind = wind;
  m.external = external;
  // One time step releases one marker per blade: delta-psi of the fastest rotor.
  double omega_max = 0;
  for (const RotorSpec& r : m.aircraft.rotors) omega_max = std::max(omega_max, r.omega());
  m.dt = m.options.dpsi_rad / omega_max;
  for (size_t i = 0; i < m.aircraft.rotors.size(); ++i) {
    const RotorSpec& r = m.aircraft.rotors[i];
    m.gusts.push_back(make_wall_jet_gusts(m.options.gust_intensity, r.blades, r.omega(), 0x6A09E667F3BCC908ull + i,
                                          m.options.gust_octaves));
  }
  return m;
}

namespace {

// The steps' helpers, on one model and one state: what reads the state
// (Reader, const) and what advances it (Stepper). The public functions
// below and FreeWake are thin calls into these.
struct Reader {
  const WakeModel& model_;
  const WakeState& wake_;
  WakeScratch* scratch_ = nullptr;  // the queries' buffers (set by every entry point that queries)

  Eigen::Vector3d hub(size_t i) const;
  Eigen::Vector3d shaft_axis(size_t i) const;
  size_t marker_count() const;
  void induced_velocity(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out, bool direct) const;
  void velocity(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out) const;
  // Every marker into `out`, in rotor/blade/marker order.
  void flat_markers(std::vector<Eigen::Vector3d>& out) const;
  // The markers flattened into scratch_->markers, and the velocity at
  // each into `out`.
  void marker_velocities(std::vector<Eigen::Vector3d>& out) const;
};

struct Stepper {
  const WakeModel& model_;
  WakeState& wake_;
  WakeScratch* scratch_ = nullptr;  // the step's buffers (set by step_wake)

  void reset(const AircraftState& state, double height_above_terrain, double t);
  void step(const AircraftState& next, double height_above_terrain, bool then_queried);
  void set_thrust(const AircraftState& s);
  // The age at which markers are cut: age_revolutions, or with the wall jet
  // at least as long as the wake takes to reach the ground and hand off.
  void set_wake_age(const AircraftState& s);
  // Rebuilds wake_.segments from the markers (tips at time t for state s).
  void build_segments(const AircraftState& s, double t);
  void cut_and_check(const AircraftState& s);
  // Past WakeOptions::coarsen_revolutions, every other marker goes.
  void coarsen();
  void update_wall_jets(const AircraftState& s);
};

Eigen::Vector3d Reader::hub(size_t i) const {
  return wake_.pose.position + wake_.pose.world_from_body() * model_.aircraft.rotors[i].hub_body;
}


// 1 for a vortex within handoff_height R of the ground, fading to 0 at 1.5
// times that: vortices aloft (a wake swept back in forward flight) stay free.
double handoff_height_weight(double height, double radius, const WakeOptions& o) {
  const double h0 = o.handoff_height * radius;
  return std::clamp((1.5 * h0 - height) / (0.5 * h0), 0.0, 1.0);
}

// Below this share of its circulation a vortex at the end of a filament is
// removed.
constexpr double kRetainedCut = 0.01;

double handoff_weight(const WakeModel& model_, size_t i, double rho) {
  const double R = model_.aircraft.rotors[i].radius;
  const double inner = (model_.options.handoff_radius - 0.5 * model_.options.handoff_width) * R;
  return smoothstep((rho - inner) / (model_.options.handoff_width * R));
}

Eigen::Vector3d Reader::shaft_axis(size_t i) const {
  return wake_.pose.world_from_body() * shaft_axis_body(model_.aircraft.rotors[i]);
}

Eigen::Vector3d tip(const WakeModel& model_, size_t i, int blade, const AircraftState& s, double t) {
  const RotorSpec& r = model_.aircraft.rotors[i];
  const Eigen::Matrix3d w = s.world_from_body();
  const Eigen::Vector3d axis = w * shaft_axis_body(r);
  // Azimuth zero along the body's forward axis projected on the disk;
  // positive azimuth turns counter-clockwise seen from above the disk.
  const Eigen::Vector3d fwd = w.col(0);
  const Eigen::Vector3d e1 = (fwd - fwd.dot(axis) * axis).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  const double psi = blade_azimuth(r, blade, t);
  return s.position + w * r.hub_body + r.radius * (dmath::cos(psi) * e1 + dmath::sin(psi) * e2);
}

void Stepper::set_thrust(const AircraftState& s) {
  const std::vector<double> thrusts = rotor_thrusts(model_.aircraft, model_.mass_kg, s.acceleration.z());
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    RotorWakeState& w = wake_.rotors[i];
    w.thrust = thrusts[i];
    w.gamma = bound_circulation(model_.aircraft.rotors[i], w.thrust, model_.air);
    w.delta = model_.options.delta > 0 ? model_.options.delta
                                 : 1.0 + kSquireA1 * w.gamma / model_.air.kinematic_viscosity();
  }
}

void Stepper::set_wake_age(const AircraftState& s) {
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    RotorWakeState& w = wake_.rotors[i];
    const RotorSpec& r = model_.aircraft.rotors[i];
    const double revolution = 2.0 * std::numbers::pi / r.omega();
    double revolutions = model_.options.age_revolutions;
    if (model_.options.wall_jet) {
      // Long enough for the wake to reach the ground and hand off: the tip
      // vortices ride the slipstream's edge, between its 2 v_i inside and
      // still air outside, and descend at about v_i (momentum theory); then
      // they spread past the hand-off radius and settle in about 4 more
      // revolutions (a margin the convergence test checks at z/R = 1 and 2).
      // Capped at 40 revolutions (out of ground effect the taper ends the
      // wake).
      const double height = (s.position + s.world_from_body() * r.hub_body).z() - wake_.ground_z;
      const double descent = momentum_inflow(r, w.thrust, model_.air);
      if (descent > 0)
        revolutions = std::max(revolutions, std::min(40.0, height / descent / revolution + 4.0));
    }
    w.max_age = revolutions * revolution;
  }
}

void Stepper::reset(const AircraftState& state, double height_above_terrain, double t) {
  wake_.pose = state;
  wake_.time = t;
  wake_.steps = 0;
  wake_.ground_z = state.position.z() - height_above_terrain;
  set_thrust(state);
  set_wake_age(state);
  for (size_t i = 0; i < wake_.rotors.size(); ++i)
    for (int b = 0; b < model_.aircraft.rotors[i].blades; ++b) {
      wake_.rotors[i].markers[b] = {tip(model_, i, b, state, t)};
      wake_.rotors[i].ages[b] = {0.0};
      wake_.rotors[i].retained[b] = {1.0};
    }
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    wake_.rotors[i].jet_strength = 0.0;
    wake_.rotors[i].jet.gusts = model_.gusts[i];
    wake_.rotors[i].jet.gusts.set_time(t);
  }
  update_wall_jets(wake_.pose);
  build_segments(wake_.pose, wake_.time);
  wake_.tree.build(wake_.segments, model_.options.tree);  // for queries between steps (the markers sum directly)
  wake_.tree_current = true;
  for (size_t i = 0; i < wake_.rotors.size(); ++i)
    if (const double hub_z = Reader{model_, wake_}.hub(i).z(); hub_z <= wake_.ground_z) {
      std::ostringstream m;
      m << "rotor " << model_.aircraft.rotors[i].name << " hub is " << wake_.ground_z - hub_z
        << " m below the ground";
      throw std::invalid_argument(m.str());
    }
}

size_t Reader::marker_count() const {
  size_t n = 0;
  for (const RotorWakeState& w : wake_.rotors)
    for (const auto& f : w.markers) n += f.size();
  return n;
}

void Stepper::build_segments(const AircraftState& s, double t) {
  wake_.segments.clear();
  const Eigen::Vector3d ground(0, 0, wake_.ground_z);
  const double nu = model_.air.kinematic_viscosity();
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    const RotorWakeState& w = wake_.rotors[i];
    const int dir = model_.aircraft.rotors[i].direction;
    // Newest to oldest runs clockwise for a counter-clockwise rotor: with
    // +Gamma that induces downwash inside the wake; a clockwise rotor is
    // its mirror image, with -Gamma.
    const double gamma = dir * w.gamma;
    // The oldest part of the wake fades its circulation out: the
    // controlled far-wake end that keeps a truncated wake from rolling up
    // on its own free end.
    const double taper_start = (1.0 - model_.options.taper_fraction) * w.max_age;
    // The vortex line of each blade: up the shaft (the root vortex, one
    // line for all blades, down to the ground at most), out along the blade
    // (the bound vortex, lifting line), then off the tip into the wake. The
    // bound vortex's downwash behind the blade is what first pushes a young
    // tip vortex down.
    const RotorSpec& spec = model_.aircraft.rotors[i];
    const Eigen::Matrix3d wb = s.world_from_body();
    const Eigen::Vector3d hub = s.position + wb * spec.hub_body;
    const Eigen::Vector3d axis = wb * shaft_axis_body(spec);
    const double root_length =
        std::min(20.0 * spec.radius, (hub.z() - wake_.ground_z) / std::max(axis.z(), 0.05));
    wake_.segments.add(hub - root_length * axis - ground, hub - ground, gamma * spec.blades, w.core0);
    for (int b = 0; b < model_.aircraft.rotors[i].blades; ++b) {
      const auto& m = w.markers[b];
      const auto& age = w.ages[b];
      const auto& retained = w.retained[b];
      wake_.segments.add(hub - ground, tip(model_, i, b, s, t) - ground, gamma, w.core0);
      // The segment from the blade tip (now) to the newest marker, then
      // marker to marker.
      Eigen::Vector3d prev = tip(model_, i, b, s, t);
      double prev_age = 0.0, prev_retained = 1.0;
      for (size_t k = 0; k < m.size(); ++k) {
        const double seg_age = 0.5 * (prev_age + age[k]);
        double fade =
            seg_age <= taper_start ? 1.0
                                   : std::max(0.0, (w.max_age - seg_age) / (w.max_age - taper_start));
        // Ground-running vortices past the hand-off radius give way to the
        // wall jet: the circulation they still carry.
        fade *= 0.5 * (prev_retained + retained[k]);
        if ((m[k] - prev).squaredNorm() > 1e-12 && fade > 0.0) {
          const double rc = std::sqrt(w.core0 * w.core0 + 4.0 * kLambOseenAlpha * w.delta * nu * seg_age);
          wake_.segments.add(prev - ground, m[k] - ground, gamma * fade, rc);
        }
        prev = m[k];
        prev_age = age[k];
        prev_retained = retained[k];
      }
    }
  }
}

void Reader::induced_velocity(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out,
                              bool direct) const {
  WakeScratch& s = *scratch_;
  const size_t n = p.size();
  PointSet &points = s.points, &result = s.induced;
  points.resize(n);
  result.resize(n);
  for (size_t k = 0; k < n; ++k) {
    points.x[k] = float(p[k].x());
    points.y[k] = float(p[k].y());
    points.z[k] = float(p[k].z() - wake_.ground_z);  // ground-relative: images mirror exactly
    result.x[k] = result.y[k] = result.z[k] = 0.0f;
  }
  if (direct || !wake_.tree_current)
    parallel_for(n, model_.options.threads, [&](size_t begin, size_t end) {
      add_induced_velocity(wake_.segments, true, points, begin, end, result);
    });
  else
    wake_.tree.add_velocity(points, result, model_.options.threads, &s.tree);
  for (size_t k = 0; k < n; ++k) out[k] = Eigen::Vector3d(result.x[k], result.y[k], result.z[k]);
}


void Reader::velocity(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out) const {
  WakeScratch& s = *scratch_;
  const size_t n = p.size();
  // The wall layer under the free wake: the inviscid image wake slips along
  // the ground at full speed, a real outwash is zero at the wall and rises
  // as the wall jet's inner layer (the 1/7 power of Verhoff's profile) up
  // to its peak, eta = 0.17 of the hand-off thickness.
  double wall_layer = 0;
  if (model_.options.wall_jet)
    for (const RotorWakeState& w : wake_.rotors)
      wall_layer = std::max(wall_layer, wall_jet_peak_eta() * w.jet.thickness);
  // 1. The far wake first: past the hand-off the flow near the ground is
  // each rotor's wall jet, blended with the free wake across the hand-off;
  // each point on its own (the profile costs as much as the tree's sum),
  // shared among the threads. The free wake's share at each point, and
  // the points where it has any, the only ones the free vortices are
  // summed at (in the outwash of a landing nearly every cluster is past
  // the blend, its free share exactly 0).
  s.share.resize(n);
  s.jets.resize(n);
  parallel_for(n, model_.options.threads, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const double z = p[k].z() - wake_.ground_z;
      Eigen::Vector3d jets = Eigen::Vector3d::Zero();
      double free_share = 1.0;
      if (model_.options.wall_jet)
        for (size_t i = 0; i < wake_.rotors.size(); ++i) {
          const WallJet& jet = wake_.rotors[i].jet;
          if (jet.momentum <= 0) continue;
          const Eigen::Vector2d offset = p[k].head<2>() - jet.origin;
          const double rho = offset.norm();
          const double weight = handoff_weight(model_, i, rho) *
                                handoff_height_weight(z, model_.aircraft.rotors[i].radius, model_.options);
          if (weight <= 0) continue;
          jets += weight * jet.velocity(offset, rho, z);
          free_share = std::min(free_share, 1.0 - weight);
        }
      s.share[k] = free_share;
      s.jets[k] = jets;
    }
  });
  s.free.clear();
  s.free_points.clear();
  for (size_t k = 0; k < n; ++k)
    if (s.share[k] > 0) {
      s.free.push_back(uint32_t(k));
      s.free_points.push_back(p[k]);
    }
  // 2. The free vortices (and their images) where they have a share.
  s.free_induced.resize(s.free.size());
  induced_velocity(s.free_points, s.free_induced, false);
  // 3. Together, with the wall layer, and the wind: the forcing term of
  // marker convection.
  for (size_t k = 0; k < n; ++k) out[k] = s.jets[k];
  for (size_t j = 0; j < s.free.size(); ++j) {
    const size_t k = s.free[j];
    Eigen::Vector3d induced = s.free_induced[j];
    const double z = p[k].z() - wake_.ground_z;
    if (wall_layer > 0 && z < wall_layer) {  // (no layer before any jet: 0 / 0)
      const double f = dmath::seventh_root(std::max(z, 0.0) / wall_layer);
      induced.x() *= f;
      induced.y() *= f;
    }
    out[k] = model_.options.wall_jet ? Eigen::Vector3d(s.share[k] * induced + s.jets[k]) : induced;
  }
  for (size_t k = 0; k < n; ++k) out[k] += model_.wind.velocity(p[k].z() - wake_.ground_z);
  // External sources, in one thread (the flow is the caller's).
  if (model_.external)
    for (size_t k = 0; k < n; ++k) out[k] += model_.external->velocity(p[k], wake_.time);
}


void Reader::flat_markers(std::vector<Eigen::Vector3d>& all) const {
  all.clear();
  all.reserve(marker_count());
  for (const RotorWakeState& w : wake_.rotors)
    for (const auto& f : w.markers) all.insert(all.end(), f.begin(), f.end());
}

void Reader::marker_velocities(std::vector<Eigen::Vector3d>& out) const {
  flat_markers(scratch_->markers);
  const std::vector<Eigen::Vector3d>& markers = scratch_->markers;
  out.resize(markers.size());
  // The vortices move with what they induce (their faded circulation), the
  // wind and external flow, and the wall jet in the share they handed to it.
  // The direct sum: at the markers, a few hundred to a few thousand points
  // on the segments themselves, it is cheaper than the tree (docs/model.md,
  // The tree code).
  induced_velocity(markers, out, true);
  size_t k = 0;
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    const WallJet& jet = wake_.rotors[i].jet;
    for (size_t b = 0; b < wake_.rotors[i].markers.size(); ++b)
      for (size_t j = 0; j < wake_.rotors[i].markers[b].size(); ++j, ++k) {
        const Eigen::Vector3d& p = markers[k];
        const double z = p.z() - wake_.ground_z;
        // A vortex is carried by the jet in the share of its circulation it
        // has handed over.
        const double weight = 1.0 - wake_.rotors[i].retained[b][j];
        if (weight > 0 && jet.momentum > 0) out[k] += weight * jet.velocity(Eigen::Vector3d(p.x(), p.y(), z));
        out[k] += model_.wind.velocity(z);
        if (model_.external) out[k] += model_.external->velocity(p, wake_.time);
      }
  }
}

void Stepper::step(const AircraftState& next, double height_above_terrain, bool then_queried) {
  // Heun's method: u_n at x_n, predictor x* = x_n + dt u_n, then
  // x_{n+1} = x_n + dt/2 (u_n + u(x*)), tips moved to t_{n+1} for u(x*).
  // The segments of x_n were built at the end of the last step (or reset).
  WakeScratch& s = *scratch_;
  std::vector<Eigen::Vector3d> &u0 = s.u0, &u1 = s.u1, &start = s.start;
  Reader{model_, wake_, &s}.marker_velocities(u0);
  start = s.markers;  // x_n, flattened
  size_t k = 0;
  for (auto& w : wake_.rotors)
    for (auto& f : w.markers)
      for (auto& m : f) m += model_.dt * u0[k++];
  const double t1 = wake_.time + model_.dt;
  wake_.ground_z = next.position.z() - height_above_terrain;
  build_segments(next, t1);
  for (RotorWakeState& w : wake_.rotors) w.jet.gusts.set_time(t1);  // u(x*) at t_{n+1}
  Reader{model_, wake_, &s}.marker_velocities(u1);
  k = 0;
  for (size_t i = 0; i < wake_.rotors.size(); ++i)
    for (size_t b = 0; b < wake_.rotors[i].markers.size(); ++b)
      for (size_t j = 0; j < wake_.rotors[i].markers[b].size(); ++j, ++k) {
        Eigen::Vector3d m = start[k] + 0.5 * model_.dt * (u0[k] + u1[k]);
        // The ground holds markers: never below it, free to slide along it.
        m.z() = std::max(m.z(), wake_.ground_z);
        wake_.rotors[i].markers[b][j] = m;
        wake_.rotors[i].ages[b][j] += model_.dt;
      }
  // Release the new markers at the tips.
  wake_.pose = next;
  wake_.time = t1;
  ++wake_.steps;
  set_thrust(next);
  set_wake_age(next);
  for (size_t i = 0; i < wake_.rotors.size(); ++i)
    for (int b = 0; b < model_.aircraft.rotors[i].blades; ++b) {
      wake_.rotors[i].markers[b].insert(wake_.rotors[i].markers[b].begin(), tip(model_, i, b, next, t1));
      wake_.rotors[i].ages[b].insert(wake_.rotors[i].ages[b].begin(), 0.0);
      wake_.rotors[i].retained[b].insert(wake_.rotors[i].retained[b].begin(), 1.0);
    }
  coarsen();
  cut_and_check(next);
  update_wall_jets(next);
  build_segments(wake_.pose, wake_.time);
  // The tree for queries between steps (the markers sum directly).
  wake_.tree_current = then_queried;
  if (then_queried) wake_.tree.build(wake_.segments, model_.options.tree);
}

void Stepper::coarsen() {
  if (model_.options.coarsen_revolutions <= 0) return;
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    const RotorSpec& r = model_.aircraft.rotors[i];
    // The age, in whole steps, at which a marker is judged.
    const long at = std::max(2L, std::lround(model_.options.coarsen_revolutions * 2.0 * std::numbers::pi /
                                             r.omega() / model_.dt));
    RotorWakeState& w = wake_.rotors[i];
    for (size_t b = 0; b < w.markers.size(); ++b) {
      auto& m = w.markers[b];
      auto& age = w.ages[b];
      auto& retained = w.retained[b];
      // Each step one marker per filament reaches that age: the one
      // released on an odd step since the wake started goes, so the old
      // wake keeps every second marker. (Ages are whole numbers of steps
      // to within rounding, read as such.)
      size_t j = 1;
      while (j + 1 < m.size() && std::lround(age[j] / model_.dt) < at) ++j;
      if (j + 1 >= m.size() || std::lround(age[j] / model_.dt) != at) continue;
      if ((wake_.steps - at) % 2 != 0) {
        m.erase(m.begin() + long(j));
        age.erase(age.begin() + long(j));
        retained.erase(retained.begin() + long(j));
      }
    }
  }
}

void Stepper::update_wall_jets(const AircraftState& s) {
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    const RotorSpec& r = model_.aircraft.rotors[i];
    const Eigen::Vector3d h = s.position + s.world_from_body() * r.hub_body;
    // The gusts go on as they were, already at this time (reset and step set it).
    WallJetGusts gusts = std::move(wake_.rotors[i].jet.gusts);
    wake_.rotors[i].jet = make_wall_jet(wake_.rotors[i].thrust, r.disk_area(), model_.air.density,
                                   model_.air.kinematic_viscosity(), h.head<2>(),
                                   model_.options.handoff_radius * r.radius,
                                   model_.options.wall_jet ? wake_.rotors[i].jet_strength : 0.0);
    wake_.rotors[i].jet.gusts = std::move(gusts);
  }
}

void Stepper::cut_and_check(const AircraftState& s) {
  for (size_t i = 0; i < wake_.rotors.size(); ++i) {
    RotorWakeState& w = wake_.rotors[i];
    const RotorSpec& r = model_.aircraft.rotors[i];
    const Eigen::Vector3d h = s.position + s.world_from_body() * r.hub_body;
    int arrived = 0;  // filaments that reached the ground past the hand-off
    for (size_t b = 0; b < w.markers.size(); ++b) {
      auto& m = w.markers[b];
      auto& age = w.ages[b];
      size_t keep = m.size();
      bool reached = false;
      auto& retained = w.retained[b];
      for (size_t j = 0; j < m.size(); ++j) {
        if (!m[j].allFinite()) {
          std::ostringstream msg;
          msg << "the wake diverged at t = " << wake_.time << " s: rotor " << r.name << ", blade "
              << b + 1 << ", marker " << j << " is not finite";
          throw WakeDivergence(msg.str());
        }
        const Eigen::Vector3d d = m[j] - h;
        const double rho = d.head<2>().norm();
        // Near the ground past the hand-off radius a vortex hands its
        // circulation to the wall jet, for good; a filament that has handed
        // half of it somewhere feeds the jet.
        if (model_.options.wall_jet) {
          const double give = handoff_weight(model_, i, rho) *
                              handoff_height_weight(m[j].z() - wake_.ground_z, r.radius, model_.options);
          retained[j] = std::min(retained[j], 1.0 - give);
          if (retained[j] <= 0.5) reached = true;
        }
        // Older than the wake age, or out of the box around the hub: this
        // marker and every older one go.
        if (age[j] > w.max_age || rho > model_.options.box_radius * r.radius ||
            d.z() > model_.options.box_above * r.radius) {
          keep = j;
          break;
        }
      }
      // The filament's tail of vortices that have handed over all but 1%
      // of their circulation goes: it induces next to nothing.
      while (keep > 1 && retained[keep - 1] < kRetainedCut) --keep;
      if (reached) ++arrived;
      m.resize(std::max<size_t>(keep, 1));
      age.resize(m.size());
      retained.resize(m.size());
    }
    // The slipstream delivers its momentum to the ground once its tip
    // vortices reach the ground past the hand-off radius: the jet carries
    // the share of the filaments that do (all of them in a hover in ground
    // effect, none out of it or with the wake swept away aloft), as a
    // running mean over one revolution.
    const double share = double(arrived) / r.blades;
    const double blend = std::min(1.0, model_.dt * r.omega() / (2.0 * std::numbers::pi));
    w.jet_strength += blend * (share - w.jet_strength);
  }
}

// The rotors' filaments, empty: the state before the first reset.
WakeState empty_wake_state(const WakeModel& model) {
  WakeState w;
  w.rotors.resize(model.aircraft.rotors.size());
  for (size_t i = 0; i < w.rotors.size(); ++i) {
    const RotorSpec& r = model.aircraft.rotors[i];
    w.rotors[i].markers.assign(r.blades, {});
    w.rotors[i].ages.assign(r.blades, {});
    w.rotors[i].retained.assign(r.blades, {});
    w.rotors[i].core0 = model.options.core_radius_chords * r.chord;
  }
  return w;
}

}  // namespace

WakeState start_wake(const WakeModel& model, const AircraftState& pose, double height_above_terrain, double t) {
  WakeState w = empty_wake_state(model);
  Stepper{model, w}.reset(pose, height_above_terrain, t);
  return w;
}

void step_wake(const WakeModel& model, WakeState& state, const AircraftState& next, double height_above_terrain,
               bool then_queried, WakeScratch* scratch) {
  WakeScratch own;
  Stepper{model, state, scratch ? scratch : &own}.step(next, height_above_terrain, then_queried);
}

void wake_velocity(const WakeModel& model, const WakeState& state, std::span<const Eigen::Vector3d> points,
                   std::span<Eigen::Vector3d> out, WakeScratch* scratch) {
  WakeScratch own;
  Reader{model, state, scratch ? scratch : &own}.velocity(points, out);
}

void wake_induced_velocity(const WakeModel& model, const WakeState& state, std::span<const Eigen::Vector3d> points,
                           std::span<Eigen::Vector3d> out, bool direct, WakeScratch* scratch) {
  WakeScratch own;
  Reader{model, state, scratch ? scratch : &own}.induced_velocity(points, out, direct);
}

Eigen::Vector3d rotor_hub(const WakeModel& model, const WakeState& state, size_t rotor) {
  return Reader{model, state}.hub(rotor);
}

Eigen::Vector3d rotor_shaft_axis(const WakeModel& model, const WakeState& state, size_t rotor) {
  return Reader{model, state}.shaft_axis(rotor);
}

void check_wake_state(const WakeModel& model, const WakeState& state) {
  bool fits = state.rotors.size() == model.aircraft.rotors.size();
  for (size_t i = 0; fits && i < state.rotors.size(); ++i) {
    const size_t blades = size_t(model.aircraft.rotors[i].blades);
    const RotorWakeState& r = state.rotors[i];
    fits = r.markers.size() == blades && r.ages.size() == blades && r.retained.size() == blades;
    for (size_t b = 0; fits && b < blades; ++b)
      fits = r.ages[b].size() == r.markers[b].size() && r.retained[b].size() == r.markers[b].size();
  }
  if (!fits) throw std::invalid_argument("the wake state is not of this aircraft's rotors and blades");
}

FreeWake::FreeWake(AircraftSpec aircraft, double mass_kg, Atmosphere air, WakeOptions options,
                   Wind wind, const ExternalFlow* external)
    : model_(build_wake_model(std::move(aircraft), mass_kg, air, options, wind, external)),
      wake_(empty_wake_state(model_)) {}

void FreeWake::reset(const AircraftState& state, double height_above_terrain, double t) {
  wake_ = start_wake(model_, state, height_above_terrain, t);
}

void FreeWake::step(const AircraftState& next, double height_above_terrain, bool then_queried) {
  step_wake(model_, wake_, next, height_above_terrain, then_queried, &scratch_);
}

void FreeWake::restore(WakeState state) {
  check_wake_state(model_, state);
  wake_ = std::move(state);
}

size_t FreeWake::marker_count() const { return Reader{model_, wake_}.marker_count(); }

void FreeWake::velocity(std::span<const Eigen::Vector3d> points, std::span<Eigen::Vector3d> out) const {
  wake_velocity(model_, wake_, points, out);
}

Eigen::Vector3d FreeWake::velocity(const Eigen::Vector3d& point) const {
  Eigen::Vector3d out;
  velocity(std::span<const Eigen::Vector3d>(&point, 1), std::span<Eigen::Vector3d>(&out, 1));
  return out;
}

void FreeWake::induced_velocity(std::span<const Eigen::Vector3d> points, std::span<Eigen::Vector3d> out,
                                bool direct) const {
  wake_induced_velocity(model_, wake_, points, out, direct);
}

void FreeWake::induced_velocity(std::span<const Eigen::Vector3d> points, std::span<Eigen::Vector3d> out) const {
  wake_induced_velocity(model_, wake_, points, out, false);
}

Eigen::Vector3d FreeWake::hub(size_t rotor) const { return rotor_hub(model_, wake_, rotor); }

Eigen::Vector3d FreeWake::shaft_axis(size_t rotor) const { return rotor_shaft_axis(model_, wake_, rotor); }

}  // namespace brownout::physics
