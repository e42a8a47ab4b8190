#version 330 core
// The aircraft: Lambertian under sun and ambient light, the sun through the
// clouds' shadow, with the terrain's aerial perspective; the ray distance
// for the dust pass. Unlit: flat colour.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
uniform vec3 u_eye;
uniform int u_lit;
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform vec3 u_horizon;
uniform float u_haze_extinction;
// 1: the cockpit's frame, which writes "no surface" (-1) for the dust passes:
// no dust lies between it and the eye (dust_pass.cpp leaves it out of the
// coarse cells' distance ranges, and every pass adds no dust there).
uniform int u_no_distance;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_distance;

#include "sun_shadow.glsl"
#include "rotor_blur.glsl"
#include "aircraft_shadow.glsl"

void main() {
  float distance_m = length(v_world - u_eye);
  o_distance = u_no_distance != 0 ? -1.0 : distance_m;
  // A rotor disc is as opaque as its blades' share of the shutter time;
  // the rest is solid.
  float alpha = 1.0;
  if (u_blades > 0) {
    // Both before the discard: their derivatives need the whole quad.
    float cover = blade_coverage(), rim = disc_rim();
    if (rim <= 0.0) discard;
    alpha = cover * rim;
  }
  if (u_lit == 0) {
    o_color = vec4(v_color * alpha, alpha);
    return;
  }
  vec3 n = normalize(v_normal);
  if (dot(n, u_eye - v_world) < 0.0) n = -n;  // the fin is one plate seen from both sides
  // A little sheen so the shape reads against dark ground.
  vec3 sun = u_sun_color * sun_transmittance(v_world);
  // The airframes' and the blades' shadow on the airframe (not on the
  // discs, nor the cockpit's frame, which the canopy lights). Read two
  // texels off the surface along its sunward normal: the map's own depth
  // of a surface varies across the 2 x 2 texels filtered, by up to a texel
  // times the slope toward the sun, which the constant bias alone does not
  // hold on a curved hull ("acne").
  float lambert = dot(n, u_sun_direction);
  if (u_blades == 0 && u_no_distance == 0 && lambert > 0.0)
    sun *= aircraft_sun(v_world + n * (2.0 * u_aircraft_shadow_texel));
  vec3 lit = v_color * (u_ambient + sun * max(dot(n, u_sun_direction), 0.0)) +
             0.04 * sun * pow(max(dot(reflect(-u_sun_direction, n), normalize(u_eye - v_world)), 0.0), 16.0);
  // Premultiplied by the opacity (the discs' layer blends "over").
  o_color = vec4(mix(u_horizon, lit, exp(-u_haze_extinction * distance_m)) * alpha, alpha);
}
