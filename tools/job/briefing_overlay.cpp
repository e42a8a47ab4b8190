#include "tools/job/briefing_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace brownout::tools {

std::vector<std::string> overlay_lines(const OverlayOptions& o, const OverlayValues& v) {
  std::vector<std::string> lines;
  char buf[96];
  if (o.time) {
    std::snprintf(buf, sizeof buf, "T+ %5.1f s", v.t);
    lines.push_back(buf);
  }
  if (o.radar_altitude) {
    // Radar altitude in whole feet (as the altimeter reads), metres beside.
    std::snprintf(buf, sizeof buf, "RALT %4.0f ft", std::max(v.radar_altitude, 0.0) / 0.3048);
    lines.push_back(buf);
  }
  if (o.ground_speed) {
    std::snprintf(buf, sizeof buf, "GS %5.1f kt", v.ground_speed / (1852.0 / 3600.0));
    lines.push_back(buf);
  }
  if (o.visibility && v.visibility) {
    std::snprintf(buf, sizeof buf, "GROUND VIS %3.0f%%", 100.0 * *v.visibility);
    lines.push_back(buf);
  }
  if (o.visibility && v.landing_transmittance) {
    if (v.landing_in_view)
      std::snprintf(buf, sizeof buf, "LZ T %4.2f", *v.landing_transmittance);
    else
      std::snprintf(buf, sizeof buf, "LZ OUT OF VIEW");
    lines.push_back(buf);
  }
  return lines;
}

void draw_overlay(render::Image& image, const render::TextRenderer& text, const OverlayOptions& o,
                  const OverlayValues& v) {
  const std::vector<std::string> lines = overlay_lines(o, v);
  if (lines.empty()) return;
  const double h = std::max(8.0, o.scale * image.height / 24.0);
  const int line = int(std::lround(1.25 * h)), pad = int(std::lround(0.4 * h));
  int w = 0;
  for (const std::string& l : lines) w = std::max(w, text.width(h, l));
  const int x0 = pad, y0 = pad;
  render::shade_rect(image, x0, y0, x0 + w + 2 * pad, y0 + int(lines.size()) * line + pad, 0.55f);
  const Eigen::Vector3f green(0.55f, 1.0f, 0.55f);  // a HUD's green
  for (size_t i = 0; i < lines.size(); ++i)
    text.draw(image, x0 + pad, y0 + pad / 2 + int(i) * line + text.ascent(h), h, lines[i], green);
}

}  // namespace brownout::tools
