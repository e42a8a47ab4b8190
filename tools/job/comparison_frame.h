#pragma once
// A comparison frame: two panels side by side (one per aircraft, flown on
// the identical trajectory), each labelled with its aircraft's name, over a
// strip that plots both aircraft's eye-to-landing-point transmittance
// against time up to the current frame.

#include <string>
#include <vector>

#include "render/image.h"
#include "render/text_renderer.h"

namespace brownout::tools {

struct ComparisonSeries {
  std::string label;
  std::vector<double> transmittance;  // one per frame so far, frame 0 first
};

// Height of the strip under panels `panel_height` tall, pixels (even, so
// the frame stays encodable when the panels are).
int comparison_strip_height(int panel_height);

// `left` and `right` are the same size; frames are at `fps`, the flight
// lasts `frame_count` frames (the strip's time axis).
render::Image compose_comparison(const render::Image& left, const render::Image& right,
                                 const ComparisonSeries& a, const ComparisonSeries& b, double fps,
                                 int frame_count, const render::TextRenderer& text);

}  // namespace brownout::tools
