// The clouds' shadow on a surface (render/cluster_lighting.h, SunShadow):
// the direct sun's transmittance exp(-tau), tau the dust's optical depth
// from the point towards the sun, sampled trilinearly from the lighting
// grid. The sky's light is left as it is: a bright cloud of albedo ~0.9
// hides about as much sky as its own scattered light replaces.
uniform int u_shadowed;
uniform mat4 u_shadow_from_world;
uniform sampler3D u_sun_depth;

float sun_transmittance(vec3 world) {
  if (u_shadowed == 0) return 1.0;
  vec3 t = (u_shadow_from_world * vec4(world, 1.0)).xyz;
  return exp(-texture(u_sun_depth, t).r);
}
