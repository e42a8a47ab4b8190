#pragma once
// Entrainment: a fixed world grid of ground cells, each holding the cover
// under its centre and a finite loading of that cover's loose material, per
// size bin, lifted where the threshold criterion passes (docs/model.md,
// Entrainment). Cells are created the first time the aircraft comes near
// them, so the ground is unbounded and its initial mass is known.

#include <Eigen/Dense>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "physics/ground_cover.h"
#include "physics/ground_cover_map.h"

namespace brownout::physics {

// Up to this many particle sizes per cover.
inline constexpr int kMaxSizeBins = 8;

struct GroundCell {
  int cover = GroundCoverMap::kBare;  // index into the map's covers, or bare
  double mass[kMaxSizeBins] = {};     // loose material left, per size bin of its cover, kg
  double pending[kMaxSizeBins] = {};  // lifted, not yet released as a cluster, kg
  double since_emit = 0.0;            // s since this cell last released its clusters
};

class GroundCells {
 public:
  // `map` (not owned, outliving the cells) says which cover each cell holds;
  // a cell starts with its cover's surface loading, split by size bin.
  GroundCells(double cell_size, const GroundCoverMap* map);

  // The cell containing p (created, with its initial loading, on first use).
  GroundCell& at(const Eigen::Vector2d& p);
  Eigen::Vector2d centre_of(const Eigen::Vector2d& p) const;
  double cell_size() const { return size_; }
  double cell_area() const { return size_ * size_; }
  const GroundCoverMap* covers() const { return map_; }  // the map the cells read
  // Every cell centre within `radius` of p (creating them).
  std::vector<Eigen::Vector2d> centres_near(const Eigen::Vector2d& p, double radius) const;

  double initial_mass() const;  // of every cell created so far, kg
  double ground_mass() const;   // left on the ground, kg
  double pending_mass() const;  // lifted, waiting to be released, kg
  // The same per cover of the map (its index), kg.
  const std::vector<double>& initial_mass_by_cover() const { return initial_; }
  std::vector<double> ground_mass_by_cover() const;
  std::vector<double> pending_mass_by_cover() const;

 private:
  std::int64_t key(const Eigen::Vector2d& p) const;
  double size_;
  const GroundCoverMap* map_;
  std::unordered_map<std::int64_t, GroundCell> cells_;
  std::vector<double> initial_;  // per cover, kg
};

struct DustModel;
struct DustState;
struct DustScratch;
struct AirAtDust;

// The entrainment step: the cells within model.options.active_radius R of the hub
// lift what the flux law gives at their cover's displacement height (the
// air from `air`, u* by the log law over the cover's roughness), and every
// emission_interval release what they lifted as one cluster per size. At
// the cluster budget the cluster farthest from the hub makes room (its mass
// to state.removed). `scratch`: the step's buffers (null: its own).
void entrain(const DustModel& model, DustState& state, const AirAtDust& air, const Eigen::Vector2d& hub, double dt,
             DustScratch* scratch = nullptr);

}  // namespace brownout::physics
