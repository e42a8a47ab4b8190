#version 330 core
// The aircraft's outline: body frame (x forward, y right, z down) to world.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform vec3 u_hub_body;  // a rotor disc's hub, body frame (rotor_blur.glsl)
out vec3 v_world;
out vec3 v_from_hub;      // from the hub, world axes: small numbers wherever the aircraft is
out vec3 v_normal;
out vec3 v_color;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_from_hub = mat3(u_model) * (a_position - u_hub_body);
  v_normal = mat3(u_model) * a_normal;
  v_color = a_color;  // a rotation: no inverse transpose needed
  gl_Position = u_view_projection * world;
}
