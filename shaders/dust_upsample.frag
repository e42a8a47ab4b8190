#version 330 core
// Adds a coarse dust level into the next finer one (dust_pass.cpp): the
// full-resolution accumulation, or a coarse level's two sums, to each of
// its cells' nearest and farthest terrain. Bilinear over the four nearest
// source cells, each taken at the target's terrain distance (between the
// source cell's values at its nearest and farthest terrain); source cells
// whose distance range does not reach that distance (the other side of a
// silhouette, sky beside terrain, the aircraft against the ground) are left
// out and the rest renormalised. The source cell that holds the target
// pixel or cell qualifies by construction (its range covers the target's).
// The sub-cluster detail (dust_detail.glsl) makes each cell's sums differ
// from its neighbours' by that cell's lumps. Where the test above leaves a
// neighbour out on a continuous surface (ground seen at a grazing angle,
// whose cells' distance ranges abut instead of overlapping), its lumps
// would be left out with it, and the frame would show the rows of cells as
// bands. So the detail's two factors, on tau and on tau L (the ratios of
// the sums with the detail to those without it, u_plain), are interpolated
// over every neighbour with a surface, each taken at the target distance
// clamped into its range, and replace the factors of the sums interpolated
// as above. A neighbour across a silhouette then errs in the factors only:
// the far side's lumps, within the detail's amplitude, and never the far
// side's amount of dust. Without detail the sums are exactly the test's. Built
// twice: with DETAIL for frames that draw it; without, u_plain is not read
// (llvmpipe fetches textures behind a uniform branch: the frame's pass
// 6% slower with one).
uniform sampler2D u_near;          // source level: sum (w a L, tau) to each cell's nearest terrain (dust.frag)
uniform sampler2D u_far;           // ... to its farthest
uniform sampler2D u_plain;         // ... without the detail: tau to each, the sum of w a L's channels to each
uniform sampler2D u_weight;        // ... the colour's weights, w a, to each, with the detail and without
uniform sampler2D u_range;         // source level: RG, each cell's nearest and farthest distance
uniform sampler2D u_target_range;  // the frame's distances (R), or the coarse target's ranges (RG)
uniform int u_coarse_target;       // 1: the target is a coarse level (four outputs, a border cell)
uniform float u_target_cell;       // pixels per target cell side (1 for the frame)
uniform float u_source_cell;       // pixels per source cell side
uniform float u_depth_slack;       // relative distance by which a cell's range may miss
layout(location = 0) out vec4 o_near;    // the frame's sum, or the target's to its nearest terrain
layout(location = 1) out vec4 o_far;     // the frame's weight (R), or the target's sum to its farthest terrain
layout(location = 2) out vec4 o_plain;   // the target's without the detail, as u_plain
layout(location = 3) out vec4 o_weight;  // the target's weights, as u_weight

struct Sample {
  vec4 sum;      // (w a L, tau) with the detail
  vec2 plain;    // without it: tau, the sum of w a L's channels
  vec2 weight;   // the colour's weight, w a, with the detail and without
};

Sample sample_at(vec2 f, float d) {
  ivec2 base = ivec2(floor(f));
  vec2 t = f - vec2(base);
  vec4 sum = vec4(0.0);
  vec2 plain = vec2(0.0);
  vec2 colour_weight = vec2(0.0);
  float weight = 0.0;
  vec2 with_detail = vec2(0.0), without = vec2(0.0);  // the factors' terms, over every neighbour with a surface
  vec2 weight_terms = vec2(0.0);                      // ... and the colour weight's (with, without)
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      ivec2 c = base + ivec2(i, j);
      vec2 range = texelFetch(u_range, c, 0).rg;
      if (range.y < 0.0) continue;  // no surface
      float w = (i == 0 ? 1.0 - t.x : t.x) * (j == 0 ? 1.0 - t.y : t.y);
      float span = range.y - range.x;
      float a = span > 0.0 ? clamp((d - range.x) / span, 0.0, 1.0) : 0.0;
      vec4 here = mix(texelFetch(u_near, c, 0), texelFetch(u_far, c, 0), a);
      vec4 wr = texelFetch(u_weight, c, 0);
      vec2 weight_here = vec2(mix(wr.x, wr.y, a), mix(wr.z, wr.w, a));
#ifdef DETAIL
      vec4 p = texelFetch(u_plain, c, 0);
      vec2 plain_here = vec2(mix(p.x, p.y, a), mix(p.z, p.w, a));
      with_detail += w * vec2(here.a, here.r + here.g + here.b);
      without += w * plain_here;
      weight_terms += w * weight_here;
#else
      vec2 plain_here = vec2(here.a, 0.0);
#endif
      float slack = u_depth_slack * d;
      if (d < range.x - slack || d > range.y + slack) continue;
      sum += w * here;
      plain += w * plain_here;
      colour_weight += w * weight_here;
      weight += w;
    }
  Sample s = Sample(vec4(0.0), vec2(0.0), vec2(0.0));
  if (!(weight > 0.0)) return s;
  s.sum = sum / weight;
  s.plain = plain / weight;
  s.weight = colour_weight / weight;
#ifdef DETAIL
  // Where no cluster's lumps reach, the tau terms are the same numbers:
  // nothing to replace. The factor on tau L keeps the colour of the sums
  // the test took: the detail's radiance factor is grey.
  vec3 strict_radiance = s.sum.rgb;
  float strict_channels = strict_radiance.r + strict_radiance.g + strict_radiance.b;
  if (with_detail.x != without.x) {
    if (without.x > 0.0) s.sum.a = s.plain.x * (with_detail.x / without.x);
    // The colour's weight, as tau: its colour then has the same factors'
    // neighbours as tau L's.
    if (weight_terms.y > 0.0) s.weight.x = s.weight.y * (weight_terms.x / weight_terms.y);
    if (without.y > 0.0 && strict_channels > 0.0)
      s.sum.rgb = strict_radiance * (s.plain.y * (with_detail.y / without.y) / strict_channels);
  }
#endif
  return s;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // The target's centre in frame pixels: a coarse target's texel k is cell
  // k - 1, covering pixels [k - 1, k) u_target_cell.
  vec2 x = u_coarse_target != 0 ? (gl_FragCoord.xy - 1.0) * u_target_cell : gl_FragCoord.xy;
  // Source cell centres sit at integer + 0.5 of its texels, one border cell in.
  vec2 f = x / u_source_cell + 1.0 - 0.5;
  if (u_coarse_target != 0) {
    vec2 range = texelFetch(u_target_range, p, 0).rg;
    Sample n = sample_at(f, range.x);
    Sample r = range.y > range.x ? sample_at(f, range.y) : n;
    o_near = n.sum;
    o_far = r.sum;
    o_plain = vec4(n.plain.x, r.plain.x, n.plain.y, r.plain.y);
    o_weight = vec4(n.weight.x, r.weight.x, n.weight.y, r.weight.y);
  } else {
    Sample n = sample_at(f, texelFetch(u_target_range, p, 0).r);
    o_near = n.sum;
    o_far = vec4(n.weight.x, 0.0, 0.0, 0.0);
    o_plain = vec4(0.0);
    o_weight = vec4(0.0);
  }
}
