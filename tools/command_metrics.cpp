// brownout metrics SCENE --out metrics.csv [--plot metrics.png]
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "physics/error.h"
#include "render/png_writer.h"
#include "tools/cli_args.h"
#include "tools/commands.h"
#include "tools/flight_job.h"
#include "tools/metrics_plot.h"
#include "tools/output_folder.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout metrics SCENE --out metrics.csv [--plot metrics.png]

Flies the scene (its frames: t = k / fps) and writes per frame the
visibility metrics: t_s, radar_altitude_m, landing_transmittance (pilot's
eye to the landing point), horizon_transmittance (along the heading),
ground_visible_fraction (rays of the lower field of view reaching the
ground with T > 0.5), airborne_mass_kg, cluster_count, cloud_height_m (95th
percentile), cloud_radius_m (95th percentile from the landing point), then
per ground cover airborne_kg_COVER: the airborne mass lifted from it.

options:
  --out F.csv      output CSV
  --plot P.png     also draw them against time: landing T blue, horizon T
                   green, visible fraction red, airborne mass (scaled) grey
)";

// A CSV column name for each cover: its name with anything but letters,
// digits, '_' and '-' made '_' (a material name may hold commas), unique.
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

}  // namespace

int command_metrics(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2, {"--out", "--plot"}, {"--help"}, "metrics");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 1)
    throw InputError("command line: metrics takes one SCENE file (see brownout metrics --help)");
  if (!args.option("--out")) throw InputError("command line: --out: required");
  const Scene scene = load_dust_scene(args.positional[0], "metrics");
  for (const char* option : {"--out", "--plot"})
    if (const auto o = args.option(option)) {
      const std::filesystem::path p = *o;
      prepare_output_folder(p.parent_path().empty() ? "." : p.parent_path(), option);
    }

  FlightJob job(scene);
  std::vector<MetricsRow> rows;
  std::ostringstream csv;
  csv << "t_s,radar_altitude_m,landing_transmittance,horizon_transmittance,"
         "ground_visible_fraction,airborne_mass_kg,cluster_count,cloud_height_m,cloud_radius_m";
  for (const std::string& column : cover_columns(scene.dust->covers)) csv << ',' << column;
  csv << '\n';
  char line[400];
  for (int k = 0; k < scene.frame_count; ++k) {
    const double t = k / scene.fps;
    job.advance_to(t);
    const physics::VisibilityMetrics m = job.metrics();
    const double alt = job.state().position.z() - scene.flow->ground_below(job.state().position);
    rows.push_back({t, m, alt});
    std::snprintf(line, sizeof line, "%.6f,%.4f,%.6f,%.6f,%.6f,%.6g,%zu,%.4f,%.4f\n", t, alt,
                  m.landing_transmittance, m.horizon_transmittance, m.ground_visible_fraction,
                  m.airborne_mass, m.cluster_count, m.cloud_height, m.cloud_radius);
    std::string row = line;
    row.pop_back();  // the newline: the per-cover columns follow
    for (const double kg : job.simulation().airborne_mass_by_cover()) {
      std::snprintf(line, sizeof line, ",%.6g", kg);
      row += line;
    }
    csv << row << '\n';
  }
  write_text_atomic(*args.option("--out"), csv.str());
  if (const auto p = args.option("--plot")) render::write_png_atomic(*p, plot_metrics(rows));
  return 0;
}

}  // namespace brownout::tools
