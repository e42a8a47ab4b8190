// make_outwash_figure: the README's outwash figure from `brownout probe`
// output. Left: peak time-mean radial speed U_max against r/R on log axes,
// the model beside the inviscid image wake and the wall-jet decay laws
// r^-1.0 and r^-1.2; right: the profile at 3 R against Glauert's wall jet
// (Verhoff's fit).
//
//   make_outwash_figure MODEL.csv INVISCID.csv RADIUS_M OUT.png
//
// The CSVs are probe output at points on a line along +x from the hub at
// x = y = 0: several radii, a column of heights at each.
#include <cmath>
#include <cstdio>
#include <exception>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "common/error.h"
#include "physics/wall_jet.h"
#include "render/png_writer.h"
#include "tools/scene/csv_table.h"
#include "tools/job/plot_canvas.h"

namespace {

using namespace brownout;

// Columns of a probe file: radius -> (height, radial speed), heights ascending.
using Columns = std::map<double, std::vector<std::pair<double, double>>>;

Columns read_columns(const std::string& path) {
  const tools::CsvTable t = tools::CsvTable::read(
      path, {"x", "y", "z", "u", "v", "w"},
      {"u_peak", "v_peak", "w_peak", "speed_peak", "u_rms", "v_rms", "w_rms"});
  Columns c;
  for (size_t i = 0; i < t.rows(); ++i) {
    const double r = std::hypot(t.at(i, "x"), t.at(i, "y"));
    const double ur = r > 0 ? (t.at(i, "u") * t.at(i, "x") + t.at(i, "v") * t.at(i, "y")) / r : 0.0;
    c[std::round(r * 1000) / 1000].emplace_back(t.at(i, "z"), ur);
  }
  for (auto& [r, col] : c) std::sort(col.begin(), col.end());
  return c;
}

double u_max(const std::vector<std::pair<double, double>>& col, double* at = nullptr) {
  double best = -1e9;
  for (const auto& [z, u] : col)
    if (u > best) {
      best = u;
      if (at) *at = z;
    }
  return best;
}

double z_half(const std::vector<std::pair<double, double>>& col) {
  double at = 0;
  const double m = u_max(col, &at);
  for (size_t k = 1; k < col.size(); ++k)
    if (col[k].first > at && col[k].second < 0.5 * m) {
      const auto& [za, a] = col[k - 1];
      const auto& [zb, b] = col[k];
      return za + (a - 0.5 * m) / (a - b) * (zb - za);
    }
  return std::nan("");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: make_outwash_figure MODEL.csv INVISCID.csv RADIUS_M OUT.png\n");
    return 2;
  }
  try {
    const Columns model = read_columns(argv[1]), inviscid = read_columns(argv[2]);
    const double R = std::stod(argv[3]);
    render::Image img = tools::blank_canvas(1200, 520);
    const std::uint8_t axis[3] = {60, 60, 60}, grid[3] = {225, 225, 225}, blue[3] = {30, 90, 200},
                       grey[3] = {150, 150, 150}, green[3] = {40, 160, 60}, black[3] = {20, 20, 20};

    // Left panel: log10 U_max from 1 to 50 m/s, r/R from 1 to 8.
    const int l = 80, r = 560, t = 60, b = 450;
    auto X = [&](double rr) { return l + int((r - l) * std::log(rr) / std::log(8.0)); };
    auto Y = [&](double u) { return b - int((b - t) * std::log(u) / std::log(50.0)); };
    // Grid lines with their labels and the two axes of a panel.
    auto frame = [&](int left, int right, const std::vector<double>& xs, auto&& x_of, const char* x_format,
                     const std::vector<double>& ys, auto&& y_of, const char* y_format) {
      char s[16];
      for (double v : xs) {
        tools::draw_line(img, x_of(v), t, x_of(v), b, grid);
        std::snprintf(s, sizeof s, x_format, v);
        tools::draw_text(img, x_of(v) - 8, b + 8, s, axis);
      }
      for (double v : ys) {
        tools::draw_line(img, left, y_of(v), right, y_of(v), grid);
        std::snprintf(s, sizeof s, y_format, v);
        tools::draw_text(img, left - 44, y_of(v) - 6, s, axis);
      }
      tools::draw_line(img, left, b, right, b, axis);
      tools::draw_line(img, left, t, left, b, axis);
    };
    frame(l, r, {1, 2, 3, 4, 5, 6, 8}, X, "%g", {1, 2, 5, 10, 20, 50}, Y, "%g");
    tools::draw_text(img, l + 150, b + 34, "r / R from the hub axis", axis);
    tools::draw_text(img, l, 14, "peak time-mean outwash U_max (m/s), UH-60M, z/R = 1", axis);
    auto curve = [&](const Columns& c, const std::uint8_t colour[3]) {
      int px = -1, py = -1;
      for (const auto& [rad, col] : c) {
        const double u = u_max(col);
        if (rad < R || u <= 1.0) continue;
        const int x = X(rad / R), y = Y(u);
        if (px >= 0) tools::draw_line(img, px, py, x, y, colour);
        tools::fill_rect(img, x - 3, y - 3, 7, 7, colour);
        px = x;
        py = y;
      }
    };
    // The wall-jet laws through the model's value at 2 R.
    double u2 = 0;
    for (const auto& [rad, col] : model)
      if (std::abs(rad / R - 2.0) < 0.01) u2 = u_max(col);
    if (u2 > 0)
      for (double n : {1.0, 1.2})
        tools::draw_line(img, X(2.0), Y(u2), X(8.0), Y(u2 * std::pow(4.0, -n)), green);
    curve(inviscid, grey);
    curve(model, blue);
    tools::fill_rect(img, l + 240, t + 10, 24, 4, blue);
    tools::draw_text(img, l + 270, t + 2, "wake + wall jet", axis);
    tools::fill_rect(img, l + 240, t + 34, 24, 4, grey);
    tools::draw_text(img, l + 270, t + 26, "inviscid image wake", axis);
    tools::fill_rect(img, l + 240, t + 58, 24, 4, green);
    tools::draw_text(img, l + 270, t + 50, "r^-1.0 and r^-1.2", axis);

    // Right panel: the profile at 3 R, z / z_1/2 from 0 to 3 against U / U_max.
    const int l2 = 700, r2 = 1160;
    auto X2 = [&](double v) { return l2 + int((r2 - l2) * v / 1.2); };
    auto Y2 = [&](double e) { return b - int((b - t) * e / 3.0); };
    frame(l2, r2, {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2}, X2, "%.1f", {0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, Y2,
          "%.1f");
    tools::draw_text(img, l2 + 160, b + 34, "U / U_max", axis);
    tools::draw_text(img, l2, 14, "profile at 3 R: height z / z_1/2", axis);
    int px = -1, py = -1;
    for (double e = 0.0; e <= 3.0; e += 0.01) {
      const int x = X2(physics::wall_jet_profile(e)), y = Y2(e);
      if (px >= 0) tools::draw_line(img, px, py, x, y, black);
      px = x;
      py = y;
    }
    for (const auto& [rad, col] : model)
      if (std::abs(rad / R - 3.0) < 0.01) {
        const double m = u_max(col), h = z_half(col);
        for (const auto& [z, u] : col)
          if (z / h <= 3.0) tools::fill_rect(img, X2(u / m) - 3, Y2(z / h) - 3, 7, 7, blue);
      }
    tools::fill_rect(img, l2 + 190, t + 10, 24, 4, black);
    tools::draw_text(img, l2 + 220, t + 2, "Glauert (Verhoff's fit)", axis);
    tools::fill_rect(img, l2 + 197, t + 30, 8, 8, blue);
    tools::draw_text(img, l2 + 220, t + 26, "model, time mean", axis);
    render::write_png_atomic(argv[4], img);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_outwash_figure: %s\n", e.what());
    return 2;
  }
  return 0;
}
