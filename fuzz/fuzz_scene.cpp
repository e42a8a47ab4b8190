// libFuzzer target: the scene parser. Bad input must end in InputError;
// anything else (a crash, another exception, a leak, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "tools/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    brownout::tools::parse_scene(text, "fuzz.yaml", BROWNOUT_FUZZ_SCENE_DIR);
  } catch (const brownout::InputError&) {
  }
  return 0;
}
