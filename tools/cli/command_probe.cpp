// brownout probe SCENE --points P.csv --from T0 --to T1 [--out F.csv]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "common/error.h"
#include "physics/free_wake.h"
#include "physics/wake_probes.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/scene/csv_table.h"
#include "tools/job/output_folder.h"
#include "tools/scene/scene.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout probe SCENE --points P.csv --from T0 --to T1 [--out F.csv]

Simulates the scene's rotor wake from t = 0 with the aircraft hovering where
the scene puts it, and writes the air velocity (free wake + ground images +
far wall jet + wind + external flow) at each point of P.csv over simulated
time [T0, T1], sampled every wake step, as CSV (m, m/s, world frame):
  x,y,z                        the point
  u,v,w                        time mean of each component
  u_peak,v_peak,w_peak         the sample of largest magnitude of each (signed)
  speed_peak                   the largest speed |(u,v,w)| seen
  u_rms,v_rms,w_rms            RMS fluctuation of each about its mean

options:
  --points P.csv   points to probe, header x,y,z (world frame, m)
  --from T0        start of the average, s (>= 0)
  --to T1          end of the average and of the simulation, s (> T0, <= 3600)
  --out F.csv      output file (default: standard output)
  --quiet          no summary on standard error
)";

}  // namespace

int command_probe(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2, {"--points", "--from", "--to", "--out"},
                                 {"--help", "--quiet"}, "probe");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 1)
    throw InputError("command line: probe takes one SCENE file (see brownout probe --help)");
  for (const char* required : {"--points", "--from", "--to"})
    if (!args.option(required))
      throw InputError(std::string("command line: ") + required + ": required (see brownout probe --help)");
  const double t0 = *args.number_option("--from"), t1 = *args.number_option("--to");
  if (t0 < 0) throw InputError("command line: --from: must be >= 0 s (got " + format_number(t0) + ")");
  if (!(t1 > t0)) throw InputError("command line: --to: must be greater than --from");
  if (t1 > 3600) throw InputError("command line: --to: at most 3600 s of simulated time");

  // Everything is read and checked before the first step.
  const Scene scene = load_scene(args.positional[0]);
  if (!scene.flow)
    throw InputError(FileLoc{scene.file.string(), 0}, "aircraft",
                     "brownout probe needs an aircraft section");
  const CsvTable table = CsvTable::read(*args.option("--points"), {"x", "y", "z"});
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < table.rows(); ++i) {
    points.emplace_back(table.at(i, "x"), table.at(i, "y"), table.at(i, "z"));
    // The same bound as every position in a scene (tools/scene/value_limits.h).
    for (const char* c : {"x", "y", "z"})
      if (std::abs(table.at(i, c)) > kMaxCoordinate)
        table.fail(i, c, "must be within " + format_number(kMaxCoordinate) + " m of the origin");
  }
  if (points.size() > 10'000'000)
    throw InputError(FileLoc{table.file(), 0}, "", "more than 10 million points");
  const auto out = args.option("--out");
  if (out) {
    const std::filesystem::path folder = std::filesystem::path(*out).parent_path();
    prepare_output_folder(folder.empty() ? "." : folder, "--out");
  }

  const FlowScene& f = *scene.flow;
  physics::FreeWake wake(f.aircraft, f.mass_kg, f.air, f.wake, f.wind, f.external.get());
  const auto start = std::chrono::steady_clock::now();
  wake.reset(f.state, f.height_above_terrain(), 0.0);
  std::vector<Eigen::Vector3d> sum(points.size(), Eigen::Vector3d::Zero()), u(points.size());
  std::vector<Eigen::Vector3d> sum_sq(points.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> peak(points.size(), Eigen::Vector3d::Zero());
  std::vector<double> speed_peak(points.size(), 0.0);
  int samples = 0;
  const size_t rotors = f.aircraft.rotors.size();
  std::vector<double> inflow_sum(rotors, 0.0);
  auto sample = [&] {
    wake.velocity(points, u);
    for (size_t k = 0; k < points.size(); ++k) {
      sum[k] += u[k];
      sum_sq[k] += u[k].cwiseProduct(u[k]);
      for (int c = 0; c < 3; ++c)
        if (std::abs(u[k][c]) > std::abs(peak[k][c])) peak[k][c] = u[k][c];
      speed_peak[k] = std::max(speed_peak[k], u[k].norm());
    }
    // The disk inflow over the same window, for the summary line.
    for (size_t r = 0; r < rotors; ++r) inflow_sum[r] += physics::disk_mean_inflow(wake, r);
    ++samples;
  };
  if (t0 == 0.0) sample();
  while (wake.time() + 0.5 * wake.time_step() < t1) {
    try {
      wake.step(f.state, f.height_above_terrain());
    } catch (const physics::WakeDivergence& e) {
      throw SystemError(scene.file.string() + ": " + e.what());
    }
    if (wake.time() >= t0 - 1e-12) sample();
  }
  if (samples == 0) sample();

  std::ostringstream csv;
  csv << "x,y,z,u,v,w,u_peak,v_peak,w_peak,speed_peak,u_rms,v_rms,w_rms\n";
  char line[512];
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d v = sum[k] / samples;
    // Fluctuation about the mean; clamped at 0 against rounding.
    const Eigen::Vector3d var = (sum_sq[k] / samples - v.cwiseProduct(v)).cwiseMax(0.0);
    std::snprintf(line, sizeof line,
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  points[k].x(), points[k].y(), points[k].z(), v.x(), v.y(), v.z(), peak[k].x(),
                  peak[k].y(), peak[k].z(), speed_peak[k], std::sqrt(var.x()), std::sqrt(var.y()),
                  std::sqrt(var.z()));
    csv << line;
  }
  if (out)
    write_text_atomic(*out, csv.str());
  else
    std::cout << csv.str();
  if (!args.flag("--quiet")) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr,
                 "probe: %s, %zu points, %d samples over [%g, %g] s, %zu markers; time-mean disk inflow",
                 f.aircraft.name.c_str(), points.size(), samples, t0, t1, wake.marker_count());
    for (size_t r = 0; r < rotors; ++r)
      std::fprintf(stderr, " %s %.2f m/s (wall jet %.0f%%)", f.aircraft.rotors[r].name.c_str(),
                   inflow_sum[r] / samples, 100.0 * wake.wall_jet(r).strength);
    std::fprintf(stderr, "; %.2f s wall for %.2f s simulated\n", wall, wake.time());
  }
  return 0;
}

}  // namespace brownout::tools
