#pragma once
// Files are written under a temporary name in their own folder and renamed
// when complete (rename is atomic within a file system), so an interrupted
// run never leaves a truncated file under the final name.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace brownout::render {

// ".NAME.tmpPID" beside `path`: hidden, and unique per process.
inline std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  return path.parent_path() / name;
}

}  // namespace brownout::render
