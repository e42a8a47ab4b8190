#pragma once
// The air velocity on a grid around the aircraft, interpolated at the dust
// clusters. Summing every wake segment at every cluster would cost about
// 20k x 2k evaluations a step; the grid costs its own points (a few
// thousand) and a trilinear lookup per cluster. The grid's error against
// the direct sum is measured in a test (tests/physics/dust_test.cpp).

#include <span>
#include <vector>

#include <Eigen/Dense>

#include "physics/free_wake.h"

namespace brownout::physics {

struct VelocityGridSpec {
  double half_width = 40.0;  // the grid spans +-half_width around its centre in x and y, m
  double spacing = 3.3;      // horizontal spacing, m
  // Heights above the ground of the levels, m: dense near the ground where
  // the wall jet is thin.
  std::vector<double> levels = {0.3, 0.8, 1.6, 2.8, 4.5, 7.0, 10.5, 15.0, 21.0, 29.0};
};

class VelocityGrid {
 public:
  // Samples `wake.velocity` (wake + images + wind + external) at the grid
  // centred horizontally on `centre`, over the wake's ground.
  void sample(const FreeWake& wake, const Eigen::Vector3d& centre, const VelocityGridSpec& spec);
  // Trilinear interpolation inside the grid; outside it (or before any
  // sample), the wake's far field is taken as the wind alone: `fallback`.
  Eigen::Vector3d at(const Eigen::Vector3d& p, const Eigen::Vector3d& fallback) const;
  bool contains(const Eigen::Vector3d& p) const;
  size_t point_count() const { return points_.size(); }

 private:
  VelocityGridSpec spec_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // corner (x, y) and ground z
  int nx_ = 0, ny_ = 0;
  std::vector<Eigen::Vector3d> points_, values_;
};

}  // namespace brownout::physics
