// libFuzzer target: the YAML reader alone (the scene target reaches it too,
// but each of its units may load a mesh). Bad input must end in InputError;
// a document read must print as flow text that reads back to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/error.h"
#include "tools/scene/yaml_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const brownout::tools::YamlNode root = brownout::tools::YamlDocument::parse(text, "fuzz.yaml");
    const std::string flow = brownout::tools::flow_text(root);
    std::string again;
    try {
      again = brownout::tools::flow_text(brownout::tools::YamlDocument::parse(flow, "flow.yaml"));
    } catch (const brownout::InputError&) {
      std::abort();  // what we print, we must read
    }
    if (again != flow) std::abort();
  } catch (const brownout::InputError&) {
  }
  return 0;
}
