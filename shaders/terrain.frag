#version 330 core
// Terrain: Lambertian albedo under sun and ambient light, the sun through
// the clouds' shadow, fading into the horizon colour with distance (aerial
// perspective). Unlit mode: albedo.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
uniform vec3 u_eye;
uniform int u_lit;
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform vec3 u_horizon;
uniform float u_haze_extinction;  // 1/m; 3.912 / visual range (2% contrast)

layout(location = 0) out vec4 o_color;

#define TERRAIN_SURFACE
#include "sun_shadow.glsl"
#include "aircraft_shadow.glsl"

// Ground detail for lit frames (u_texture; docs/model.md, Rendering: the
// ground's texture): the mesh's vertices are metres apart, but a pilot
// reads height and drift from texture at the metre scale. Value noise in
// world coordinates, faded out where a pixel covers more than a cell so
// it never aliases.
uniform int u_texture;
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }
float value_noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}
float detail(vec2 xy, float footprint) {
  float d = 0.0;
  for (int k = 0; k < 3; ++k) {
    float cell = 0.5 * pow(4.0, float(k));  // 0.5 m, 2 m, 8 m
    float fade = clamp(2.0 - 2.0 * footprint / cell, 0.0, 1.0);
    d += fade * (value_noise(xy / cell) - 0.5);
  }
  return d;
}
layout(location = 1) out float o_distance;

// The landing marking (render_settings.h): coverage 0..1 of the paint at a
// point, each edge smoothed over the pixel's footprint so it never aliases.
uniform int u_pad_marking;
uniform vec2 u_pad_centre;
uniform vec2 u_pad_forward;
float inside(float distance_to_edge, float aa) { return 1.0 - smoothstep(-aa, aa, distance_to_edge); }
float box(vec2 q, vec2 centre, vec2 half_size, float aa) {
  vec2 d = abs(q - centre) - half_size;
  return inside(d.x, aa) * inside(d.y, aa);
}
float pad_paint(vec2 xy, float footprint) {
  vec2 d = xy - u_pad_centre;
  // Across (to the right of the approach) and along it.
  vec2 q = vec2(dot(d, vec2(u_pad_forward.y, -u_pad_forward.x)), dot(d, u_pad_forward));
  float aa = 0.5 * footprint + 0.01;
  float r = length(q);
  float ring = inside(5.0 - r, aa) * inside(r - 6.0, aa);
  float h = max(max(box(q, vec2(-1.125, 0.0), vec2(0.375, 2.0), aa), box(q, vec2(1.125, 0.0), vec2(0.375, 2.0), aa)),
                box(q, vec2(0.0), vec2(1.5, 0.375), aa));
  return max(ring, h);
}

void main() {
  float distance_m = length(v_world - u_eye);
  // The fragment lies on its pixel's view ray: this is the ray parameter of
  // the surface, which the dust pass clips against.
  o_distance = distance_m;
  if (u_lit == 0) {
    o_color = vec4(v_color, 1.0);
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float footprint = length(fwidth(v_world.xy));
  vec3 albedo = u_texture != 0 ? v_color * (1.0 + 0.22 * detail(v_world.xy, footprint)) : v_color;
  if (u_pad_marking != 0) albedo = mix(albedo, vec3(0.85), pad_paint(v_world.xy, footprint));
  vec3 lit = albedo * (u_ambient + u_sun_color * sun_transmittance(v_world) * aircraft_sun(v_world) *
                               max(dot(n, u_sun_direction), 0.0));
  float haze = exp(-u_haze_extinction * distance_m);
  o_color = vec4(mix(u_horizon, lit, haze), 1.0);
}
