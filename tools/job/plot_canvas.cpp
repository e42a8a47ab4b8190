#include "tools/job/plot_canvas.h"

#include <stb_easy_font.h>

#include <cstdlib>
#include <vector>

namespace brownout::tools {

render::Image blank_canvas(int width, int height) {
  return render::Image{width, height, std::vector<std::uint8_t>(size_t(width) * height * 4, 255)};
}

void put_pixel(render::Image& img, int x, int y, const std::uint8_t c[3]) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.pixel(x, y);
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
  p[3] = 255;
}

void draw_line(render::Image& img, int x0, int y0, int x1, int y1, const std::uint8_t c[3]) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    put_pixel(img, x0, y0, c);
    put_pixel(img, x0, y0 + 1, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void fill_rect(render::Image& img, int x, int y, int w, int h, const std::uint8_t c[3]) {
  for (int dy = 0; dy < h; ++dy)
    for (int dx = 0; dx < w; ++dx) put_pixel(img, x + dx, y + dy, c);
}

void draw_text(render::Image& img, int x, int y, const std::string& s, const std::uint8_t c[3],
               int scale) {
  // stb_easy_font writes 4 vertices (x, y, z, colour) per character quad.
  static thread_local std::vector<char> buffer(60000);
  std::string copy = s;
  unsigned char colour[4] = {c[0], c[1], c[2], 255};
  const int quads = stb_easy_font_print(0, 0, copy.data(), colour, buffer.data(), int(buffer.size()));
  const float* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q, v += 16) {
    const int x0 = int(v[0]), y0 = int(v[1]), x1 = int(v[8]), y1 = int(v[9]);
    for (int yy = y0 * scale; yy < y1 * scale; ++yy)
      for (int xx = x0 * scale; xx < x1 * scale; ++xx) put_pixel(img, x + xx, y + yy, c);
  }
}

}  // namespace brownout::tools
