// The brownout command-line program. Errors are caught once here and mapped
// to exit codes (docs/errors.md): 0 ok, 1 comparison failed, 2 bad input,
// 3 internal or system error.
#include <cerrno>
#include <cstring>
#include <iostream>

#include "brownout_version.h"
#include "common/error.h"
#include "render/interrupt_cleanup.h"
#include "tools/cli/commands.h"
#include "tools/scene/data_dirs.h"

namespace {

const char* kHelp = R"(brownout: a physics-based helicopter brownout simulator and renderer

usage: brownout COMMAND [options]     (brownout COMMAND --help for each)
       brownout --version            the version, and where shaders and assets are read from

commands:
  render SCENE --out DIR   render a scene's frames to PNG (--physics F.bin: from stored physics)
  simulate SCENE --out physics.bin
                           store each frame's physics for rendering frame ranges anywhere
  diff A.png B.png         compare two images with the golden-image metric
  probe SCENE --points P.csv --from T0 --to T1
                           mean, peak and RMS air velocity of a hovering rotor's wake
  snapshot SCENE --at T --out clusters.csv
                           the dust clusters of a flight at time T
  metrics SCENE --out metrics.csv [--plot metrics.png]
                           visibility metrics per frame of a flight
  sweep SWEEP.yaml --out results.csv [--plot results.png]
                           many flights, one row of figures each (MPI under mpirun)

exit codes: 0 ok, 1 comparison failed, 2 bad input, 3 internal error
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace brownout;
  // Temporaries go when the run is interrupted; a dead reader (ffmpeg) is
  // an error with its reason, not a silent SIGPIPE.
  render::install_interrupt_cleanup();
  try {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
      std::cout << kHelp;
      return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
      std::cout << "brownout " BROWNOUT_VERSION_STRING "\nshaders: " << tools::default_shader_dir().string()
                << "\nassets: " << tools::default_assets_dir().string() << "\n";
      return 0;
    }
    const std::string command = argv[1];
    int code = -1;
    if (command == "render") code = tools::command_render(argc, argv);
    else if (command == "diff") code = tools::command_diff(argc, argv);
    else if (command == "probe") code = tools::command_probe(argc, argv);
    else if (command == "snapshot") code = tools::command_snapshot(argc, argv);
    else if (command == "metrics") code = tools::command_metrics(argc, argv);
    else if (command == "sweep") code = tools::command_sweep(argc, argv);
    else if (command == "simulate") code = tools::command_simulate(argc, argv);
    if (code < 0) {
      std::cerr << "brownout: unknown command '" << command << "' (see brownout --help)\n";
      return 2;
    }
    // The report on standard output is output too: a full disk under a
    // redirection is a failed write, not success.
    if (!std::cout.flush()) {
      std::cerr << "brownout: system error: cannot write standard output (" << std::strerror(errno) << ")\n";
      return 3;
    }
    return code;
  } catch (const InputError& e) {
    std::cerr << "brownout: error: " << e.what() << "\n";
    return 2;
  } catch (const SystemError& e) {
    std::cerr << "brownout: system error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "brownout: internal error: " << e.what() << "\n";
    return 3;
  }
}
