#include "render/camera.h"

#include <cmath>

#include "physics/attitude.h"

namespace brownout::render {

Eigen::Matrix4f Camera::view_matrix() const {
  const Eigen::Vector3d r = right();
  const Eigen::Vector3d u = r.cross(forward);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = r.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -forward.transpose();
  v(0, 3) = -r.dot(position);
  v(1, 3) = -u.dot(position);
  v(2, 3) = forward.dot(position);
  return v.cast<float>();
}

Eigen::Matrix4f Camera::projection_matrix() const {
  const double f = 1.0 / std::tan(0.5 * vertical_fov_rad);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect();
  p(1, 1) = f;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

Eigen::Vector3d Camera::pixel_ray(double px, double py) const {
  const double t = std::tan(0.5 * vertical_fov_rad);
  const double ndc_x = 2.0 * (px + 0.5) / width - 1.0;
  const double ndc_y = 1.0 - 2.0 * (py + 0.5) / height;
  const Eigen::Vector3d r = right();
  const Eigen::Vector3d u = r.cross(forward);
  return (forward + r * (ndc_x * t * aspect()) + u * (ndc_y * t)).normalized();
}

bool Camera::sees(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d d = point - position;
  const double depth = d.dot(forward);
  if (depth <= 0) return false;
  const Eigen::Vector3d r = right();
  const Eigen::Vector3d u = r.cross(forward);
  const double t = std::tan(0.5 * vertical_fov_rad);
  return std::abs(d.dot(r)) <= depth * t * aspect() && std::abs(d.dot(u)) <= depth * t;
}

Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Camera c;
  c.position = eye;
  c.forward = (target - eye).normalized();
  Eigen::Vector3d hint = Eigen::Vector3d::UnitZ();
  if (std::abs(c.forward.dot(hint)) > 0.999) hint = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d r = c.forward.cross(hint).normalized();
  c.up = r.cross(c.forward);
  return c;
}

Camera from_attitude(const Eigen::Vector3d& eye, double heading_rad, double pitch_rad,
                     double roll_rad) {
  const physics::BodyAxes a = physics::body_axes(heading_rad, pitch_rad, roll_rad);
  Camera c;
  c.position = eye;
  c.forward = a.forward;
  c.up = a.up;
  return c;
}

}  // namespace brownout::render
