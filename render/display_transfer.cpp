#include "render/display_transfer.h"

#include <algorithm>
#include <cmath>

namespace brownout::render {

namespace {

// IEC 61966-2-1 (sRGB): the linear segment below 0.0031308, then a power.
constexpr double kSrgbLinearBelow = 0.0031308;
constexpr double kSrgbGamma = 2.4;

double srgb_slope(double c) {
  if (c >= 1.0) return 0.0;
  return c <= kSrgbLinearBelow ? 12.92 : 1.055 / kSrgbGamma * std::pow(c, 1.0 / kSrgbGamma - 1.0);
}

}  // namespace

double srgb_encode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= kSrgbLinearBelow ? 12.92 * c : 1.055 * std::pow(c, 1.0 / kSrgbGamma) - 0.055;
}

double shoulder(double radiance) {
  if (radiance <= kShoulderKnee) return radiance;
  return kShoulderKnee + (1.0 - kShoulderKnee) *
                             (1.0 - std::exp(-(radiance - kShoulderKnee) / (1.0 - kShoulderKnee)));
}

double display_level(double radiance) { return 255.0 * srgb_encode(shoulder(radiance)); }

double display_contrast(double radiance) {
  if (!(radiance > 0.0)) return 0.0;
  const double shoulder_slope = radiance <= kShoulderKnee
                                    ? 1.0
                                    : std::exp(-(radiance - kShoulderKnee) / (1.0 - kShoulderKnee));
  return 255.0 * radiance * shoulder_slope * srgb_slope(shoulder(radiance));
}

}  // namespace brownout::render
