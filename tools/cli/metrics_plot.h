#pragma once
// A plot of the visibility metrics against time, as a PNG: the three
// transmittance-like series on a 0..1 axis, airborne mass scaled to its
// maximum, with a legend and axis labels (stb_easy_font's bitmap font).

#include <vector>

#include "physics/visibility.h"
#include "render/image.h"

namespace brownout::tools {

struct MetricsRow {
  double t;
  physics::VisibilityMetrics m;
  double radar_altitude;
  std::vector<double> airborne_by_cover;  // kg, per ground cover (Simulation::airborne_mass_by_cover)
};

// Series colours: landing transmittance blue, horizon green, visible
// fraction red, airborne mass (scaled) grey; grid lines every 0.1 and every
// 5 s.
render::Image plot_metrics(const std::vector<MetricsRow>& rows, int width = 960, int height = 540);

}  // namespace brownout::tools
