// libFuzzer target: the trajectory CSV reader, and evaluating what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "tools/scene/trajectory_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const auto keys = brownout::tools::parse_trajectory_csv(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    const brownout::physics::Trajectory path(keys);
    for (int i = 0; i <= 8; ++i) path.state_at(path.start() + (path.end() - path.start()) * i / 8.0);
  } catch (const brownout::InputError&) {
  }
  return 0;
}
