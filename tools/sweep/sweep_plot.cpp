#include "tools/sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "common/error.h"
#include "tools/job/plot_canvas.h"

namespace brownout::tools {
namespace {

size_t column_of(const std::vector<std::string>& header, const std::string& name, const char* option) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string known;
  for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
  throw InputError(std::string("command line: ") + option + ": no column '" + name + "' (columns: " + known + ")");
}

// The number a cell starts with ("22000 lb" -> 22000), if it does.
std::optional<double> leading_number(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Where each distinct value of a column goes along an axis.
struct AxisPlacement {
  std::vector<std::string> labels;  // distinct values, in the order first met
  std::map<std::string, double> position;
  bool numeric = true;
  double lo = 0, hi = 1;
};

AxisPlacement place(const std::vector<std::vector<std::string>>& rows, size_t column) {
  AxisPlacement a;
  for (const auto& r : rows)
    if (!a.position.count(r[column])) {
      a.position[r[column]] = 0;
      a.labels.push_back(r[column]);
      a.numeric = a.numeric && leading_number(r[column]).has_value();
    }
  for (size_t i = 0; i < a.labels.size(); ++i)
    a.position[a.labels[i]] = a.numeric ? *leading_number(a.labels[i]) : double(i);
  a.lo = 1e300;
  a.hi = -1e300;
  for (const auto& [label, p] : a.position) {
    a.lo = std::min(a.lo, p);
    a.hi = std::max(a.hi, p);
  }
  if (a.labels.empty()) a.lo = 0, a.hi = 1;
  // Half a step (named values) or a twentieth of the span (numbers) on each
  // side, so the end points and their labels stay inside the frame.
  const double margin = a.hi - a.lo < 1e-12 ? 0.5 : a.numeric ? 0.05 * (a.hi - a.lo) : 0.5;
  a.lo -= margin;
  a.hi += margin;
  return a;
}

}  // namespace

render::Image plot_sweep(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                         const SweepPlotRequest& request, int width, int height) {
  const size_t fy = column_of(header, request.figure, "--figure");
  const size_t fx = column_of(header, request.x_key, "--x");
  // The series' column; the figure's own column means no series.
  const size_t fs_column = request.series ? column_of(header, *request.series, "--series") : fy;
  const bool by_series = request.series.has_value();
  std::vector<std::vector<std::string>> usable;
  for (const auto& r : rows)
    if (r.size() == header.size()) usable.push_back(r);
  const AxisPlacement x = place(usable, fx);
  // The figure's range, from 0 so that bars of time and mass read true.
  double y_hi = 0, y_lo = 0;
  for (const auto& r : usable)
    if (const auto v = leading_number(r[fy])) y_hi = std::max(y_hi, *v), y_lo = std::min(y_lo, *v);
  if (y_hi - y_lo < 1e-12) y_hi = y_lo + 1;

  render::Image img = blank_canvas(width, height);
  const int left = 90, right = width - 30, top = 80, bottom = height - 70;
  auto X = [&](double v) { return left + int(std::lround((right - left) * (v - x.lo) / (x.hi - x.lo))); };
  auto Y = [&](double v) { return bottom - int(std::lround((bottom - top) * (v - y_lo) / (y_hi - y_lo))); };
  const std::uint8_t grid[3] = {225, 225, 225}, axis[3] = {60, 60, 60};
  // Grid and labels: five steps up, each axis value across.
  for (int k = 0; k <= 5; ++k) {
    const double v = y_lo + (y_hi - y_lo) * k / 5.0;
    draw_line(img, left, Y(v), right, Y(v), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", v);
    draw_text(img, 8, Y(v) - 6, label, axis);
  }
  // Numeric axes with many values label every n-th, so labels do not overlap.
  const size_t every = std::max<size_t>(1, x.labels.size() / 12);
  for (size_t i = 0; i < x.labels.size(); i += every) {
    const int px = X(x.position.at(x.labels[i]));
    draw_line(img, px, top, px, bottom, grid);
    draw_text(img, px - 6 * int(std::min<size_t>(x.labels[i].size(), 14)) / 2, bottom + 8, x.labels[i].substr(0, 14), axis);
  }
  draw_line(img, left, bottom, right, bottom, axis);
  draw_line(img, left, top, left, bottom, axis);
  draw_text(img, left, 8, request.figure + " against " + request.x_key, axis, 3);
  draw_text(img, (left + right) / 2 - 6 * int(request.x_key.size()) / 2, bottom + 34, request.x_key, axis);

  // One series per value of the second axis (or one in all), points joined
  // in the order of the first axis.
  static const std::uint8_t colours[8][3] = {{30, 90, 200}, {210, 50, 40}, {40, 160, 60},  {150, 60, 170},
                                             {230, 140, 20}, {20, 160, 170}, {120, 80, 40}, {90, 90, 90}};
  const AxisPlacement s = by_series ? place(usable, fs_column) : AxisPlacement{{""}, {{"", 0}}, false, 0, 1};
  int lx = left, ly = 40;
  for (size_t si = 0; si < s.labels.size(); ++si) {
    const std::uint8_t* c = colours[si % 8];
    std::vector<std::pair<double, double>> points;
    for (const auto& r : usable)
      if (!by_series || r[fs_column] == s.labels[si])
        if (const auto v = leading_number(r[fy])) points.push_back({x.position.at(r[fx]), *v});
    std::stable_sort(points.begin(), points.end(), [](auto& a, auto& b) { return a.first < b.first; });
    // Series that coincide (the same figure for two values) would hide the
    // earlier ones: each earlier series is drawn a pixel wider and its
    // markers two pixels larger than the next, so every colour shows.
    const int wider = std::min(int(s.labels.size() - 1 - si), 3), half = 3 + wider;
    for (size_t i = 0; i < points.size(); ++i) {
      fill_rect(img, X(points[i].first) - half, Y(points[i].second) - half, 2 * half + 1, 2 * half + 1, c);
      if (i > 0)
        for (int o = -wider; o <= wider; o += 1)
          draw_line(img, X(points[i - 1].first), Y(points[i - 1].second) + o, X(points[i].first), Y(points[i].second) + o, c);
    }
    if (by_series) {
      const std::string name = *request.series + " = " + s.labels[si];
      const int w = 30 + 12 * int(name.size()) + 24;
      if (lx + w > right && lx > left) lx = left, ly += 20;
      fill_rect(img, lx, ly + 6, 24, 4, c);
      draw_text(img, lx + 30, ly, name, axis);
      lx += w;
    }
  }
  return img;
}

}  // namespace brownout::tools
