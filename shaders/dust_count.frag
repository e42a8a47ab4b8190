#version 330 core
// Benchmark helper: keeps only the fragments whose line optical depth is
// above epsilon, so an occlusion query counts them.
uniform float u_epsilon;
out vec4 o_accumulation;

#include "optical_depth.glsl"

void main() {
  if (ray_geometry().line_tau <= u_epsilon) discard;
  o_accumulation = vec4(0.0, 0.0, 0.0, 1.0);
}
