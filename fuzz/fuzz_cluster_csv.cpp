// libFuzzer target: the cluster CSV reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "tools/scene/cluster_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    brownout::tools::parse_cluster_csv(std::string(reinterpret_cast<const char*>(data), size),
                                       "fuzz.csv", Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  } catch (const brownout::InputError&) {
  }
  return 0;
}
