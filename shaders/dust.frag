#version 330 core
// Dust: adds (tau L, tau) of one cluster into an RGBA32F target with
// additive blending (docs/model.md, Rendering, steps 2-3). Order independent.
// COARSE: a coarse level's cell, two targets, to the cell's nearest and
// farthest terrain (dust_pass.cpp).
#include "optical_depth.glsl"
#include "dust_detail.glsl"

#ifdef COARSE
layout(location = 0) out vec4 o_accumulation_near;
layout(location = 1) out vec4 o_accumulation_far;

void main() {
  RayGeometry g = ray_geometry();
  vec2 tau = visible_optical_depth_range(g);
  vec2 f = detail_here(g);
  tau *= f.x;
  vec3 radiance = v_radiance_tau.rgb * f.y;
  o_accumulation_near = vec4(radiance * tau.x, tau.x);
  o_accumulation_far = vec4(radiance * tau.y, tau.y);
}
#else
out vec4 o_accumulation;

void main() {
  RayGeometry g = ray_geometry();
  float tau = visible_optical_depth(g);
  vec2 f = detail_here(g);
  tau *= f.x;
  vec3 radiance = v_radiance_tau.rgb * f.y;
  o_accumulation = vec4(radiance * tau, tau);
}
#endif
