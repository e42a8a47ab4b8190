#pragma once
// Pinhole camera: position, orientation, vertical field of view, resolution,
// near and far planes. Looks down its forward axis; OpenGL conventions for
// the matrices (view space: x right, y up, -z forward).

#include <Eigen/Dense>

namespace brownout::render {

struct Camera {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        // eye, world frame, m
  Eigen::Vector3d forward = Eigen::Vector3d::UnitY();        // unit view direction
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();             // unit, orthogonal to forward
  double vertical_fov_rad = 0.87;                            // full vertical angle
  int width = 320;                                           // pixels
  int height = 180;                                          // pixels
  double near_m = 0.25;                                      // near clip distance, m
  double far_m = 10000.0;                                    // far clip distance, m

  Eigen::Vector3d right() const { return forward.cross(up).normalized(); }
  double aspect() const { return double(width) / double(height); }
  Eigen::Matrix4f view_matrix() const;
  Eigen::Matrix4f projection_matrix() const;
  Eigen::Matrix4f view_projection() const { return projection_matrix() * view_matrix(); }
  // Unit world direction of the ray through pixel centre (px, py), py = 0
  // the top row, matching the PNG.
  Eigen::Vector3d pixel_ray(double px, double py) const;
  // Whether a world point is in front of the eye and inside the frame.
  bool sees(const Eigen::Vector3d& point) const;
};

// Camera at `eye` looking at `target`, with world z as the up hint (or y
// when looking straight down or up).
Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);
// Camera at `eye` with the attitude of docs/model.md (Frames and units) (degrees in, radians kept).
Camera from_attitude(const Eigen::Vector3d& eye, double heading_rad, double pitch_rad,
                     double roll_rad);

}  // namespace brownout::render
