#include "render/png_writer.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

#include "common/error.h"
#include "render/atomic_file.h"
#include "render/input_file.h"

namespace brownout::render {
namespace {

// stb's zlib effort: hash chains of 2 x level matches. The default 8 spends
// most of a 720p frame's write on the search; 5 is stb's floor (it raises
// anything lower to 5). Still lossless: only the size of the file changes.
[[maybe_unused]] const bool kPngEffortSet = (stbi_write_png_compression_level = 5, true);

}  // namespace

Image image_from_gl_rows(int width, int height, const std::vector<std::uint8_t>& bottom_up) {
  Image image{width, height, std::vector<std::uint8_t>(bottom_up.size())};
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&bottom_up[size_t(height - 1 - y) * row], row, &image.rgba[size_t(y) * row]);
  return image;
}

Image read_png(const std::filesystem::path& path, long long max_pixels) {
  if (const std::string why = unreadable_reason(path); !why.empty())
    throw InputError({path.string(), 0}, "", why == "not a regular file" ? "not a readable image file" : why);
  // stb decodes many formats: a PNG is what is asked for, by its signature.
  {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char head[8] = {};
    FILE* f = std::fopen(path.c_str(), "rb");
    const size_t n = f ? std::fread(head, 1, 8, f) : 0;
    if (f) std::fclose(f);
    if (n != 8 || !std::equal(head, head + 8, kSignature))
      throw InputError({path.string(), 0}, "", "not a PNG file (no PNG signature)");
  }
  int w = 0, h = 0, n = 0;
  if (max_pixels > 0 && stbi_info(path.c_str(), &w, &h, &n) && (long long)w * h > max_pixels)
    throw InputError({path.string(), 0}, "", "image of " + std::to_string(w) + "x" + std::to_string(h) +
                                                 " pixels; at most " + std::to_string(max_pixels) + " are read");
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (data == nullptr)
    throw InputError({path.string(), 0}, "", std::string("cannot decode PNG (") +
                                                 stbi_failure_reason() + ")");
  Image image{w, h, std::vector<std::uint8_t>(data, data + size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

void write_png_atomic(const std::filesystem::path& path, const Image& image) {
  // Encoded in memory, then written by the checked writer: stb's own file
  // output ignores fwrite's and fclose's results.
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
  };
  const int ok = stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                                        image.width * 4);
  if (!ok || png.empty()) throw SystemError(path.string() + ": cannot encode PNG");
  write_file_atomic(path, png.data(), png.size());
}

}  // namespace brownout::render
