#pragma once
// The dust model: what stays fixed over a flight, built once from the
// aircraft, the ground cover and the options, and read, never written, by
// the dust steps (entrainment.cpp, cluster_transport.cpp): one model can
// serve several states, from several threads. The changing part is
// DustState.

#include <cstddef>
#include <vector>

#include "physics/cluster_transport.h"
#include "physics/ground_cover.h"
#include "physics/ground_cover_map.h"
#include "physics/rotor.h"
#include "physics/simulation_options.h"

namespace brownout::physics {

// One size bin of one cover: a cluster's `bin` indexes these, so it keeps
// its size, density and colour whatever cover it flies over.
struct SizeClass {
  int cover = 0;          // index into the map's covers
  double diameter = 0;    // D, m
  double terminal = 0;    // settling speed in still air, m/s
  double tau = 0;         // response time at that slip, s
  GroundCover at_size;    // the cover at this size, for its threshold and flux
  double threshold = 0;   // its threshold friction velocity u*t, m/s (fixed for the flight: computed once)
};

struct DustModel {
  GroundCoverMap covers;
  SimulationOptions options;        // the atmosphere, wind, budget and the steps' parameters
  std::vector<SizeClass> classes;   // every size bin of every cover, in cover order
  std::vector<size_t> first_class;  // per cover, its first class; then classes.size()
  double reference_radius = 1;      // the largest rotor's radius R, m
  double cell_size = 0.5;           // ground cell side, m (options.cell_size, or R / 2)

  // The cover a cluster was lifted from (index into covers.covers()).
  int source_cover(const DustCluster& d) const { return classes[size_t(d.bin)].cover; }
};

// Checks the inputs (std::invalid_argument naming the value and the cover)
// and builds the model: each cover's sizes settle and respond at their own
// speeds. The mass is checked here for the simulation as a whole.
DustModel build_dust_model(const AircraftSpec& aircraft, double mass_kg, GroundCoverMap covers,
                           const SimulationOptions& options);

}  // namespace brownout::physics
