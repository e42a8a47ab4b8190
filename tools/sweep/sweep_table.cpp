#include "tools/sweep/sweep_table.h"

#include <cstdio>

namespace brownout::tools {
namespace {

std::string fixed(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

const std::vector<std::string>& sweep_figure_columns() {
  static const std::vector<std::string> columns = {
      "t_below_half_s",        "radar_altitude_below_half_m", "t_below_tenth_s",     "radar_altitude_below_tenth_m",
      "min_visible_fraction",  "time_below_half_s",           "peak_airborne_mass_kg", "peak_cloud_height_m",
      "peak_cloud_radius_m",   "wall_time_s",                 "error"};
  return columns;
}

std::string sweep_csv_header(const SweepSpec& sweep) {
  std::string line = "case";
  for (const std::string& k : sweep.keys) line.append(1, ',').append(csv_cell(k));
  for (const std::string& c : sweep_figure_columns()) line.append(1, ',').append(c);
  return line;
}

std::string sweep_csv_row(const SweepSpec& sweep, size_t index, const CaseOutcome& outcome) {
  std::string line = std::to_string(index);
  auto cell = [&line](const std::string& text) { line.append(1, ',').append(text); };
  for (const SweepValue& v : sweep.cases[index]) cell(csv_cell(v.label));
  // The same precision as brownout metrics writes the series.
  auto crossing = [&](const std::optional<Crossing>& c) {
    cell(c ? fixed("%.6f", c->t_s) : "");
    cell(c ? fixed("%.4f", c->radar_altitude_m) : "");
  };
  if (outcome.ok) {
    const FlightSummary& s = outcome.summary;
    crossing(s.below_half);
    crossing(s.below_tenth);
    cell(fixed("%.6f", s.min_visible_fraction));
    cell(fixed("%.6f", s.time_below_half_s));
    cell(fixed("%.6g", s.peak_airborne_mass_kg));
    cell(fixed("%.4f", s.peak_cloud_height_m));
    cell(fixed("%.4f", s.peak_cloud_radius_m));
  } else {
    for (size_t i = 0; i + 2 < sweep_figure_columns().size(); ++i) cell("");
  }
  cell(fixed("%.3f", outcome.wall_s));
  cell(csv_cell(outcome.error));
  return line;
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace brownout::tools
