#pragma once
// The dust's changing state: ground cells, clusters and the mass ledger.
// The dust steps advance it (entrain in entrainment.cpp, transport and
// recycle in cluster_transport.cpp); DustModel is what they read.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "physics/cluster_transport.h"
#include "physics/dust_model.h"
#include "physics/entrainment.h"
#include "physics/free_wake.h"

namespace brownout::physics {

struct DustState {
  // The cells read their covers from the model, which must outlive them.
  explicit DustState(const DustModel& model)
      : cells(model.cell_size, &model.covers),
        deposited(model.covers.covers().size(), 0.0),
        removed(model.covers.covers().size(), 0.0) {}

  GroundCells cells;
  std::vector<DustCluster> clusters;
  // Airborne (clusters and cells' pending mass) + ground + deposited +
  // removed = the cells' initial mass, per cover, kg.
  std::vector<double> deposited;  // settled back on the ground
  std::vector<double> removed;    // recycled far from the aircraft, or evicted at the budget
  std::uint64_t next_id = 1;      // the id the next cluster released gets (DustCluster::id)
};

// Takes cluster i out (the last takes its place: order is not kept), its
// mass entered in `ledger` (state.deposited or state.removed) under its cover.
inline void remove_cluster(const DustModel& model, DustState& state, size_t i, std::vector<double>& ledger) {
  ledger[size_t(model.source_cover(state.clusters[i]))] += state.clusters[i].mass;
  state.clusters[i] = state.clusters.back();
  state.clusters.pop_back();
}

// Buffers the dust's steps reuse (they keep their capacity from step to
// step): the caller's, one per step running at a time. Nothing in them
// carries over from one step to the next: a fresh one gives the same bits.
struct DustScratch {
  std::vector<Eigen::Vector3d> at, air;  // query points, and the air there
  std::vector<double> decay;             // e^{-dt/tau} of each size class
  std::vector<GroundCell*> active;       // the cells that can lift
  std::vector<DustCluster> released;     // this step's new clusters
  struct Candidate {                     // a cluster the budget may evict
    double distance2;                    // from the hub, m^2
    uint32_t index;
  };
  std::vector<Candidate> candidates;
  std::vector<uint32_t> evicted;
};

// The air as the dust reads it: the wake's velocity (the free vortices by
// the tree code, the wall jet, the wind) at a batch of points.
struct AirAtDust {
  const WakeModel& wake;
  const WakeState& state;
  double* seconds = nullptr;       // if set, the wall time of every query is added to it
  WakeScratch* scratch = nullptr;  // the wake's buffers for the queries (null: their own)
  void at(std::span<const Eigen::Vector3d> p, std::span<Eigen::Vector3d> out) const;
  double ground_z() const { return state.ground_z; }  // the one ground plane, m
};

}  // namespace brownout::physics
