#include "render/text_renderer.h"

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "common/error.h"

namespace brownout::render {

struct TextRenderer::FontInfo {
  stbtt_fontinfo info;
};

namespace {

// UTF-8 to code points (anything malformed becomes '?').
std::vector<int> code_points(const std::string& s) {
  std::vector<int> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + size_t(n) >= s.size() + (n == 0 ? 1 : 0)) {
      out.push_back('?');
      ++i;
      continue;
    }
    int cp = n == 0 ? c : c & (0x3f >> n);
    for (int k = 1; k <= n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + size_t(k)]) & 0x3f);
    out.push_back(cp);
    i += size_t(n) + 1;
  }
  return out;
}

}  // namespace

std::filesystem::path default_font_path() {
  const char* env = std::getenv("BROWNOUT_FONT");
  return (env && *env) ? std::filesystem::path(env)
                       : std::filesystem::path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
}

TextRenderer::TextRenderer(const std::filesystem::path& font) : font_(new FontInfo) {
  std::ifstream in(font, std::ios::binary);
  if (in) data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = data_.empty() ? -1 : stbtt_GetFontOffsetForIndex(data_.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&font_->info, data_.data(), offset)) {
    delete font_;
    throw SystemError("font: " + font.string() +
                      (data_.empty() ? ": cannot read it (apt-get install fonts-dejavu-core, or set BROWNOUT_FONT)"
                                     : ": not a TrueType font"));
  }
}

TextRenderer::~TextRenderer() { delete font_; }

int TextRenderer::ascent(double pixel_height) const {
  int asc, desc, gap;
  stbtt_GetFontVMetrics(&font_->info, &asc, &desc, &gap);
  return int(std::lround(asc * stbtt_ScaleForPixelHeight(&font_->info, float(pixel_height))));
}

int TextRenderer::width(double pixel_height, const std::string& text) const {
  const float scale = stbtt_ScaleForPixelHeight(&font_->info, float(pixel_height));
  const std::vector<int> cps = code_points(text);
  float x = 0;
  for (size_t i = 0; i < cps.size(); ++i) {
    int advance, bearing;
    stbtt_GetCodepointHMetrics(&font_->info, cps[i], &advance, &bearing);
    x += advance * scale;
    if (i + 1 < cps.size()) x += scale * stbtt_GetCodepointKernAdvance(&font_->info, cps[i], cps[i + 1]);
  }
  return int(std::ceil(x));
}

void TextRenderer::draw(Image& image, int x, int y, double pixel_height, const std::string& text,
                        const Eigen::Vector3f& color) const {
  const float scale = stbtt_ScaleForPixelHeight(&font_->info, float(pixel_height));
  const std::vector<int> cps = code_points(text);
  float pen = float(x);
  for (size_t i = 0; i < cps.size(); ++i) {
    int advance, bearing;
    stbtt_GetCodepointHMetrics(&font_->info, cps[i], &advance, &bearing);
    // Rendered at the pen's sub-pixel position so spacing stays even.
    const float shift = pen - std::floor(pen);
    int w = 0, h = 0, ox = 0, oy = 0;
    unsigned char* glyph =
        stbtt_GetCodepointBitmapSubpixel(&font_->info, scale, scale, shift, 0, cps[i], &w, &h, &ox, &oy);
    for (int gy = 0; gy < h; ++gy)
      for (int gx = 0; gx < w; ++gx) {
        const int px = int(std::floor(pen)) + ox + gx, py = y + oy + gy;
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const float a = glyph[gy * w + gx] / 255.0f;
        if (a <= 0) continue;
        std::uint8_t* p = image.pixel(px, py);
        for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(p[c] * (1 - a) + 255.0f * color[c] * a));
      }
    stbtt_FreeBitmap(glyph, nullptr);
    pen += advance * scale;
    if (i + 1 < cps.size()) pen += scale * stbtt_GetCodepointKernAdvance(&font_->info, cps[i], cps[i + 1]);
  }
}

void shade_rect(Image& image, int x0, int y0, int x1, int y1, float amount) {
  x0 = std::clamp(x0, 0, image.width), x1 = std::clamp(x1, 0, image.width);
  y0 = std::clamp(y0, 0, image.height), y1 = std::clamp(y1, 0, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(p[c] * (1 - amount)));
    }
}

}  // namespace brownout::render
