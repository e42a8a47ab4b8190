#version 330 core
// Terrain: Lambertian albedo under sun and ambient light, fading into the
// horizon colour with distance (aerial perspective). Unlit mode: albedo.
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
layout(location = 1) out float o_distance;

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
  vec3 lit = v_color * (u_ambient + u_sun_color * max(dot(n, u_sun_direction), 0.0));
  float haze = exp(-u_haze_extinction * distance_m);
  o_color = vec4(mix(u_horizon, lit, haze), 1.0);
}
