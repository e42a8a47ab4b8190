#pragma once
// A sweep's chart: one figure (a CSV column) against one axis, with a line
// per value of a second axis when given, as a PNG with axis labels, ticks
// and a legend (tools/job/plot_canvas.h). Cases that failed or never reached
// the figure (a blank cell) are left out.

#include <optional>
#include <string>
#include <vector>

#include "render/image.h"

namespace brownout::tools {

struct SweepPlotRequest {
  std::string figure;                // the column plotted upwards
  std::string x_key;                 // the axis across
  std::optional<std::string> series;  // one line per value of this axis
};

// `header` and `rows` are the CSV's cells. Axis values that all start with
// a number ("22000 lb") are placed by it; otherwise evenly, in the order
// first met. InputError naming the option when a column is not there.
render::Image plot_sweep(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                         const SweepPlotRequest& request, int width = 960, int height = 540);

}  // namespace brownout::tools
