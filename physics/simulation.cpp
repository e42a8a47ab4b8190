#include "physics/simulation.h"

#include <cmath>

#include "physics/obscuration.h"
#include "physics/deterministic_math.h"

namespace brownout::physics {

Simulation::Simulation(AircraftSpec aircraft, double mass_kg, GroundCoverMap covers,
                       SimulationOptions options)
    : model_(build_physics_model(std::move(aircraft), mass_kg, std::move(covers), options)),
      state_(model_) {}

void Simulation::update(const AircraftState& next, double hat, double dt) {
  step(model_, state_, StepInput{next, hat, dt}, workspace_, &times_);
}

VisibilityMetrics Simulation::metrics(const Eigen::Vector3d& eye_body,
                                      const Eigen::Vector3d& landing_point) const {
  const AircraftState& pose = state_.aircraft;
  ViewOfGround view;
  view.eye = pose.position + pose.world_from_body() * eye_body;
  view.heading = pose.heading;
  view.landing_point = landing_point;
  view.ground_z = state_.wake.ground_z;
  const std::vector<Cluster> c = render_clusters();
  VisibilityMetrics m = visibility_metrics(c, view);
  std::vector<std::pair<double, double>> heights, radii;
  for (const DustCluster& d : state_.dust.clusters) {
    m.airborne_mass += d.mass;
    heights.emplace_back(d.position.z() - view.ground_z, d.mass);
    radii.emplace_back((d.position.head<2>() - landing_point.head<2>()).norm(), d.mass);
  }
  m.cloud_height = mass_weighted_percentile(heights, 0.95);
  m.cloud_radius = mass_weighted_percentile(radii, 0.95);
  return m;
}

std::vector<ClusterView> Simulation::clusters() const {
  // Straight from the state, in one pass: a host asks every frame.
  std::vector<ClusterView> out(state_.dust.clusters.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const DustCluster& d = state_.dust.clusters[i];
    Cluster c;  // for its optical depth (obscuration.h)
    c.sigma = d.sigma;
    c.count = d.count();
    c.diameter = d.diameter;
    // (Past tau 40, e^-tau is below half an ulp of 1: the opacity is 1.)
    const double tau0 = central_optical_depth(c);
    out[i] = {d.position, d.sigma, 0.5 * d.diameter, c.count, tau0 > 40.0 ? 1.0 : 1.0 - dmath::exp(-tau0),
              d.id,       d.age,           d.origin};
  }
  return out;
}

}  // namespace brownout::physics
