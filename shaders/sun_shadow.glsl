// The sun's shadows on a surface: the clouds' (render/cluster_lighting.h,
// SunShadow), the direct sun's transmittance exp(-tau), tau the dust's
// optical depth from the point towards the sun, sampled trilinearly from
// the lighting grid; and the terrain's (render/terrain_sun_shadow.h), the
// share of the sun's disc above the hills toward it. The sky's light is
// left as it is: a bright cloud of albedo ~0.9 hides about as much sky as
// its own scattered light replaces.
uniform int u_shadowed;
uniform mat4 u_shadow_from_world;
uniform sampler3D u_sun_depth;
uniform int u_terrain_shadowed;
uniform mat3 u_terrain_shadow_from_world;  // (x, y, 1) to the map's texture coordinates
uniform sampler2D u_terrain_horizon;       // RGB: the sun's horizon height h_s, the distance to its crest, the ground (m)
uniform vec3 u_terrain_sun;                // the sun's angular radius, elevation (rad), tan(elevation)

// render/terrain_sun_shadow.cpp, TerrainSunShadow::visibility at spread 0.
float terrain_sun(vec3 world) {
#if defined(TERRAIN_SURFACE) && !defined(TERRAIN_SHADOWED)
  // The terrain's program for frames without a map (terrain_pass.cpp): no
  // lookup at all (llvmpipe would fetch the texture behind a uniform
  // branch: about 10 ms of the demo's frame).
  return 1.0;
#endif
  if (u_terrain_shadowed == 0) return 1.0;
  vec2 t = (u_terrain_shadow_from_world * vec3(world.xy, 1.0)).xy;
  if (any(lessThan(t, vec2(0.0))) || any(greaterThan(t, vec2(1.0)))) return 1.0;  // off the map: nothing casts
  vec3 h = texture(u_terrain_horizon, t).rgb;
  float z = world.z;
#ifdef TERRAIN_SURFACE
  // The terrain's own surface is the map's ground where the mesh dips
  // below it (a crease between the map's cell centres): both sides of the
  // comparison then come from one sampling, and a sunlit slope keeps the
  // margin the march leaves it (a half cell's climb at the sun's slope
  // less the slope's own). Ground objects stand above it.
  z = max(z, h.z);
#endif
  // The crest's angle above the point's horizontal, and the share of the
  // sun's disc above it (TerrainSunShadow::disc_share, sun_disc_above).
  float alpha = atan(h.x + h.y * u_terrain_sun.z - z, max(h.y, 1e-3));
  float d = clamp((u_terrain_sun.y - alpha) / u_terrain_sun.x, -1.0, 1.0);
  return (acos(-d) + d * sqrt(1.0 - d * d)) * 0.31830988618;
}

float sun_transmittance(vec3 world) {
  float terrain = terrain_sun(world);
  if (u_shadowed == 0) return terrain;
  vec3 t = (u_shadow_from_world * vec4(world, 1.0)).xyz;
  return exp(-texture(u_sun_depth, t).r) * terrain;
}
