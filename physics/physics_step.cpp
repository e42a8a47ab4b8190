#include "physics/physics_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/cluster_transport.h"
#include "physics/entrainment.h"

namespace brownout::physics {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void step(const PhysicsModel& model, PhysicsState& state, const StepInput& input, StageTimes* times) {
  PhysicsWorkspace workspace;
  step(model, state, input, workspace, times);
}

void step(const PhysicsModel& model, PhysicsState& state, const StepInput& input, PhysicsWorkspace& workspace,
          StageTimes* times) {
  const double dt = input.dt;
  const AircraftState& next = input.aircraft;
  require(dt > 0 && std::isfinite(dt), "step: dt must be > 0 s (got " + std::to_string(dt) + ")");
  require(next.position.allFinite() && std::isfinite(input.height_above_terrain),
          "step: the aircraft state must be finite");
  // A state made for another model (or for this one before it was moved)
  // would read covers that are not, or no longer, there.
  require(state.dust.cells.covers() == &model.dust.covers, "step: the state was made for another model");
  if (!state.started) {
    state.wake = start_wake(model.wake, next, input.height_above_terrain, 0.0);
    state.aircraft = next;
    state.started = true;
  }
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto c0 = clock::now();
  // 1. The wake in its own steps of delta-psi / Omega, the aircraft moved
  // linearly across the frame, over the ground plane under its end pose.
  const AircraftState from = state.aircraft;
  const double t0 = state.time, t1 = state.time + dt, h = model.wake.dt;
  const double ground_z = next.position.z() - input.height_above_terrain;
  while (state.wake.time + 0.5 * h < t1) {
    const double s = std::clamp((state.wake.time + h - t0) / dt, 0.0, 1.0);
    AircraftState mid = next;
    mid.position = from.position + s * (next.position - from.position);
    // The dust queries the wake once all of this step's wake steps are
    // done: the tree is built after the last (the one after which the
    // loop's own test fails).
    const bool last = !(state.wake.time + h + 0.5 * h < t1);
    step_wake(model.wake, state.wake, mid, mid.position.z() - ground_z, last, &workspace.wake);
  }
  state.aircraft = next;
  state.time = t1;
  const auto c1 = clock::now();
  // 2. The dust, in the air of the wake's state at the frame's end.
  double flow = 0;  // the air's share of entrainment and transport, s
  const AirAtDust air{model.wake, state.wake, &flow, &workspace.wake};
  const Eigen::Vector2d hub = rotor_hub(model.wake, state.wake, 0).head<2>();
  entrain(model.dust, state.dust, air, hub, dt, &workspace.dust);
  const double entrainment_flow = flow;
  const auto c2 = clock::now();
  transport_clusters(model.dust, state.dust, air, dt, &workspace.dust);
  recycle_clusters(model.dust, state.dust, hub);
  const auto c3 = clock::now();
  if (times) {
    times->wake += seconds(c0, c1);
    times->flow += flow;
    times->entrainment += seconds(c1, c2) - entrainment_flow;
    times->transport += seconds(c2, c3) - (flow - entrainment_flow);
  }
}

}  // namespace brownout::physics
