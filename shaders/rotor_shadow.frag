#version 330 core
// A rotor disc into the aircraft's shadow map (render/aircraft_shadow_map.h):
// the sunlight its blades pass, 1 - their cover over the shutter
// (rotor_blur.glsl: the same blades the camera draws), multiplied into R,
// and the disc's depth from the sun, the nearest kept in A. Where two discs
// overlap seen from the sun (the tandem's) a point beyond both takes the
// product of their light; one between them takes it too (a single depth
// a texel), which errs by the farther disc's cover, a few per cent.
#include "rotor_blur.glsl"
out vec4 o_rotor;
void main() {
  float cover = blade_coverage(), rim = disc_rim();  // before the discard: derivatives
  if (rim <= 0.0) discard;
  o_rotor = vec4(1.0 - cover * rim, 0.0, 0.0, gl_FragCoord.z);
}
