// Shared by the dust fragment shaders: the closed-form optical depth of one
// Gaussian cluster along the pixel's view ray, clipped to [eye, terrain].
// Mirrors physics/obscuration.cpp.

uniform sampler2D u_distance;  // ray parameter of the terrain (1e30: sky)
uniform vec2 u_viewport;
uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_ray_right;  // right * tan(fov/2) * aspect
uniform vec3 u_ray_up;     // up * tan(fov/2)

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

vec3 pixel_ray() {
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  return normalize(u_forward + ndc.x * u_ray_right + ndc.y * u_ray_up);
}

// tau(b) over an infinite line, b from the cross product (no cancellation
// when b << |c - eye|).
float line_optical_depth(vec4 center_sigma, float tau0, vec3 d, out float s_centre) {
  vec3 to_centre = center_sigma.xyz - u_eye;
  s_centre = dot(to_centre, d);
  vec3 across = cross(to_centre, d);
  float sigma = center_sigma.w;
  return tau0 * exp(-dot(across, across) / (2.0 * sigma * sigma));
}

float visible_optical_depth(vec4 center_sigma, float tau0) {
  vec3 d = pixel_ray();
  float s_centre;
  float tau_line = line_optical_depth(center_sigma, tau0, d, s_centre);
  float s_end = texelFetch(u_distance, ivec2(gl_FragCoord.xy), 0).r;
  float sigma = center_sigma.w;
  // The visible segment runs from the eye (s = 0) to the terrain.
  return tau_line * max(normal_interval(-s_centre / sigma, (s_end - s_centre) / sigma), 0.0);
}
