#version 330 core
// Dust: adds (w tau L, tau) of one cluster into an RGBA32F target and
// w tau into a second with additive blending (docs/model.md, Rendering,
// steps 2-3). Order independent: the frame's dust takes the colour
// sum(w tau L) / sum(w tau), w the cluster's transmittance from the eye
// (dust.vert's v_weight; 1 in unlit frames), and the exact transmittance
// exp(-sum tau). COARSE: a coarse level's cell, to the cell's nearest and
// farthest terrain (dust_pass.cpp).
#include "optical_depth.glsl"
#include "dust_detail.glsl"
#include "aircraft_shadow.glsl"

uniform vec3 u_eye;
flat in vec3 v_sun_direct;  // the single-scattered sun's share of the radiance (dust.vert)
// The weight of its light in the frame's colour, w; for a detail
// increment, the window (the optical depths tau(b) where its lumps fade
// out and are whole) and 1 (dust.vert, dust_pass.cpp).
flat in vec4 v_weight;

// A cluster whose lumps need finer cells than its own size does is drawn
// twice (dust_pass.cpp): smooth at the cells its size needs, and here, at
// the finer cells, only what its lumps add to that: the increments of
// (w tau L, tau) and of w tau, faded out by the window where they are too
// small to show. The sums stay additive and the smooth part exact; the
// detail's factors have zero mean, and so have these.
bool increment() { return v_weight.w > 0.0; }
vec2 windowed(vec2 detail, RayGeometry g) {
  return 1.0 + (detail - 1.0) * smoothstep(v_weight.y, v_weight.z, g.line_tau);
}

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
// The colour's weights: w tau to the nearest and farthest terrain, with
// the detail and without it (as o_plain, for the detail's factor on them).
layout(location = 3) out vec4 o_weight;

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  vec2 plain_tau = visible_optical_depth_range(g);
  float w = v_weight.x;
  if (increment()) {
    vec2 f = windowed(c.detail, g);
    vec2 tau = plain_tau * (f.x - 1.0);
    vec3 light = w * c.radiance * (f.x * f.y - 1.0);
    o_accumulation_near = vec4(light * plain_tau.x, tau.x);
    o_accumulation_far = vec4(light * plain_tau.y, tau.y);
    o_plain = vec4(0.0);
    o_weight = vec4(w * tau, 0.0, 0.0);  // nothing without the detail
    return;
  }
  vec2 tau = plain_tau * c.detail.x;
  vec3 radiance = w * c.radiance * c.detail.y;
  o_accumulation_near = vec4(radiance * tau.x, tau.x);
  o_accumulation_far = vec4(radiance * tau.y, tau.y);
  float channels = w * (c.radiance.r + c.radiance.g + c.radiance.b);
  o_plain = vec4(plain_tau, channels * plain_tau);
  o_weight = vec4(w * tau, w * plain_tau);
}
#else
layout(location = 0) out vec4 o_accumulation;
layout(location = 1) out vec4 o_weight;  // w tau (R)

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  float plain_tau = visible_optical_depth(g);
  float w = v_weight.x;
  if (increment()) {
    vec2 f = windowed(c.detail, g);
    float tau = plain_tau * (f.x - 1.0);
    o_accumulation = vec4(w * c.radiance * (f.x * f.y - 1.0) * plain_tau, tau);
    o_weight = vec4(w * tau, 0.0, 0.0, 0.0);
    return;
  }
  float tau = plain_tau * c.detail.x;
  vec3 radiance = w * c.radiance * c.detail.y;
  o_accumulation = vec4(radiance * tau, tau);
  o_weight = vec4(w * tau, 0.0, 0.0, 0.0);
}
#endif
