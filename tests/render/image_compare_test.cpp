#include "render/image_compare.h"

#include <gtest/gtest.h>

namespace brownout::render {
namespace {

Image flat(int w, int h, std::uint8_t v) {
  return Image{w, h, std::vector<std::uint8_t>(size_t(w) * h * 4, v)};
}

TEST(ImageCompare, IdenticalImagesPass) {
  const CompareResult r = compare_images(flat(10, 10, 7), flat(10, 10, 7), {});
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.max_difference, 0);
}

TEST(ImageCompare, OnePixelBeyondMaxFails) {
  Image b = flat(100, 100, 50);
  b.pixel(3, 4)[1] = 59;  // d = 9 > 8
  const CompareResult r = compare_images(flat(100, 100, 50), b, {});
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.max_difference, 9);
}

TEST(ImageCompare, ManySmallDifferencesFailTheFractionRule) {
  Image b = flat(100, 100, 50);
  for (int x = 0; x < 60; ++x) b.pixel(x, 0)[0] = 53;  // 0.6% of pixels with d = 3
  const CompareResult r = compare_images(flat(100, 100, 50), b, {});
  EXPECT_EQ(r.max_difference, 3);
  EXPECT_NEAR(r.fraction_above_2, 0.006, 1e-12);
  EXPECT_FALSE(r.passed);
  CompareTolerance loose;
  loose.max_fraction_above_2 = 0.01;
  EXPECT_TRUE(compare_images(flat(100, 100, 50), b, loose).passed);
}

TEST(ImageCompare, MeanRule) {
  const CompareResult r = compare_images(flat(10, 10, 50), flat(10, 10, 52), {});
  EXPECT_DOUBLE_EQ(r.mean_difference, 2.0);
  EXPECT_FALSE(r.passed);  // max 2 and none > 2, but mean 2 > 0.5
}

TEST(ImageCompare, SizeMismatchFails) {
  EXPECT_FALSE(compare_images(flat(10, 10, 0), flat(10, 11, 0), {}).passed);
}

}  // namespace
}  // namespace brownout::render
