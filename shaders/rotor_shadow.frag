#version 330 core
// A rotor disc into the aircraft's shadow map (render/aircraft_shadow_map.h):
// the sunlight its blades pass, 1 - their cover over the shutter
// (rotor_blur.glsl: the same blades the camera draws), and the disc's depth
// from the sun, both kept by MIN blending. Where two discs overlap seen
// from the sun (the tandem's), the greater cover is kept: short of their
// product's by a1 a2, under 1% at the discs' solidity.
#include "rotor_blur.glsl"
out vec4 o_rotor;
void main() {
  o_rotor = vec4(1.0 - blade_coverage(), gl_FragCoord.z, 0.0, 0.0);
}
