#version 330 core
// Dust: adds (tau L, tau) of one cluster into an RGBA32F target with
// additive blending (DESIGN.md, Rendering, steps 2-3). Order independent.
out vec4 o_accumulation;

#include "optical_depth.glsl"

void main() {
  float tau = visible_optical_depth();
  o_accumulation = vec4(v_radiance_tau.rgb * tau, tau);
}
