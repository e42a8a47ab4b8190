#include "physics/mass_budget.h"

namespace brownout::physics {

std::vector<double> airborne_mass_by_cover(const DustModel& model, const DustState& state) {
  std::vector<double> m(model.covers.covers().size(), 0.0);
  for (const DustCluster& d : state.clusters) m[size_t(model.source_cover(d))] += d.mass;
  return m;
}

std::vector<MassBudget> mass_budget_by_cover(const DustModel& model, const DustState& state) {
  const size_t n = model.covers.covers().size();
  std::vector<MassBudget> out(n);
  const GroundCells& cells = state.cells;
  const std::vector<double> ground = cells.ground_mass_by_cover();
  const std::vector<double> pending = cells.pending_mass_by_cover();
  const std::vector<double> airborne = airborne_mass_by_cover(model, state);
  for (size_t c = 0; c < n; ++c) {
    out[c].initial = cells.initial_mass_by_cover()[c];
    out[c].ground = ground[c];
    out[c].airborne = pending[c] + airborne[c];
    out[c].deposited = state.deposited[c];
    out[c].removed = state.removed[c];
  }
  return out;
}

MassBudget total_mass_budget(const std::vector<MassBudget>& by_cover) {
  MassBudget total;
  for (const MassBudget& b : by_cover) {
    total.initial += b.initial;
    total.ground += b.ground;
    total.airborne += b.airborne;
    total.deposited += b.deposited;
    total.removed += b.removed;
  }
  return total;
}

}  // namespace brownout::physics
