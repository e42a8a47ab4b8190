#version 330 core
// Dust: adds (tau L, tau) of one cluster into an RGBA32F target with
// additive blending (docs/model.md, Rendering, steps 2-3). Order independent.
// COARSE: a coarse level's cell, two targets, to the cell's nearest and
// farthest terrain (dust_pass.cpp).
#include "optical_depth.glsl"
#include "dust_detail.glsl"
#include "aircraft_shadow.glsl"

uniform vec3 u_eye;
flat in vec3 v_sun_direct;  // the single-scattered sun's share of the radiance (dust.vert)

// The cluster's radiance where this ray meets it: the airframes' shadow
// takes the single-scattered sun away at the mean of the cluster's
// particles on the ray (dust_detail.glsl's point). The sun scattered more
// than once has crossed the cloud from elsewhere (render/cluster_lighting.h:
// the octaves, each a wider diffusion), and the shaft an airframe casts is
// a few metres across: that light fills the shadow as the sky's does.
vec3 radiance_here(RayGeometry g) {
  vec3 radiance = v_radiance_tau.rgb;
  if (u_aircraft_shadowed != 0) {
    vec3 point = u_eye + v_ray * (detail_point(g) * inversesqrt(dot(v_ray, v_ray)));
    radiance -= v_sun_direct * (1.0 - aircraft_sun(point));
  }
  return radiance;
}

#ifdef COARSE
layout(location = 0) out vec4 o_accumulation_near;
layout(location = 1) out vec4 o_accumulation_far;

void main() {
  RayGeometry g = ray_geometry();
  vec2 tau = visible_optical_depth_range(g);
  vec2 f = detail_here(g);
  tau *= f.x;
  vec3 radiance = radiance_here(g) * f.y;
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
  vec3 radiance = radiance_here(g) * f.y;
  o_accumulation = vec4(radiance * tau, tau);
}
#endif
