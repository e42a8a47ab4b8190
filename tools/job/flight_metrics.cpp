#include "tools/job/flight_metrics.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "tools/job/flight_job.h"

namespace brownout::tools {

std::vector<MetricsRow> fly_and_measure(const Scene& scene,
                                        std::optional<std::chrono::steady_clock::time_point> deadline) {
  FlightJob job(scene);
  std::vector<MetricsRow> rows;
  rows.reserve(size_t(scene.frame_count));
  for (int k = 0; k < scene.frame_count; ++k) {
    const double t = k / scene.fps;
    job.advance_to(t);
    const double alt = job.state().position.z() - scene.flow->ground_below(job.state().position);
    rows.push_back({t, job.metrics(), alt, job.simulation().airborne_mass_by_cover()});
    // Past the deadline with frames still to fly (a flight that has flown
    // its last frame is done, however long it took).
    if (deadline && k + 1 < scene.frame_count && std::chrono::steady_clock::now() > *deadline) {
      char what[160];
      std::snprintf(what, sizeof what, "stopped at t = %.3f s of its %.3f s flight (frame %d of %d)", t,
                    (scene.frame_count - 1) / scene.fps, k + 1, scene.frame_count);
      throw FlightTimeLimit(what);
    }
  }
  return rows;
}

std::vector<std::string> cover_columns(const physics::GroundCoverMap& covers) {
  std::vector<std::string> out;
  for (const physics::GroundCover& c : covers.covers()) {
    std::string name = "airborne_kg_";
    for (const char ch : c.name)
      name += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-') ? ch : '_';
    const std::string base = name;
    for (int k = 2; std::find(out.begin(), out.end(), name) != out.end(); ++k) name = base + "_" + std::to_string(k);
    out.push_back(name);
  }
  return out;
}

std::string metrics_csv(const std::vector<MetricsRow>& rows, const std::vector<std::string>& cover_columns) {
  std::ostringstream csv;
  csv << "t_s,radar_altitude_m,landing_transmittance,horizon_transmittance,"
         "ground_visible_fraction,airborne_mass_kg,cluster_count,cloud_height_m,cloud_radius_m";
  for (const std::string& column : cover_columns) csv << ',' << column;
  csv << '\n';
  char line[400];
  for (const MetricsRow& r : rows) {
    const physics::VisibilityMetrics& m = r.m;
    std::snprintf(line, sizeof line, "%.6f,%.4f,%.6f,%.6f,%.6f,%.6g,%zu,%.4f,%.4f", r.t, r.radar_altitude,
                  m.landing_transmittance, m.horizon_transmittance, m.ground_visible_fraction, m.airborne_mass,
                  m.cluster_count, m.cloud_height, m.cloud_radius);
    csv << line;
    for (const double kg : r.airborne_by_cover) {
      std::snprintf(line, sizeof line, ",%.6g", kg);
      csv << line;
    }
    csv << '\n';
  }
  return csv.str();
}

FlightSummary summarize_flight(const std::vector<MetricsRow>& rows, double fps) {
  FlightSummary s;
  int frames_below_half = 0;
  for (const MetricsRow& r : rows) {
    const double f = r.m.ground_visible_fraction;
    if (f < 0.5) {
      ++frames_below_half;
      if (!s.below_half) s.below_half = Crossing{r.t, r.radar_altitude};
    }
    if (f < 0.1 && !s.below_tenth) s.below_tenth = Crossing{r.t, r.radar_altitude};
    s.min_visible_fraction = std::min(s.min_visible_fraction, f);
    s.peak_airborne_mass_kg = std::max(s.peak_airborne_mass_kg, r.m.airborne_mass);
    s.peak_cloud_height_m = std::max(s.peak_cloud_height_m, r.m.cloud_height);
    s.peak_cloud_radius_m = std::max(s.peak_cloud_radius_m, r.m.cloud_radius);
  }
  s.time_below_half_s = frames_below_half / fps;
  return s;
}

}  // namespace brownout::tools
