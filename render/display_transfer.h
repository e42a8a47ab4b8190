#pragma once
// The lit frames' display transfer (shaders/resolve.frag, mirrored): linear
// radiance -> the film's shoulder above the knee -> sRGB -> 8-bit level.
// The dust pass asks it how many levels a relative change of a cluster's
// light moves a pixel (dust_pass.cpp: where the lumps can show).

namespace brownout::render {

// resolve.frag's KNEE: radiance below it is written as it is.
inline constexpr double kShoulderKnee = 0.8;

// sRGB's encoding (IEC 61966-2-1) of a linear value clamped to [0, 1].
double srgb_encode(double linear);

// The shoulder: identity to the knee, then an exponential with the same
// slope there, tending to 1.
double shoulder(double radiance);

// The 8-bit level (0-255, unrounded, undithered) of a linear radiance in
// a lit frame: sRGB of the shoulder.
double display_level(double radiance);

// The levels a relative change of the radiance moves the output by:
// L d(level)/dL, the display's slope on a log scale (0 at L <= 0).
double display_contrast(double radiance);

}  // namespace brownout::render
