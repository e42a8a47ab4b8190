#include "tools/cli/metrics_plot.h"

#include "tools/job/plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace brownout::tools {

render::Image plot_metrics(const std::vector<MetricsRow>& rows, int width, int height) {
  render::Image img = blank_canvas(width, height);
  const int left = 60, right = width - 20, top = 70, bottom = height - 40;
  const double t_end = rows.empty() ? 1.0 : std::max(rows.back().t, 1e-9);
  double mass_max = 1e-30;
  for (const auto& r : rows) mass_max = std::max(mass_max, r.m.airborne_mass);
  auto X = [&](double t) { return left + int(std::lround((right - left) * t / t_end)); };
  auto Y = [&](double v) { return bottom - int(std::lround((bottom - top) * std::clamp(v, 0.0, 1.0))); };
  const std::uint8_t grid[3] = {225, 225, 225}, axis[3] = {60, 60, 60};
  for (int k = 0; k <= 10; ++k) draw_line(img, left, Y(k / 10.0), right, Y(k / 10.0), grid);
  for (double t = 0; t <= t_end + 1e-9; t += 5.0) draw_line(img, X(t), top, X(t), bottom, grid);
  draw_line(img, left, bottom, right, bottom, axis);
  draw_line(img, left, top, left, bottom, axis);
  const std::uint8_t colours[4][3] = {{30, 90, 200}, {40, 160, 60}, {210, 50, 40}, {130, 130, 130}};
  // Labels: the y axis 0..1, time every 5 s, a legend across the top.
  for (int k = 0; k <= 10; k += 5) {
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", k / 10.0);
    draw_text(img, left - 44, Y(k / 10.0) - 6, label, axis);
  }
  for (double t = 0; t <= t_end + 1e-9; t += 5.0) {
    char label[16];
    std::snprintf(label, sizeof label, "%g", t);
    draw_text(img, X(t) - 6, bottom + 8, label, axis);
  }
  draw_text(img, right - 90, bottom + 24, "time (s)", axis);
  const char* names[4] = {"T eye-landing point", "T horizon", "ground visible (T>0.5)", nullptr};
  char mass_label[64];
  std::snprintf(mass_label, sizeof mass_label, "airborne mass / %.3g kg", mass_max);
  int lx = left, ly = 10;
  for (int sidx = 0; sidx < 4; ++sidx) {
    const std::string name = sidx < 3 ? names[sidx] : mass_label;
    const int w = 30 + 12 * int(name.size()) + 24;
    if (lx + w > right && lx > left) {  // wrap the legend
      lx = left;
      ly += 24;
    }
    for (int dx = 0; dx < 24; ++dx)
      for (int dy = 0; dy < 4; ++dy) put_pixel(img, lx + dx, ly + 6 + dy, colours[sidx]);
    draw_text(img, lx + 30, ly, name, axis);
    lx += w;
  }
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    const double va[4] = {a.m.landing_transmittance, a.m.horizon_transmittance,
                          a.m.ground_visible_fraction, a.m.airborne_mass / mass_max};
    const double vb[4] = {b.m.landing_transmittance, b.m.horizon_transmittance,
                          b.m.ground_visible_fraction, b.m.airborne_mass / mass_max};
    for (int s = 0; s < 4; ++s) draw_line(img, X(a.t), Y(va[s]), X(b.t), Y(vb[s]), colours[s]);
  }
  return img;
}

}  // namespace brownout::tools
