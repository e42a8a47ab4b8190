// Shared by the dust fragment shaders: the closed-form optical depth of one
// Gaussian cluster along the pixel's view ray, clipped to [eye, terrain].
// Mirrors physics/obscuration.cpp.
//
// Cost matters here (llvmpipe is fill bound): the vertex shader hands over
// the cluster's cross and dot products with the unnormalised pixel ray D,
// linear in screen space, so a fragment needs no normalize and no cross
// product: b^2 = |(c - eye) x D|^2 / |D|^2 and s_c = (c - eye) . D / |D|,
// exact for every pixel.

noperspective in vec3 v_across;
noperspective in vec3 v_ray;
noperspective in float v_along;
flat in vec4 v_radiance_tau;
flat in vec2 v_sigma_terms;

#ifdef COARSE
// A coarse level's cell (dust_pass.cpp): the nearest and farthest terrain
// ray parameter over the full-resolution pixels it covers.
uniform sampler2D u_distance;  // RG: min, max (1e30: sky)
#else
uniform sampler2D u_distance;  // ray parameter of the terrain (1e30: sky)
#endif

// Upper tail Q(x) = 1 - Phi(x) for x >= 0, from Abramowitz & Stegun 7.1.26
// (erfc(z) = t P(t) exp(-z^2), |error| <= 1.5e-7): accurate in relative
// terms far into the tail, where 1 - Phi would cancel.
float upper_tail(float x) {
  float z = x * 0.70710678118;
  float t = 1.0 / (1.0 + 0.3275911 * z);
  float poly = t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 +
               t * (-1.453152027 + t * 1.061405429))));
  return 0.5 * poly * exp(-z * z);
}

// Phi(hi) - Phi(lo) without cancellation.
float normal_interval(float lo, float hi) {
  if (lo >= 0.0) return upper_tail(lo) - upper_tail(hi);
  if (hi <= 0.0) return upper_tail(-hi) - upper_tail(-lo);
  return 1.0 - upper_tail(-lo) - upper_tail(hi);
}

struct RayGeometry {
  float line_tau;  // tau(b) over the infinite line
  float s_centre;  // ray parameter of the closest approach, m
};

RayGeometry ray_geometry() {
  float inv_ray = inversesqrt(dot(v_ray, v_ray));
  RayGeometry g;
  // tau(b) = tau0 exp(-b^2 / 2 sigma^2), as exp2 of a premultiplied exponent.
  g.line_tau = v_radiance_tau.w *
               exp2(dot(v_across, v_across) * (inv_ray * inv_ray) * v_sigma_terms.x);
  g.s_centre = v_along * inv_ray;
  return g;
}

// The visible part of the line optical depth for a segment from the eye
// to s_end.
float visible_optical_depth_to(RayGeometry g, float s_end) {
  float inv_sigma = v_sigma_terms.y;
  float hi = (s_end - g.s_centre) * inv_sigma;
#ifdef EYE_OUTSIDE
  // The cluster is more than 5.5 sigma ahead of the eye on every ray it is
  // drawn for (dust_pass.cpp), so Phi(-s_c / sigma) < 2e-8: only the
  // terrain end of the segment matters. One tail instead of two.
  float q = upper_tail(abs(hi));
  return g.line_tau * (hi >= 0.0 ? 1.0 - q : q);
#else
  // The visible segment runs from the eye (s = 0) to the terrain.
  return g.line_tau * max(normal_interval(-g.s_centre * inv_sigma, hi), 0.0);
#endif
}

#ifdef COARSE
// Optical depth to the cell's nearest and farthest terrain: the upsampling
// pass interpolates between them by each pixel's own distance.
vec2 visible_optical_depth_range(RayGeometry g) {
  vec2 range = texelFetch(u_distance, ivec2(gl_FragCoord.xy), 0).rg;
  float near = visible_optical_depth_to(g, range.x);
  // Most cells see one distance (all sky, or one surface at this scale).
  return vec2(near, range.y > range.x ? visible_optical_depth_to(g, range.y) : near);
}
#elif defined(UNCLIPPED)
// The depth test has found the terrain beyond everything this ray needs
// (dust.vert, u_depth_plane): the whole line, no terrain to read.
float visible_optical_depth(RayGeometry g) { return g.line_tau; }
#else
float visible_optical_depth(RayGeometry g) {
  float s_end = texelFetch(u_distance, ivec2(gl_FragCoord.xy), 0).r;
  return visible_optical_depth_to(g, s_end);
}
#endif
