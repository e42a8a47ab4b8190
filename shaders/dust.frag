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

// The cluster where this ray meets it: its radiance without the detail and
// its detail's (density, radiance) factors, both read at one point of the
// ray, the mean of the cluster's particles on it (dust_detail.glsl),
// computed once. The airframes' shadow takes the single-scattered sun away
// there. The sun scattered more than once has crossed the cloud from
// elsewhere (render/cluster_lighting.h: the octaves, each a wider
// diffusion), and the shaft an airframe casts is a few metres across: that
// light fills the shadow as the sky's does.
struct ClusterHere {
  vec3 radiance;  // without the detail's factor
  vec2 detail;    // (density, radiance) factors; (1, 1) without detail
};

ClusterHere cluster_here(RayGeometry g) {
  bool detail = v_detail0.w > 0.0, shadowed = u_aircraft_shadowed != 0;
  float s = detail || shadowed ? detail_point(g) : 0.0;
  ClusterHere c;
  c.detail = detail ? detail_factors(s) : vec2(1.0);
  c.radiance = v_radiance_tau.rgb;
  if (shadowed) c.radiance -= v_sun_direct * (1.0 - aircraft_sun(u_eye + v_ray * (s * inversesqrt(dot(v_ray, v_ray)))));
  return c;
}

#ifdef COARSE
layout(location = 0) out vec4 o_accumulation_near;
layout(location = 1) out vec4 o_accumulation_far;
// Without the detail: tau to the nearest and farthest terrain, and the sum
// of tau L's channels to each. dust_upsample.frag interpolates the
// detail's factors (the ratios of the sums with it to these) across cells
// whose distances differ, where it cannot take the sums themselves.
layout(location = 2) out vec4 o_plain;

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  vec2 plain_tau = visible_optical_depth_range(g);
  vec2 tau = plain_tau * c.detail.x;
  vec3 radiance = c.radiance * c.detail.y;
  o_accumulation_near = vec4(radiance * tau.x, tau.x);
  o_accumulation_far = vec4(radiance * tau.y, tau.y);
  float channels = c.radiance.r + c.radiance.g + c.radiance.b;
  o_plain = vec4(plain_tau, channels * plain_tau);
}
#else
out vec4 o_accumulation;

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  float tau = visible_optical_depth(g) * c.detail.x;
  vec3 radiance = c.radiance * c.detail.y;
  o_accumulation = vec4(radiance * tau, tau);
}
#endif
