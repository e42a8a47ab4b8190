#version 330 core
// Resolve (docs/model.md, Rendering, step 4): T = exp(-sum tau),
// L_dust = sum(w a L) / sum(w a), R = L_dust (1 - T) + T scene, w a each
// cluster's share of the ray's light (dust.frag; tau in unlit frames).
// Rotor discs (opacity a, premultiplied colour a C at ray distance d): the
// disc is seen through the dust in front of it (u_disc_accumulation, the
// dust to d), and what lies behind it through it:
//   out = (1 - a) R + L_front (1 - T_front) a + T_front a C,
// exact when the dust's radiance along the ray is one L (as R assumes).
uniform sampler2D u_scene;
uniform sampler2D u_accumulation;
uniform sampler2D u_discs;
uniform sampler2D u_disc_accumulation;
uniform sampler2D u_weight;       // sum(w a) (R)
uniform sampler2D u_disc_weight;  // ... of the dust in front of the discs
uniform int u_encode_srgb;
uniform int u_dither;
out vec4 o_color;

// Ordered dithering before the 8-bit write: a 4 x 4 Bayer threshold in
// (-1/2, 1/2) of one level, added to the encoded value, so that a smooth
// gradient's local mean keeps the fraction the 8 bits round away (no
// contour bands, which H.264 would widen). Mean preserving: the 16
// thresholds average to zero.
float bayer4(ivec2 p) {
  int m[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
  return (float(m[(p.y & 3) * 4 + (p.x & 3)]) + 0.5) / 16.0 - 0.5;
}

vec3 srgb_encode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

// Lit frames: a film's shoulder above the knee instead of a clip at 1.
// Sunlit dust over bright ground, lit by the sun, the sky and the ground
// (dust.vert), passes 1 where the clip took its structure and its edge
// (the chase golden: 12% of its red channel at the top level, 6% before
// the ground's light). Below the knee a frame is untouched: the knee
// lies above the sky's horizon (0.76) and sunlit soil (about 0.45). Dust,
// the sun's disc and its halo, sunlit snow and the pad's paint under a
// high sun reach it and are compressed alike; the curve keeps the slope
// there (1) and tends to 1.
const float KNEE = 0.8;
vec3 shoulder(vec3 c) {
  vec3 over = max(c - KNEE, 0.0);
  return mix(c, KNEE + (1.0 - KNEE) * (1.0 - exp(-over / (1.0 - KNEE))), step(KNEE, c));
}

// Every cluster's terms are non-negative; the lumps' increments, drawn
// at other cells than the smooth part they add to (dust.frag), can take a
// sum a rounding below zero where the lumps empty the dust.
vec3 dust_radiance(vec4 acc, float weight) { return weight > 0.0 ? max(acc.rgb, 0.0) / weight : vec3(0.0); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 scene = texelFetch(u_scene, p, 0).rgb;
  vec4 acc = texelFetch(u_accumulation, p, 0);
  float T = exp(-acc.a);
  vec3 c = dust_radiance(acc, texelFetch(u_weight, p, 0).r) * (1.0 - T) + T * scene;
  vec4 disc = texelFetch(u_discs, p, 0);
  if (disc.a > 0.0) {
    vec4 front = texelFetch(u_disc_accumulation, p, 0);
    float T_front = exp(-front.a);
    c = (1.0 - disc.a) * c + disc.a * dust_radiance(front, texelFetch(u_disc_weight, p, 0).r) * (1.0 - T_front) + T_front * disc.rgb;
  }
  vec3 encoded = u_encode_srgb != 0 ? srgb_encode(shoulder(c)) : clamp(c, 0.0, 1.0);
  if (u_dither != 0) encoded = clamp(encoded + bayer4(p) / 255.0, 0.0, 1.0);
  o_color = vec4(encoded, 1.0);
}
