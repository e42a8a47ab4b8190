// The aircraft's shadow on the terrain and the dust
// (render/aircraft_shadow_map.h): 1 where the sun reaches the point past
// the airframes, 0 in their shadow, filtered over 2 x 2 texels of the map
// (2 cm each) at the edge; times the light the turning blades pass where a
// rotor disc lies between the point and the sun. The bias (1e-4 of the
// map's depth span of two radii: 2 mm for the UH-60M's 21 m) keeps a
// surface from shadowing itself; the terrain is never the map's occluder
// anyway.
uniform int u_aircraft_shadowed;
uniform mat4 u_aircraft_shadow_from_world;
uniform sampler2DShadow u_aircraft_shadow;
uniform sampler2D u_rotor_shadow;  // R: sunlight the blades pass, A: the nearest disc's depth
uniform float u_aircraft_shadow_texel;  // a texel's side, m

float aircraft_sun(vec3 world) {
  if (u_aircraft_shadowed == 0) return 1.0;
  vec4 t = u_aircraft_shadow_from_world * vec4(world, 1.0);
  // Off the map nothing of the aircraft lies sunward (the map holds a
  // sphere round it); its edge texels must not be stretched over the land.
  if (any(lessThan(t.xy, vec2(0.0))) || any(greaterThan(t.xy, vec2(1.0)))) return 1.0;
  float depth = min(t.z, 1.0) - 1e-4;
  vec4 rotor = texture(u_rotor_shadow, t.xy);
  return texture(u_aircraft_shadow, vec3(t.xy, depth)) * (depth > rotor.a ? rotor.r : 1.0);
}
