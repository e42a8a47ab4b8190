#version 330 core
// One instance per cluster: an octagon facing the eye that covers every view
// ray whose impact parameter is below b_max (DESIGN.md, Rendering, step 1).
layout(location = 0) in vec4 a_center_sigma;  // centroid (m, world), sigma (m)
layout(location = 1) in vec4 a_color_tau;     // albedo or dust colour, tau(0)

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_camera_up;
uniform vec3 u_camera_right;
uniform float u_epsilon;            // smallest optical depth drawn
uniform float u_fullscreen_distance;  // closer than this: cover the screen
uniform int u_lit;
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform float u_phase_g;  // Henyey-Greenstein asymmetry

flat out vec4 v_center_sigma;
flat out vec4 v_radiance_tau;

const float PI = 3.14159265358979;
// cos(pi/8): an octagon of apothem h has its corners at h / cos(pi/8).
const float OCTAGON_CORNER = 1.0 / 0.92387953251;

// Triangle-strip order of the octagon's corners 0..7 going round.
int strip_corner(int i) {
  int table[8] = int[8](0, 1, 7, 2, 6, 3, 5, 4);
  return table[i];
}

void main() {
  vec3 c = a_center_sigma.xyz;
  float sigma = a_center_sigma.w;
  float tau0 = a_color_tau.w;
  v_center_sigma = a_center_sigma;

  vec3 to_centre = c - u_eye;
  float L = length(to_centre);
  vec3 w = to_centre / max(L, 1e-20);

  // Radiance: albedo x (ambient + sun x 4 pi p_HG), 4 pi p = 1 when isotropic.
  vec3 radiance = a_color_tau.rgb;
  if (u_lit != 0) {
    float g = u_phase_g;
    float cos_theta = dot(w, u_sun_direction);
    float phase4pi = (1.0 - g * g) / pow(1.0 + g * g - 2.0 * g * cos_theta, 1.5);
    radiance = a_color_tau.rgb * (u_ambient + u_sun_color * phase4pi);
  }
  v_radiance_tau = vec4(radiance, tau0);

  float b_max = sigma * sqrt(2.0 * log(tau0 / u_epsilon));
  int corner = strip_corner(gl_VertexID);
  float angle = (float(corner) + 0.5) * (PI / 4.0);
  vec2 unit = vec2(cos(angle), sin(angle)) * OCTAGON_CORNER;

  if (L <= b_max * 1.0001 || L < u_fullscreen_distance) {
    // The eye is inside (or at) the cutoff sphere: every ray may see it.
    gl_Position = vec4(unit * 1.5, 0.0, 1.0);
    return;
  }
  // The tangent cone from the eye to the b_max sphere meets the plane through
  // the centroid facing the eye in a circle of radius b_max L / sqrt(L^2 - b_max^2).
  float h = b_max * L / sqrt(L * L - b_max * b_max);
  vec3 u = cross(w, u_camera_up);
  if (dot(u, u) < 1e-8) u = cross(w, u_camera_right);
  u = normalize(u);
  vec3 v = cross(u, w);
  vec3 p = c + h * (unit.x * u + unit.y * v);
  gl_Position = u_view_projection * vec4(p, 1.0);
}
