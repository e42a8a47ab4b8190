#pragma once
// The subcommands of the brownout program. Each returns the exit code
// (docs/errors.md) and throws InputError / SystemError for main to map.

#include <string>

namespace brownout::tools {

struct Scene;
// A scene with aircraft and ground_cover (snapshot, metrics); InputError otherwise.
Scene load_dust_scene(const std::string& path, const char* command);

int command_render(int argc, char** argv);
int command_diff(int argc, char** argv);
int command_probe(int argc, char** argv);
int command_snapshot(int argc, char** argv);
int command_metrics(int argc, char** argv);
int command_sweep(int argc, char** argv);
int command_simulate(int argc, char** argv);

}  // namespace brownout::tools
