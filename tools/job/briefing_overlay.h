#pragma once
// The heads-up text of a briefing video: time, radar altitude (ft), ground
// speed (kt) and the visibility metric, drawn into the frame with the
// TrueType font so PNGs and the MP4 agree. Text height scales with the image.

#include <optional>
#include <string>
#include <vector>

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
  // Whether the landing point is inside this view's frame. A transmittance
  // to a point the viewer cannot see (straight below the cockpit, in the
  // clear core under the rotor, while the dust blinds the windscreen) would
  // read as good visibility: out of view the overlay says so instead.
  bool landing_in_view = true;
};

// The overlay's lines of text, top to bottom.
std::vector<std::string> overlay_lines(const OverlayOptions& options, const OverlayValues& values);

void draw_overlay(render::Image& image, const render::TextRenderer& text, const OverlayOptions& options,
                  const OverlayValues& values);

}  // namespace brownout::tools
