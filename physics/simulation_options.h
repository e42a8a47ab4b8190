#pragma once
// The options of a dust simulation, each with its default (the one place
// it is given): the wake's, the atmosphere and wind, the cluster budget
// and the dust steps' parameters.

#include <cstddef>

#include "physics/atmosphere.h"
#include "physics/free_wake.h"
#include "physics/wind.h"

namespace brownout::physics {

struct SimulationOptions {
  Atmosphere air;
  Wind wind;
  WakeOptions wake;                        // the wake's own defaults
  const ExternalFlow* external = nullptr;  // not owned
  size_t cluster_budget = 20000;           // clusters at most
  double cell_size = 0.0;                  // ground cell side, m; 0: R / 2
  double active_radius = 5.0;              // cells within this many R of the hub can lift
  double recycle_radius = 12.0;            // clusters beyond this many R are removed
  double emission_interval = 0.25;         // a cell releases its lifted mass as a cluster this often, s
  double atmospheric_diffusivity = 0.05;   // K of calm air, m^2/s
  double turbulence_coefficient = 0.02;    // K_wake = c |u_wake| sigma: 10% intensity x 0.2 sigma mixing length
  double max_sigma = 40.0;                 // spread stops growing here, m
};

}  // namespace brownout::physics
