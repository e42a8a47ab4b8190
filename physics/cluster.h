#pragma once
// A Gaussian particle cluster as the renderer and the metrics see it.

#include <cstdint>

#include <Eigen/Dense>

namespace brownout::physics {

// The detail look of the default cover, fine_dust (physics/ground_cover.cpp
// says why): what clusters carry when no cover gives them theirs.
inline constexpr double kDefaultDetailAmplitude = 0.8;
inline constexpr double kDefaultDetailScale = 1.5;  // m

// One cluster of similar particles (docs/model.md, Transport). The particle
// number density is Gaussian about the centroid with spread sigma.
struct Cluster {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centroid, world frame, m
  double sigma = 1.0;                                  // Gaussian spread, m
  double count = 0.0;                                  // particles in the cluster, 1
  double diameter = 10e-6;                             // particle diameter D, m
  Eigen::Vector3f color = Eigen::Vector3f(0.8f, 0.7f, 0.55f);  // albedo, linear 0..1
  std::uint64_t id = 0;  // the cluster's name for life (DustCluster::id)
  // For the renderer's sub-cluster detail (docs/model.md, Rendering:
  // detail), which lit frames draw and nothing else reads.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // where it was released (DustCluster::origin), m
  double age = 0.0;               // s since lift-off: the finer lumps churn with it
  float detail_amplitude = float(kDefaultDetailAmplitude);  // its cover's (GroundCover): 0 draws the smooth Gaussian
  float detail_scale = float(kDefaultDetailScale);      // its cover's: the largest lumps' size, m
};

}  // namespace brownout::physics
