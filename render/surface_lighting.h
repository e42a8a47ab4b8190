#pragma once
// Uniforms of the lit opaque surfaces (terrain, aircraft): sun, ambient,
// and the aerial perspective that fades them into the horizon colour.

#include "render/render_settings.h"
#include "render/shader_program.h"

namespace brownout::render {

inline void set_surface_lighting_uniforms(const ShaderProgram& program, const RenderSettings& s) {
  program.set("u_lit", s.lit ? 1 : 0);
  program.set("u_sun_direction", s.sun_direction);
  program.set("u_sun_color", s.sun_color);
  program.set("u_ambient", s.ambient);
  program.set("u_horizon", s.sky_horizon);
  // 3.912 = -ln(0.02): the visual range is where contrast falls to 2%.
  program.set("u_haze_extinction", 3.912f / s.haze_visual_range_m);
}

}  // namespace brownout::render
