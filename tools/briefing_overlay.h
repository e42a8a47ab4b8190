#pragma once
// The heads-up text of a briefing video: time, radar altitude (ft), ground
// speed (kt) and the visibility metric, drawn into the frame with the
// TrueType font so PNGs and the MP4 agree. Text height scales with the image.

#include <optional>

#include "render/image.h"
#include "render/text_renderer.h"

namespace brownout::tools {

struct OverlayOptions {
  bool time = true, radar_altitude = true, ground_speed = true, visibility = true;
  double scale = 1.0;  // text height = scale x image height / 24
};

struct OverlayValues {
  double t = 0;                      // s
  double radar_altitude = 0;         // m above the terrain
  double ground_speed = 0;           // m/s
  std::optional<double> visibility;  // fraction of the lower field of view with the ground visible
  std::optional<double> landing_transmittance;  // eye to the landing point
};

void draw_overlay(render::Image& image, const render::TextRenderer& text, const OverlayOptions& options,
                  const OverlayValues& values);

}  // namespace brownout::tools
