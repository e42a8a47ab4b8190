#pragma once
// A scene's flight through the dust physics: the host-simulation API driven
// at 60 Hz along the scene's trajectory (or hover), as a flight simulator
// would drive it. Used by render, snapshot and metrics alike.

#include <memory>

#include "physics/simulation.h"
#include "tools/scene/scene.h"

namespace brownout::tools {

// The simulation options of a scene with flow and dust sections: the dust
// section's, with the flow's air, wind, wake (when the scene sets it) and
// external flow (which points into the scene).
physics::SimulationOptions simulation_options(const Scene& scene);

class FlightJob {
 public:
  static constexpr double kHostRate = 60.0;  // update calls per second, as an image generator's frame rate

  // The scene must have flow and dust sections.
  explicit FlightJob(const Scene& scene);

  // Advances to time t (s) in updates of exactly 1/60 s: to update number
  // round(60 t). However the calls are spaced (every frame, or a jump to
  // the first frame a resumed render lacks), the same updates run, so the
  // results are bit-identical.
  void advance_to(double t);
  double time() const { return double(steps_) / kHostRate; }
  const physics::Simulation& simulation() const { return *sim_; }
  physics::AircraftState state() const { return scene_.flow->state_at(time()); }
  physics::VisibilityMetrics metrics() const;

 private:
  const Scene& scene_;
  std::unique_ptr<physics::Simulation> sim_;
  long steps_ = 0;
};

}  // namespace brownout::tools
