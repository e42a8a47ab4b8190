#pragma once
// The folder a command writes into: created if missing and proved writable
// before any work starts, so a bad --out fails in a second, not after an
// hour of rendering.

#include <filesystem>
#include <string>

namespace brownout::tools {

// Throws InputError naming `option` and the folder when it cannot be used
// (not a folder, no permission), SystemError when it cannot be written to
// (a full disk, a quota).
void prepare_output_folder(const std::filesystem::path& folder, const char* option);

// Writes `text` to `path` through a temporary file and a rename, every
// step checked (SystemError naming the path and the OS error).
void write_text_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace brownout::tools
