#include "tools/metrics_plot.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace brownout::tools {
namespace {

void put(render::Image& img, int x, int y, const std::uint8_t c[3]) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.pixel(x, y);
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
  p[3] = 255;
}

// A line two pixels thick (Bresenham, doubled vertically).
void line(render::Image& img, int x0, int y0, int x1, int y1, const std::uint8_t c[3]) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    put(img, x0, y0, c);
    put(img, x0, y0 + 1, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

// Text with stb_easy_font's bitmap quads, scaled up `scale` times.
void text(render::Image& img, int x, int y, const std::string& s, const std::uint8_t c[3], int scale = 2) {
  static char buffer[60000];
  std::string copy = s;
  unsigned char colour[4] = {c[0], c[1], c[2], 255};
  const int quads = stb_easy_font_print(0, 0, copy.data(), colour, buffer, sizeof buffer);
  const float* v = reinterpret_cast<const float*>(buffer);
  for (int q = 0; q < quads; ++q, v += 16) {  // 4 vertices of x, y, z, colour
    const int x0 = int(v[0]), y0 = int(v[1]), x1 = int(v[8]), y1 = int(v[9]);
    for (int yy = y0 * scale; yy < y1 * scale; ++yy)
      for (int xx = x0 * scale; xx < x1 * scale; ++xx) put(img, x + xx, y + yy, c);
  }
}

}  // namespace

render::Image plot_metrics(const std::vector<MetricsRow>& rows, int width, int height) {
  render::Image img{width, height, std::vector<std::uint8_t>(size_t(width) * height * 4, 255)};
  const int left = 60, right = width - 20, top = 70, bottom = height - 40;
  const double t_end = rows.empty() ? 1.0 : std::max(rows.back().t, 1e-9);
  double mass_max = 1e-30;
  for (const auto& r : rows) mass_max = std::max(mass_max, r.m.airborne_mass);
  auto X = [&](double t) { return left + int(std::lround((right - left) * t / t_end)); };
  auto Y = [&](double v) { return bottom - int(std::lround((bottom - top) * std::clamp(v, 0.0, 1.0))); };
  const std::uint8_t grid[3] = {225, 225, 225}, axis[3] = {60, 60, 60};
  for (int k = 0; k <= 10; ++k) line(img, left, Y(k / 10.0), right, Y(k / 10.0), grid);
  for (double t = 0; t <= t_end + 1e-9; t += 5.0) line(img, X(t), top, X(t), bottom, grid);
  line(img, left, bottom, right, bottom, axis);
  line(img, left, top, left, bottom, axis);
  const std::uint8_t colours[4][3] = {{30, 90, 200}, {40, 160, 60}, {210, 50, 40}, {130, 130, 130}};
  // Labels: the y axis 0..1, time every 5 s, a legend across the top.
  for (int k = 0; k <= 10; k += 5) {
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", k / 10.0);
    text(img, left - 44, Y(k / 10.0) - 6, label, axis);
  }
  for (double t = 0; t <= t_end + 1e-9; t += 5.0) {
    char label[16];
    std::snprintf(label, sizeof label, "%g", t);
    text(img, X(t) - 6, bottom + 8, label, axis);
  }
  text(img, right - 90, bottom + 24, "time (s)", axis);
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
      for (int dy = 0; dy < 4; ++dy) put(img, lx + dx, ly + 6 + dy, colours[sidx]);
    text(img, lx + 30, ly, name, axis);
    lx += w;
  }
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    const double va[4] = {a.m.landing_transmittance, a.m.horizon_transmittance,
                          a.m.ground_visible_fraction, a.m.airborne_mass / mass_max};
    const double vb[4] = {b.m.landing_transmittance, b.m.horizon_transmittance,
                          b.m.ground_visible_fraction, b.m.airborne_mass / mass_max};
    for (int s = 0; s < 4; ++s) line(img, X(a.t), Y(va[s]), X(b.t), Y(vb[s]), colours[s]);
  }
  return img;
}

}  // namespace brownout::tools
