#version 330 core
// Dust: adds (w a L, tau) of one cluster into an RGBA32F target and w a
// into a second with additive blending (docs/model.md, Rendering, steps
// 2-3: the colour's weights). Order independent: the frame's dust takes the
// colour sum(w a L) / sum(w a) and the exact transmittance exp(-sum tau).
// w is the cluster's transmittance from the eye (dust.vert's v_weight), a
// its opacity on this ray, 1 - exp(-tau): together its share of the ray's
// light by the emission-absorption integral. Unlit frames take w = 1 and
// a = tau (the mean by optical depth, as the metrics' frames always were).
// COARSE: a coarse level's cell, to the cell's nearest and farthest
// terrain (dust_pass.cpp).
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

uniform int u_lit;
// The cluster's share of the ray's light before what lies in front of it
// (above): its opacity in lit frames, its optical depth in unlit ones. A
// series below 1e-3, where 1 - exp(-tau) loses float's digits.
float share(float tau) {
  if (u_lit == 0) return tau;
  return tau < 1e-3 ? tau * (1.0 - 0.5 * tau) : 1.0 - exp(-tau);
}
vec2 share(vec2 tau) { return vec2(share(tau.x), share(tau.y)); }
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
// of w a L's channels to each. dust_upsample.frag interpolates the
// detail's factors (the ratios of the sums with it to these) across cells
// whose distances differ, where it cannot take the sums themselves.
layout(location = 2) out vec4 o_plain;
// The colour's weights: w a to the nearest and farthest terrain, with
// the detail and without (as o_plain, for the detail's factor on them).
layout(location = 3) out vec4 o_weight;

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  vec2 plain_tau = visible_optical_depth_range(g);
  float w = v_weight.x;
  vec2 plain = w * share(plain_tau);
  if (increment()) {
    // What the lumps add: with the detail's factors less without them.
    vec2 f = windowed(c.detail, g);
    vec2 with_lumps = w * share(plain_tau * f.x);
    vec2 light = with_lumps * f.y - plain;
    o_accumulation_near = vec4(c.radiance * light.x, plain_tau.x * (f.x - 1.0));
    o_accumulation_far = vec4(c.radiance * light.y, plain_tau.y * (f.x - 1.0));
    o_plain = vec4(0.0);  // nothing without the detail
    o_weight = vec4(with_lumps - plain, 0.0, 0.0);
    return;
  }
  vec2 tau = plain_tau * c.detail.x;
  vec2 weight = w * share(tau);
  vec3 radiance = c.radiance * c.detail.y;
  o_accumulation_near = vec4(radiance * weight.x, tau.x);
  o_accumulation_far = vec4(radiance * weight.y, tau.y);
  float channels = c.radiance.r + c.radiance.g + c.radiance.b;
  o_plain = vec4(plain_tau, channels * plain);
  o_weight = vec4(weight, plain);
}
#else
layout(location = 0) out vec4 o_accumulation;
layout(location = 1) out vec4 o_weight;  // w a (R)

void main() {
  RayGeometry g = ray_geometry();
  ClusterHere c = cluster_here(g);
  float plain_tau = visible_optical_depth(g);
  float w = v_weight.x;
  if (increment()) {
    // What the lumps add (the COARSE branch above).
    vec2 f = windowed(c.detail, g);
    float plain = w * share(plain_tau), with_lumps = w * share(plain_tau * f.x);
    o_accumulation = vec4(c.radiance * (with_lumps * f.y - plain), plain_tau * (f.x - 1.0));
    o_weight = vec4(with_lumps - plain, 0.0, 0.0, 0.0);
    return;
  }
  float tau = plain_tau * c.detail.x;
  float weight = w * share(tau);
  o_accumulation = vec4(c.radiance * c.detail.y * weight, tau);
  o_weight = vec4(weight, 0.0, 0.0, 0.0);
}
#endif
