#pragma once
// Drawing on an RGBA image for the project's charts (metrics, outwash):
// pixels, two-pixel lines, filled rectangles and stb_easy_font's bitmap text.

#include <cstdint>
#include <string>

#include "render/image.h"

namespace brownout::tools {

// A white image of the given size.
render::Image blank_canvas(int width, int height);
void put_pixel(render::Image& img, int x, int y, const std::uint8_t c[3]);
// A line two pixels thick (Bresenham, doubled vertically).
void draw_line(render::Image& img, int x0, int y0, int x1, int y1, const std::uint8_t c[3]);
void fill_rect(render::Image& img, int x, int y, int w, int h, const std::uint8_t c[3]);
// Text with its top-left corner at (x, y), stb_easy_font scaled `scale` times.
void draw_text(render::Image& img, int x, int y, const std::string& s, const std::uint8_t c[3],
               int scale = 2);

}  // namespace brownout::tools
