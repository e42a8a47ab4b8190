#include "render/png_writer.h"

#include <spng.h>
#include <stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "common/error.h"
#include "render/atomic_file.h"
#include "render/input_file.h"

namespace brownout::render {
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
  // Encoded in memory by libspng (zlib), then written by the checked
  // writer. Opaque frames (every one the renderer makes) as RGB. Each row
  // filtered by Sub and deflated at zlib level 2: a demo frame of 1280 x
  // 720 in 24 ms and 491 kB, against 51 ms and 569 kB with the five
  // filters tried a row, and 110 ms and 806 kB from stb at its least
  // effort as RGBA (the dithered frames' noise leaves little to search for).
  const size_t pixels = size_t(image.width) * size_t(image.height);
  if (image.width < 1 || image.height < 1 || image.rgba.size() != pixels * 4)
    throw SystemError(path.string() + ": cannot encode PNG (an image of " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " pixels with " + std::to_string(image.rgba.size()) +
                      " bytes)");
  bool opaque = true;
  for (size_t p = 0; p < pixels && opaque; ++p) opaque = image.rgba[p * 4 + 3] == 255;
  std::vector<std::uint8_t> rgb;
  if (opaque) {
    rgb.resize(pixels * 3);
    for (size_t p = 0; p < pixels; ++p) std::copy_n(&image.rgba[p * 4], 3, &rgb[p * 3]);
  }
  const std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
  if (!ctx) throw SystemError(path.string() + ": cannot encode PNG (out of memory)");
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(image.width);
  ihdr.height = std::uint32_t(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = opaque ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int r = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (!r) r = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
  if (!r) r = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 2);
  if (!r) r = spng_set_ihdr(ctx.get(), &ihdr);
  if (!r)
    r = opaque ? spng_encode_image(ctx.get(), rgb.data(), rgb.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE)
               : spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE);
  if (r) throw SystemError(path.string() + ": cannot encode PNG (" + spng_strerror(r) + ")");
  size_t size = 0;
  const std::unique_ptr<void, void (*)(void*)> png(spng_get_png_buffer(ctx.get(), &size, &r), std::free);
  if (!png || r || size == 0)
    throw SystemError(path.string() + ": cannot encode PNG (" + (r ? spng_strerror(r) : "no output") + ")");
  write_file_atomic(path, png.get(), size);
}

}  // namespace brownout::render
