#include "render/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace brownout::render {
namespace {

int pixel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace

std::string CompareResult::summary(const CompareTolerance& t) const {
  char buf[256];
  if (!same_size) return "images differ in size: fail";
  std::snprintf(buf, sizeof buf,
                "max %d, %.3f%% > 2, mean %.3f: %s (tolerance max %d, %.3f%% > 2, mean %.3f)",
                max_difference, 100.0 * fraction_above_2, mean_difference,
                passed ? "pass" : "FAIL", t.max_difference, 100.0 * t.max_fraction_above_2,
                t.max_mean_difference);
  return buf;
}

CompareResult compare_images(const Image& expected, const Image& actual,
                             const CompareTolerance& tolerance) {
  CompareResult r;
  if (expected.width != actual.width || expected.height != actual.height) {
    r.same_size = false;
    return r;
  }
  const size_t n = size_t(expected.width) * expected.height;
  size_t above = 0;
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const int d = pixel_difference(&expected.rgba[i * 4], &actual.rgba[i * 4]);
    r.max_difference = std::max(r.max_difference, d);
    above += d > 2;
    sum += d;
  }
  r.fraction_above_2 = n ? double(above) / n : 0.0;
  r.mean_difference = n ? sum / n : 0.0;
  r.passed = r.max_difference <= tolerance.max_difference &&
             r.fraction_above_2 <= tolerance.max_fraction_above_2 &&
             r.mean_difference <= tolerance.max_mean_difference;
  return r;
}

Image difference_image(const Image& expected, const Image& actual) {
  const int w = std::min(expected.width, actual.width);
  const int h = std::min(expected.height, actual.height);
  Image out{w, h, std::vector<std::uint8_t>(size_t(w) * h * 4, 0)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = pixel_difference(expected.pixel(x, y), actual.pixel(x, y));
      std::uint8_t* p = out.pixel(x, y);
      if (d > 2) {
        p[0] = std::uint8_t(std::min(255, 96 + d * 8));
      } else {
        p[0] = p[1] = p[2] = std::uint8_t(d * 40);
      }
      p[3] = 255;
    }
  return out;
}

}  // namespace brownout::render
