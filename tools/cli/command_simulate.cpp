// brownout simulate SCENE --out physics.bin
#include <iostream>

#include "common/error.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/job/flight_job.h"
#include "tools/job/output_folder.h"
#include "tools/job/physics_file.h"
#include "tools/cli/progress.h"
#include "tools/job/render_job.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout simulate SCENE --out physics.bin [--quiet]

Flies the scene's dust physics (it needs aircraft and ground_cover sections)
through all its frames (t = k / fps) and stores, per frame, the aircraft's
pose, the visibility metrics and the dust clusters (both sides of a
comparison) in one binary file (docs/physics-file.md). brownout render
SCENE --physics physics.bin then draws any frame range from it without
simulating, on one process or split over MPI ranks.

options:
  --out F.bin   the physics file (appears when every frame is stored)
  --quiet       print nothing but errors (no progress)
)";

}  // namespace

int command_simulate(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2, {"--out"}, {"--help", "--quiet"}, "simulate");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 1)
    throw InputError("command line: simulate takes one SCENE file (see brownout simulate --help)");
  const auto out = args.option("--out");
  if (!out) throw InputError("command line: --out: required (see brownout simulate --help)");
  const Scene scene = load_dust_scene(args.positional[0], "simulate");
  const std::filesystem::path path = *out;
  prepare_output_folder(path.parent_path().empty() ? "." : path.parent_path(), "--out");

  // One flight a side, as brownout render flies them.
  std::unique_ptr<Scene> second;
  std::vector<const Scene*> sides = {&scene};
  if (!scene.compare.empty()) {
    second = second_side_scene(scene);
    sides.push_back(second.get());
  }
  std::vector<std::unique_ptr<FlightJob>> flights;
  for (const Scene* s : sides) flights.push_back(std::make_unique<FlightJob>(*s));
  PhysicsFileWriter writer(path, {scene_fingerprint(scene.file), scene.frame_count, scene.fps, int(sides.size())});
  Progress progress(scene.frame_count, args.flag("--quiet"));
  for (int k = 0; k < scene.frame_count; ++k) {
    PhysicsFrame frame;
    frame.t = k / scene.fps;
    for (size_t i = 0; i < sides.size(); ++i) {
      flights[i]->advance_to(frame.t);
      frame.sides.push_back({sides[i]->flow->state_at(frame.t), flights[i]->metrics(),
                             flights[i]->simulation().render_clusters()});
    }
    writer.write(frame);
    progress.update(k + 1);
  }
  writer.finish();
  progress.finish();
  if (!args.flag("--quiet"))
    std::cout << "simulated " << scene.frame_count << " frame(s) of " << scene.file.string() << " to " << path.string()
              << "\n";
  return 0;
}

}  // namespace brownout::tools
