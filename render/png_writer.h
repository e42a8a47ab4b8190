#pragma once
// PNG output through libspng (reading through stb_image). A frame is
// written to a temporary name in the same folder and renamed, so an
// interrupted run never leaves a truncated PNG under the final name.

#include <filesystem>

#include "render/image.h"

namespace brownout::render {

// Throws SystemError naming the path when the file cannot be written.
void write_png_atomic(const std::filesystem::path& path, const Image& image);

}  // namespace brownout::render
