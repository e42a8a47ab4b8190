#include "physics/snapshot.h"

namespace brownout::physics {

std::vector<Cluster> snapshot_clusters(const PhysicsModel& model, const PhysicsState& state) {
  const DustModel& dust = model.dust;
  std::vector<Cluster> out;
  out.reserve(state.dust.clusters.size());
  for (const DustCluster& d : state.dust.clusters) {
    Cluster c;
    c.position = d.position;
    c.sigma = d.sigma;
    c.count = d.count();
    c.diameter = d.diameter;
    const GroundCover& cover = dust.covers.covers()[size_t(dust.source_cover(d))];
    c.color = cover.albedo;
    c.id = d.id;
    c.origin = d.origin;
    c.age = d.age;
    c.detail_amplitude = float(cover.detail_amplitude);
    c.detail_scale = float(cover.detail_scale);
    out.push_back(c);
  }
  return out;
}

Snapshot take_snapshot(const PhysicsModel& model, const PhysicsState& state) {
  Snapshot s;
  s.time = state.time;
  s.aircraft = state.aircraft;
  s.ground_z = state.wake.ground_z;
  s.clusters = snapshot_clusters(model, state);
  s.budget_by_cover = mass_budget_by_cover(model.dust, state.dust);
  s.budget = total_mass_budget(s.budget_by_cover);
  return s;
}

}  // namespace brownout::physics
