#include "tools/job/comparison_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace brownout::tools {
namespace {

using Color = Eigen::Vector3f;
const Color kSeries[2] = {Color(1.0f, 0.62f, 0.15f), Color(0.30f, 0.80f, 1.0f)};  // orange, sky blue

void put(render::Image& img, int x, int y, const Color& c, float a = 1.0f) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.pixel(x, y);
  for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(p[k] * (1 - a) + 255.0f * c[k] * a));
  p[3] = 255;
}

// A line two pixels wide (Bresenham, doubled vertically).
void line(render::Image& img, int x0, int y0, int x1, int y1, const Color& c) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    put(img, x0, y0, c);
    put(img, x0, y0 + 1, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void label_panel(render::Image& img, int x, const std::string& text, const Color& c,
                 const render::TextRenderer& font, int panel_height) {
  const double h = std::max(10.0, panel_height / 18.0);
  const int pad = int(0.35 * h), w = font.width(h, text);
  const int top = pad;
  render::shade_rect(img, x + pad, top, x + 3 * pad + w, top + int(1.3 * h) + pad, 0.6f);
  font.draw(img, x + 2 * pad, top + pad / 2 + font.ascent(h), h, text, c);
}

}  // namespace

int comparison_strip_height(int panel_height) { return std::max(64, panel_height / 3) & ~1; }

render::Image compose_comparison(const render::Image& left, const render::Image& right,
                                 const ComparisonSeries& a, const ComparisonSeries& b, double fps,
                                 int frame_count, const render::TextRenderer& text) {
  const int w = left.width, h = left.height, strip = comparison_strip_height(h);
  render::Image out;
  out.width = 2 * w;
  out.height = h + strip;
  out.rgba.assign(size_t(out.width) * out.height * 4, 0);
  for (int y = 0; y < h; ++y) {
    std::memcpy(out.pixel(0, y), left.pixel(0, y), size_t(w) * 4);
    std::memcpy(out.pixel(w, y), right.pixel(0, y), size_t(w) * 4);
  }
  // A dark strip with a 0..1 axis, grid lines at 0.5 and every 5 s.
  const Color background(0.08f, 0.08f, 0.09f), grid(0.25f, 0.25f, 0.27f), ink(0.85f, 0.85f, 0.85f);
  for (int y = h; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) put(out, x, y, background);
  for (int y = 0; y < h; ++y) put(out, w, y, Color(0, 0, 0));  // the seam between the panels
  const double fh = std::max(9.0, strip / 6.0);
  const int left_margin = int(4.5 * fh), right_margin = int(1.0 * fh);
  const int top = h + int(1.9 * fh), bottom = out.height - int(1.6 * fh);  // the legend row above
  const int x0 = left_margin, x1 = out.width - right_margin;
  const double duration = std::max(frame_count - 1, 1) / fps;
  auto X = [&](double t) { return x0 + int(std::lround((x1 - x0) * t / duration)); };
  auto Y = [&](double v) { return bottom - int(std::lround((bottom - top) * std::clamp(v, 0.0, 1.0))); };
  for (double v : {0.0, 0.5, 1.0}) {
    for (int x = x0; x <= x1; ++x) put(out, x, Y(v), grid);
    char buf[8];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    text.draw(out, x0 - text.width(fh, buf) - int(0.4 * fh), Y(v) + int(0.35 * fh), fh, buf, ink);
  }
  const double step = duration > 60 ? 10 : 5;
  for (double t = 0; t <= duration + 1e-9; t += step) {
    for (int y = top; y <= bottom; ++y) put(out, X(t), y, grid);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g s", t);
    text.draw(out, X(t) - text.width(fh, buf) / 2, bottom + int(1.2 * fh), fh, buf, ink);
  }
  const ComparisonSeries* series[2] = {&a, &b};
  for (int s = 0; s < 2; ++s) {
    const std::vector<double>& v = series[s]->transmittance;
    for (size_t k = 1; k < v.size(); ++k)
      line(out, X((k - 1) / fps), Y(v[k - 1]), X(k / fps), Y(v[k]), kSeries[s]);
    if (v.size() == 1) put(out, X(0), Y(v[0]), kSeries[s]);
  }
  // Legend: what the strip shows, and which colour is which aircraft.
  const std::string title = "eye-to-landing-point transmittance";
  const int legend_y = h + int(1.3 * fh);
  text.draw(out, x0, legend_y, fh, title, ink);
  int lx = x0 + int(1.5 * fh) + text.width(fh, title);
  const int mark_y = legend_y - int(0.35 * fh);
  for (int s = 0; s < 2; ++s) {
    for (int x = lx; x < lx + int(1.5 * fh); ++x) put(out, x, mark_y, kSeries[s]), put(out, x, mark_y + 1, kSeries[s]);
    lx += int(2.0 * fh);
    text.draw(out, lx, legend_y, fh, series[s]->label, kSeries[s]);
    lx += text.width(fh, series[s]->label) + int(1.5 * fh);
  }
  label_panel(out, 0, a.label, kSeries[0], text, h);
  label_panel(out, w, b.label, kSeries[1], text, h);
  return out;
}

}  // namespace brownout::tools
