// Sub-cluster detail (render/dust_detail.h; docs/model.md, Rendering:
// detail), included by dust.frag after optical_depth.glsl. Lit frames draw
// a cluster's density as its Gaussian times 1 + a n, n a zero-mean noise
// carried with the dust, read where the ray meets the cluster: at the mean
// of the cluster's particles on the ray ahead of the eye.

flat in vec3 v_to_centre;  // c - eye
flat in vec4 v_detail0;    // first sample's tile offset xyz, amplitude a (0: no detail)
flat in vec4 v_detail1;    // second sample's tile offset xyz, first sample's tile units per metre
flat in float v_shade;     // the lumps' self-shadowing weight (dust.vert)

uniform sampler3D u_detail_noise;
uniform vec3 u_sun_direction;
// The second sample's frequency over the first's and its weight
// (render/dust_detail.h: kDetailSecondScale, kDetailSecondWeight).
uniform vec2 u_detail_second;

const float INV_SQRT_2PI = 0.39894228040;

// The mean ray parameter of the cluster's particles on the ray ahead of
// the eye (the mean of a normal truncated to s >= 0): where along the ray
// its optical depth comes from. The terrain's end is left out on purpose:
// a coarse cell knows the terrain only as a range of distances, and noise
// read at a cell's nearest terrain jumps from one row of cells to the next.
float detail_point(RayGeometry g) {
#if defined(EYE_OUTSIDE)
  // The eye lies past 5.5 sigma (optical_depth.glsl): the whole line.
  return g.s_centre;
#else
  float inv_sigma = v_sigma_terms.y;
  float lo = -g.s_centre * inv_sigma;
  // Mean of N(s_c, sigma) on [0, inf): s_c + sigma phi(lo) / Q(lo).
  float mass = lo >= 0.0 ? upper_tail(lo) : 1.0 - upper_tail(-lo);
  if (!(mass > 1e-20)) return 0.0;
  return g.s_centre + INV_SQRT_2PI * exp(-0.5 * lo * lo) / (mass * inv_sigma);
#endif
}

// (density factor, radiance factor) at ray parameter s.
vec2 detail_factors(float s) {
  vec3 rel = v_ray * (s * inversesqrt(dot(v_ray, v_ray))) - v_to_centre;  // from the centroid, m
  vec3 q = rel * v_detail1.w;
  vec4 first = texture(u_detail_noise, q + v_detail0.xyz);
  // The second sample on axes turned (x, y, z -> y, z, x) and at another
  // scale, so the two lattices never share a plane.
  float second = texture(u_detail_noise, q.yzx * u_detail_second.x + v_detail1.xyz).r;
  float n = (first.r + u_detail_second.y * second) / (1.0 + u_detail_second.y);  // |n| <= 1
  float density = 1.0 + v_detail0.w * n;
  // Where the density rises toward the sun the point lies in its lump's
  // shadow: to first order its optical depth toward the sun exceeds the
  // lump's mean by the density's rise over the half lump between it and
  // the lump's sunward edge, half the gradient per lump times the lump's
  // own depth (dust.vert's v_shade). The coarse sample's gradient stands
  // for n's: n's own, with the finer sample's steeper lumps, is 1.25 times
  // as large in rms, but those are the lumps the fast pass filters. Zero
  // mean like the gradient; bounded where the first order fails.
  float light = clamp(1.0 - 0.5 * v_shade * dot(first.gba, u_sun_direction), 0.25, 1.75);
  return vec2(density, light);
}

