#pragma once
// Measurements of a free wake used by validation tests, the probe command
// and reports: disk-averaged inflow, wake contraction.

#include "physics/free_wake.h"

namespace brownout::physics {

// Area-weighted mean over the rotor disk of the induced velocity along the
// shaft, downwards positive (m/s): midpoint rule on `radial` x `azimuthal`
// stations, in the disk plane.
double disk_mean_inflow(const FreeWake& wake, size_t rotor, int radial = 12, int azimuthal = 36);

// Mean radius (m) of the tip vortices where they pass `depth` metres below
// the hub along the shaft; NaN if no filament reaches that depth.
double wake_radius_at_depth(const FreeWake& wake, size_t rotor, double depth);

}  // namespace brownout::physics
