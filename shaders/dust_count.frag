#version 330 core
// Benchmark helper: keeps only the fragments whose line optical depth is
// above epsilon, so an occlusion query counts them.
flat in vec4 v_center_sigma;
flat in vec4 v_radiance_tau;
uniform float u_epsilon;
out vec4 o_accumulation;

#include "optical_depth.glsl"

void main() {
  float s_centre;
  if (line_optical_depth(v_center_sigma, v_radiance_tau.w, pixel_ray(), s_centre) <= u_epsilon)
    discard;
  o_accumulation = vec4(0.0, 0.0, 0.0, 1.0);
}
