#pragma once
// Uniforms that let a fragment shader rebuild its pixel's exact view ray:
// d = normalize(forward + ndc.x * ray_right + ndc.y * ray_up).

#include <cmath>

#include "render/camera.h"
#include "render/shader_program.h"

namespace brownout::render {

inline void set_camera_uniforms(const ShaderProgram& program, const Camera& camera) {
  const double t = std::tan(0.5 * camera.vertical_fov_rad);
  const Eigen::Vector3d right = camera.right();
  const Eigen::Vector3d up = right.cross(camera.forward);
  program.set("u_viewport", Eigen::Vector2f(float(camera.width), float(camera.height)));
  program.set("u_eye", Eigen::Vector3f(camera.position.cast<float>()));
  program.set("u_forward", Eigen::Vector3f(camera.forward.cast<float>()));
  program.set("u_ray_right", Eigen::Vector3f((right * (t * camera.aspect())).cast<float>()));
  program.set("u_ray_up", Eigen::Vector3f((up * t).cast<float>()));
  program.set("u_view_projection", camera.view_projection());

}

}  // namespace brownout::render
