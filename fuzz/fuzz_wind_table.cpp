// libFuzzer target: the gridded wind table reader, and interpolating in it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "tools/scene/wind_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const auto flow = brownout::tools::parse_wind_table(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    for (int i = 0; i < 5; ++i) flow->velocity(Eigen::Vector3d(i * 3.1, -i * 1.7, i * 0.9), 0.0);
  } catch (const brownout::InputError&) {
  }
  return 0;
}
