#pragma once
// The dust's mass ledger (docs/model.md, Mass budget): airborne + ground +
// deposited + removed = initial, at every step, in all and for each cover.

#include <vector>

#include "physics/dust_model.h"
#include "physics/dust_state.h"

namespace brownout::physics {

struct MassBudget {
  double initial = 0;    // loose material in every ground cell created, kg
  double ground = 0;     // still on the ground, kg
  double airborne = 0;   // in clusters and lifted-but-pending, kg
  double deposited = 0;  // settled back on the ground, kg
  double removed = 0;    // recycled far behind the aircraft, kg
};

// Mass in the clusters by the cover each was lifted from, kg (index into
// model.covers.covers()).
std::vector<double> airborne_mass_by_cover(const DustModel& model, const DustState& state);
// The ledger per cover of the map.
std::vector<MassBudget> mass_budget_by_cover(const DustModel& model, const DustState& state);
// The covers' ledgers summed.
MassBudget total_mass_budget(const std::vector<MassBudget>& by_cover);

}  // namespace brownout::physics
