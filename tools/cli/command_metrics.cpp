// brownout metrics SCENE --out metrics.csv [--plot metrics.png]
#include <iostream>

#include "common/error.h"
#include "render/png_writer.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/job/flight_metrics.h"
#include "tools/cli/metrics_plot.h"
#include "tools/job/output_folder.h"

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

  const std::vector<MetricsRow> rows = fly_and_measure(scene);
  write_text_atomic(*args.option("--out"), metrics_csv(rows, cover_columns(scene.dust->covers)));
  if (const auto p = args.option("--plot")) render::write_png_atomic(*p, plot_metrics(rows));
  return 0;
}

}  // namespace brownout::tools
