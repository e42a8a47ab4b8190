#pragma once
// What each stage of a frame costs (FrameRenderer::stage_times), summed
// over the frames drawn, s: the render command's timing line splits its
// render time by them. Each GL stage is timed to its end (glFinish), the
// lighting grid on the CPU.

#include <string>

namespace brownout::render {

struct FrameStageTimes {
  double aircraft_shadow = 0;  // the airframes' shadow map
  double lighting = 0;         // the lighting grid: light at each cluster, the clouds' shadow (CPU)
  double surfaces = 0;         // sky, terrain (with its objects and marking), airframes, cockpit frame
  double discs = 0;            // the rotor discs' layer
  double dust = 0;             // the dust pass (its coarse levels, with detail, and their upsampling)
  double dust_over_discs = 0;  // the dust in front of the discs
  double resolve = 0;          // to 8 bits, and the read-back
  double overlay = 0;          // the briefing overlay and a comparison's panels (tools/job)

  FrameStageTimes& operator+=(const FrameStageTimes& o) {
    aircraft_shadow += o.aircraft_shadow;
    lighting += o.lighting;
    surfaces += o.surfaces;
    discs += o.discs;
    dust += o.dust;
    dust_over_discs += o.dust_over_discs;
    resolve += o.resolve;
    overlay += o.overlay;
    return *this;
  }
  // "aircraft shadow 1.2, lighting 20.3, ..." in ms per frame over `frames`.
  std::string per_frame_ms(int frames) const;
};

}  // namespace brownout::render
