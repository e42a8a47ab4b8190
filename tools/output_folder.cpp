#include "tools/output_folder.h"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "physics/error.h"
#include "render/atomic_file.h"

namespace brownout::tools {

void prepare_output_folder(const std::filesystem::path& folder, const char* option) {
  const std::string label = std::string("command line: ") + option + ": " + folder.string();
  std::error_code ec;
  if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
    throw InputError(label + ": exists and is not a folder");
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(label + ": cannot create the folder (" + ec.message() + ")");
  // Prove we can create and remove a file there (permissions, read-only
  // mounts) rather than trusting mode bits, which root ignores.
  const std::filesystem::path probe = folder / (".brownout-write-test-" + std::to_string(getpid()));
  {
    std::ofstream out(probe);
    if (!out || !(out << "x") || !out.flush())
      throw InputError(label + ": the folder is not writable");
  }
  std::filesystem::remove(probe, ec);
}

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temp = render::temporary_sibling(path);
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out || !(out << text) || !out.flush()) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      throw SystemError(path.string() + ": cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw SystemError(path.string() + ": cannot rename the finished file");
  }
}

}  // namespace brownout::tools
