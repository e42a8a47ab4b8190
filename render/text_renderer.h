#pragma once
// Anti-aliased text drawn into an image on the CPU with stb_truetype from a
// TrueType font (DejaVu Sans from fonts-dejavu-core by default): overlays
// and labels land in the PNG frames and the video alike.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "render/image.h"

namespace brownout::render {

// Where the default font is: $BROWNOUT_FONT, else Debian's DejaVu Sans.
std::filesystem::path default_font_path();

class TextRenderer {
 public:
  // Throws SystemError naming the file (and the package) when the font is
  // missing or not a TrueType font.
  explicit TextRenderer(const std::filesystem::path& font);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  // Draws `text` (ASCII and Latin-1 as UTF-8) with its baseline at y and
  // its left edge at x, `pixel_height` tall (ascent to descent), blending
  // `color` by the glyph coverage.
  void draw(Image& image, int x, int y, double pixel_height, const std::string& text,
            const Eigen::Vector3f& color) const;
  // Width of `text` in pixels at that height.
  int width(double pixel_height, const std::string& text) const;
  // Ascent above the baseline, pixels.
  int ascent(double pixel_height) const;

 private:
  std::vector<unsigned char> data_;
  struct FontInfo;
  FontInfo* font_;
};

// Darkens the rectangle [x0, x1) x [y0, y1) towards black by `amount` (0..1):
// a backdrop that keeps text legible over sky and dust.
void shade_rect(Image& image, int x0, int y0, int x1, int y1, float amount);

}  // namespace brownout::render
