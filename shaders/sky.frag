#version 330 core
// Sky: a gradient from horizon to zenith and a sun disc with a soft halo;
// in unlit mode a flat background colour. Also writes the distance along the
// view ray (infinite here) for the dust pass.
uniform vec2 u_viewport;
uniform vec3 u_forward;    // camera forward, world
uniform vec3 u_ray_right;  // right * tan(fov/2) * aspect
uniform vec3 u_ray_up;     // up * tan(fov/2)
uniform int u_lit;
uniform vec3 u_background;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_ground_haze;
uniform vec3 u_sun_direction;  // unit, towards the sun
uniform vec3 u_sun_color;
uniform float u_sun_cos_radius;  // cosine of the sun's angular radius; 2 = no disc

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_distance;

void main() {
  o_distance = 1.0e30;
  if (u_lit == 0) {
    o_color = vec4(u_background, 1.0);
    return;
  }
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 d = normalize(u_forward + ndc.x * u_ray_right + ndc.y * u_ray_up);
  float elevation = d.z;
  vec3 sky = elevation >= 0.0 ? mix(u_horizon, u_zenith, sqrt(elevation))
                              : mix(u_horizon, u_ground_haze, sqrt(min(-elevation * 8.0, 1.0)));
  float c = dot(d, u_sun_direction);
  // Halo: forward scattering by the haze around the sun.
  sky += u_sun_color * 0.25 * pow(max(c, 0.0), 64.0);
  if (c >= u_sun_cos_radius) sky = u_sun_color * 8.0;
  o_color = vec4(sky, 1.0);
}
