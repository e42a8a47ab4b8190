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
(x,y,z,sigma,count,diameter,r,g,b; metres, particles, metres, linear 0..1).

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
  csv << "x,y,z,sigma,count,diameter,r,g,b\n";
  char line[320];
  for (const physics::Cluster& c : job.simulation().render_clusters()) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.9g,%.9g,%.4f,%.4f,%.4f\n", c.position.x(),
                  c.position.y(), c.position.z(), c.sigma, c.count, c.diameter, c.color.x(),
                  c.color.y(), c.color.z());
    csv << line;
  }
  write_text_atomic(out, csv.str());
  return 0;
}

}  // namespace brownout::tools
