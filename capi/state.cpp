// The C API's simulation state: update and clusters (capi/brownout.h).
#include <cmath>
#include <string>

#include "capi/handles.h"
#include "capi/status.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

using namespace brownout;
using capi::require_argument;
using capi::require_pointer;

namespace {

// One host frame advances at most this much: beyond it a single call would
// run the wake for hours (its steps are a fraction of a revolution).
constexpr double kMaxFrameSeconds = 60.0;

Eigen::Vector3d vector3(const double v[3]) { return {v[0], v[1], v[2]}; }

bool finite3(const double v[3]) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The pose as the physics takes it, refused (naming the field) when a value
// is not finite or beyond the bounds a scene's trajectory has.
physics::AircraftState checked_pose(const brownout_pose& p, const char* function) {
  require_argument(finite3(p.position) && finite3(p.velocity) && finite3(p.acceleration) &&
                       std::isfinite(p.heading_rad) && std::isfinite(p.pitch_rad) &&
                       std::isfinite(p.roll_rad),
                   function, "pose: every value must be finite");
  physics::AircraftState s;
  s.position = vector3(p.position);
  s.velocity = vector3(p.velocity);
  s.acceleration = vector3(p.acceleration);
  s.heading = p.heading_rad;
  s.pitch = p.pitch_rad;
  s.roll = p.roll_rad;
  require_argument(s.position.cwiseAbs().maxCoeff() <= tools::kMaxCoordinate, function,
                   "pose->position: must be within " + tools::format_number(tools::kMaxCoordinate) +
                       " m of the origin");
  require_argument(s.velocity.norm() <= tools::kMaxFlightSpeed, function,
                   "pose->velocity: must be at most " +
                       tools::format_number(tools::kMaxFlightSpeed) + " m/s (got " +
                       tools::format_number(s.velocity.norm()) + ")");
  return s;
}

}  // namespace

extern "C" {

brownout_status brownout_state_create(const brownout_model* model, brownout_state** state) {
  static const char* kFunction = "brownout_state_create";
  return capi::guarded(kFunction, [&] {
    require_pointer(state, kFunction, "state");
    *state = nullptr;
    require_pointer(model, kFunction, "model");
    const capi::ModelData& m = *model->data;
    *state = new brownout_state{model->data,
                                physics::Simulation(m.aircraft, m.mass_kg, m.covers, m.options)};
  });
}

brownout_status brownout_state_destroy(brownout_state* state) {
  return capi::guarded("brownout_state_destroy", [&] { delete state; });
}

brownout_status brownout_update(brownout_state* state, const brownout_pose* pose,
                                double height_above_terrain_m, double dt_s) {
  static const char* kFunction = "brownout_update";
  return capi::guarded(kFunction, [&] {
    require_pointer(state, kFunction, "state");
    require_pointer(pose, kFunction, "pose");
    const physics::AircraftState s = checked_pose(*pose, kFunction);
    require_argument(std::isfinite(height_above_terrain_m) &&
                         std::abs(height_above_terrain_m) <= tools::kMaxHeight,
                     kFunction,
                     "height_above_terrain_m: must be finite and within " +
                         tools::format_number(tools::kMaxHeight) + " m (got " +
                         tools::format_number(height_above_terrain_m) + ")");
    require_argument(std::isfinite(dt_s) && dt_s > 0 && dt_s <= kMaxFrameSeconds, kFunction,
                     "dt_s: must be > 0 and at most " + tools::format_number(kMaxFrameSeconds) +
                         " s (got " + tools::format_number(dt_s) + ")");
    state->simulation.update(s, height_above_terrain_m, dt_s);
  });
}

brownout_status brownout_state_time(const brownout_state* state, double* time_s) {
  static const char* kFunction = "brownout_state_time";
  return capi::guarded(kFunction, [&] {
    require_pointer(state, kFunction, "state");
    require_pointer(time_s, kFunction, "time_s");
    *time_s = state->simulation.time();
  });
}

brownout_status brownout_cluster_count(const brownout_state* state, size_t* count) {
  static const char* kFunction = "brownout_cluster_count";
  return capi::guarded(kFunction, [&] {
    require_pointer(state, kFunction, "state");
    require_pointer(count, kFunction, "count");
    *count = state->simulation.dust().size();
  });
}

brownout_status brownout_read_clusters(const brownout_state* state, brownout_cluster* clusters,
                                       size_t capacity, size_t* count) {
  static const char* kFunction = "brownout_read_clusters";
  return capi::guarded(kFunction, [&] {
    require_pointer(state, kFunction, "state");
    require_pointer(count, kFunction, "count");
    const size_t needed = state->simulation.dust().size();
    if (capacity < needed) {
      *count = needed;
      throw capi::ArgumentError{BROWNOUT_ERROR_BUFFER_TOO_SMALL,
                                std::string(kFunction) + ": capacity " + std::to_string(capacity) +
                                    " is less than the " + std::to_string(needed) + " clusters"};
    }
    // No clusters: nothing to copy into, so clusters may be NULL.
    if (needed) require_pointer(clusters, kFunction, "clusters");
    size_t i = 0;
    for (const physics::ClusterView& c : state->simulation.clusters()) {
      brownout_cluster& out = clusters[i++];
      for (int k = 0; k < 3; ++k) out.position[k] = c.position[k];
      out.sigma_m = c.sigma;
      out.particle_radius_m = c.particle_radius;
      out.count = c.count;
      out.opacity = c.opacity;
      out.id = c.id;
      out.age_s = c.age;
      for (int k = 0; k < 3; ++k) out.origin[k] = c.origin[k];
    }
    *count = i;
  });
}

}  // extern "C"
