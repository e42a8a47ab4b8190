#include "physics/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/obscuration.h"

namespace brownout::physics {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Simulation::Simulation(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers,
                       SimulationOptions options)
    : aircraft_(std::move(aircraft)),
      model_(build_dust_model(aircraft_, mass_kg, std::move(covers), options)),
      dust_(model_) {
  const SimulationOptions& o = model_.options;
  wake_ = std::make_unique<FreeWake>(aircraft_, mass_kg, o.air, o.wake, o.wind, o.external);
}

void Simulation::update(const AircraftState& next, double hat, double dt) {
  require(dt > 0 && std::isfinite(dt), "update: dt must be > 0 s (got " + std::to_string(dt) + ")");
  require(next.position.allFinite() && std::isfinite(hat), "update: the aircraft state must be finite");
  if (!started_) {
    wake_->reset(next, hat, 0.0);
    state_ = next;
    started_ = true;
  }
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto c0 = clock::now();
  // The wake in its own steps, the aircraft moved linearly across the frame.
  const AircraftState from = state_;
  const double t0 = time_, t1 = time_ + dt;
  while (wake_->time() + 0.5 * wake_->time_step() < t1) {
    const double s = std::clamp((wake_->time() + wake_->time_step() - t0) / dt, 0.0, 1.0);
    AircraftState mid = next;
    mid.position = from.position + s * (next.position - from.position);
    const double ground_z = next.position.z() - hat;
    // The dust queries the wake once all of this update's steps are done:
    // the last is the one after which the loop's own test fails.
    const double after = wake_->time() + wake_->time_step();
    const bool last = !(after + 0.5 * wake_->time_step() < t1);
    wake_->step(mid, mid.position.z() - ground_z, last);
  }
  state_ = next;
  time_ = t1;
  const auto c1 = clock::now();
  double flow = 0;  // the air's share of entrainment and transport, s
  const AirAtDust air{*wake_, wake_->ground_height(), &flow};
  const Eigen::Vector2d hub = wake_->hub(0).head<2>();
  entrain(model_, dust_, air, hub, dt);
  const double entrainment_flow = flow;
  const auto c2 = clock::now();
  transport_clusters(model_, dust_, air, dt);
  recycle_clusters(model_, dust_, hub);
  const auto c3 = clock::now();
  times_.wake += seconds(c0, c1);
  times_.flow += flow;
  times_.entrainment += seconds(c1, c2) - entrainment_flow;
  times_.transport += seconds(c2, c3) - (flow - entrainment_flow);
}

std::vector<MassBudget> Simulation::mass_budget_by_cover() const {
  const size_t n = model_.covers.covers().size();
  std::vector<MassBudget> out(n);
  const GroundCells& cells = dust_.cells;
  const std::vector<double> ground = cells.ground_mass_by_cover();
  const std::vector<double> pending = cells.pending_mass_by_cover();
  const std::vector<double> airborne = airborne_mass_by_cover();
  for (size_t c = 0; c < n; ++c) {
    out[c].initial = cells.initial_mass_by_cover()[c];
    out[c].ground = ground[c];
    out[c].airborne = pending[c] + airborne[c];
    out[c].deposited = dust_.deposited[c];
    out[c].removed = dust_.removed[c];
  }
  return out;
}

MassBudget Simulation::mass_budget() const {
  MassBudget total;
  for (const MassBudget& b : mass_budget_by_cover()) {
    total.initial += b.initial;
    total.ground += b.ground;
    total.airborne += b.airborne;
    total.deposited += b.deposited;
    total.removed += b.removed;
  }
  return total;
}

std::vector<double> Simulation::airborne_mass_by_cover() const {
  std::vector<double> m(model_.covers.covers().size(), 0.0);
  for (const DustCluster& d : dust_.clusters) m[size_t(source_cover(d))] += d.mass;
  return m;
}

VisibilityMetrics Simulation::metrics(const Eigen::Vector3d& eye_body,
                                      const Eigen::Vector3d& landing_point) const {
  ViewOfGround view;
  view.eye = state_.position + state_.world_from_body() * eye_body;
  view.heading = state_.heading;
  view.landing_point = landing_point;
  view.ground_z = wake_->ground_height();
  const std::vector<Cluster> c = render_clusters();
  VisibilityMetrics m = visibility_metrics(c, view);
  std::vector<std::pair<double, double>> heights, radii;
  for (const DustCluster& d : dust_.clusters) {
    m.airborne_mass += d.mass;
    heights.emplace_back(d.position.z() - view.ground_z, d.mass);
    radii.emplace_back((d.position.head<2>() - landing_point.head<2>()).norm(), d.mass);
  }
  m.cloud_height = mass_weighted_percentile(heights, 0.95);
  m.cloud_radius = mass_weighted_percentile(radii, 0.95);
  return m;
}

std::vector<ClusterView> Simulation::clusters() const {
  std::vector<ClusterView> out;
  out.reserve(dust_.clusters.size());
  for (const Cluster& c : render_clusters())
    out.push_back({c.position, c.sigma, 0.5 * c.diameter, c.count,
                   1.0 - std::exp(-central_optical_depth(c))});
  return out;
}

std::vector<Cluster> Simulation::render_clusters() const {
  std::vector<Cluster> out;
  out.reserve(dust_.clusters.size());
  for (const DustCluster& d : dust_.clusters) {
    Cluster c;
    c.position = d.position;
    c.sigma = d.sigma;
    c.count = d.count();
    c.diameter = d.diameter;
    c.color = model_.covers.covers()[size_t(source_cover(d))].albedo;
    out.push_back(c);
  }
  return out;
}

}  // namespace brownout::physics
