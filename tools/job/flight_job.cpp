#include "tools/job/flight_job.h"

#include <cmath>

#include "common/error.h"

namespace brownout::tools {

physics::SimulationOptions simulation_options(const Scene& scene) {
  const FlowScene& f = *scene.flow;
  physics::SimulationOptions o = scene.dust->options;
  o.air = f.air;
  o.wind = f.wind;
  o.wake = f.wake;
  o.external = f.external.get();
  return o;
}

FlightJob::FlightJob(const Scene& scene) : scene_(scene) {
  const FlowScene& f = *scene.flow;
  sim_ = std::make_unique<physics::Simulation>(f.aircraft, f.mass_kg, scene.dust->covers, simulation_options(scene));
}

void FlightJob::advance_to(double t) {
  const long target = std::lround(t * kHostRate);
  while (steps_ < target) {
    const physics::AircraftState s = scene_.flow->state_at(double(steps_ + 1) / kHostRate);
    try {
      sim_->update(s, s.position.z() - scene_.flow->ground_below(s.position), 1.0 / kHostRate);
    } catch (const physics::WakeDivergence& e) {
      throw SystemError(scene_.file.string() + ": " + e.what());
    }
    ++steps_;
  }
}

physics::VisibilityMetrics FlightJob::metrics() const {
  return sim_->metrics(scene_.flow->aircraft.pilot_eye_body, scene_.dust->landing_point);
}

}  // namespace brownout::tools
