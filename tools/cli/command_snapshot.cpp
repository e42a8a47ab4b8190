// brownout snapshot SCENE --at T --out clusters.csv
#include <cstdio>
#include <iostream>
#include <sstream>

#include "common/error.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/job/flight_job.h"
#include "tools/job/output_folder.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout snapshot SCENE --at T --out clusters.csv

Flies the scene's aircraft over its ground cover up to time T and writes the
dust clusters as the cluster CSV the renderer reads
(x,y,z,sigma,count,diameter,r,g,b; metres, particles, metres, linear 0..1),
with what the lit frames' lumps read: each cluster's release point
(origin_x,origin_y,origin_z, m), age (s) and its cover's detail_amplitude
and detail_scale (m). Every value is written to round trip exactly: drawn
from the file, the clusters look as they did in the flight at T.

options:
  --at T         simulated time, s (0 to 3600)
  --out F.csv    output file
)";

}  // namespace

Scene load_dust_scene(const std::string& path, const char* command) {
  Scene scene = load_scene(path);
  if (!scene.flow || !scene.dust)
    throw InputError(FileLoc{scene.file.string(), 0}, scene.flow ? "ground_cover" : "aircraft",
                     std::string("brownout ") + command + " needs aircraft and ground_cover sections");
  return scene;
}

int command_snapshot(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2, {"--at", "--out"}, {"--help"}, "snapshot");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 1)
    throw InputError("command line: snapshot takes one SCENE file (see brownout snapshot --help)");
  if (!args.option("--at")) throw InputError("command line: --at: required");
  if (!args.option("--out")) throw InputError("command line: --out: required");
  const double at = *args.number_option("--at");
  if (at < 0 || at > 3600) throw InputError("command line: --at: must be 0 to 3600 s (got " + format_number(at) + ")");
  const Scene scene = load_dust_scene(args.positional[0], "snapshot");
  const std::filesystem::path out = *args.option("--out");
  prepare_output_folder(out.parent_path().empty() ? "." : out.parent_path(), "--out");

  FlightJob job(scene);
  job.advance_to(at);
  std::ostringstream csv;
  csv << "x,y,z,sigma,count,diameter,r,g,b,origin_x,origin_y,origin_z,age,detail_amplitude,detail_scale\n";
  // 17 significant digits round trip a double, 9 a float.
  char line[640];
  for (const physics::Cluster& c : job.simulation().render_clusters()) {
    std::snprintf(line, sizeof line,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g\n",
                  c.position.x(), c.position.y(), c.position.z(), c.sigma, c.count, c.diameter,
                  double(c.color.x()), double(c.color.y()), double(c.color.z()), c.origin.x(), c.origin.y(),
                  c.origin.z(), c.age, double(c.detail_amplitude), double(c.detail_scale));
    csv << line;
  }
  write_text_atomic(out, csv.str());
  return 0;
}

}  // namespace brownout::tools
