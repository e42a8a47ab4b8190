#pragma once
// An 8-bit RGBA image, top row first (as PNG stores it).

#include <cstdint>
#include <filesystem>
#include <vector>

namespace brownout::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, top row first

  std::uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// Builds an Image from GL's bottom-row-first read-back (OSMesa and FBOs are
// y-up: flip before writing).
Image image_from_gl_rows(int width, int height, const std::vector<std::uint8_t>& bottom_up);

// Reads a PNG; throws InputError naming the file when it cannot, or when it
// holds more than `max_pixels` pixels (0: no cap; checked before decoding).
Image read_png(const std::filesystem::path& path, long long max_pixels = 0);

}  // namespace brownout::render
