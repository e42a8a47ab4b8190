#include "render/frame_stage_times.h"

#include <algorithm>
#include <cstdio>

namespace brownout::render {

std::string FrameStageTimes::per_frame_ms(int frames) const {
  const double k = 1e3 / std::max(frames, 1);
  char line[320];
  std::snprintf(line, sizeof line,
                "aircraft shadow %.1f, lighting %.1f, sky/terrain/aircraft %.1f, discs %.1f, dust %.1f, "
                "dust over discs %.1f, resolve %.1f, overlay %.1f",
                k * aircraft_shadow, k * lighting, k * surfaces, k * discs, k * dust, k * dust_over_discs,
                k * resolve, k * overlay);
  return line;
}

}  // namespace brownout::render
