#pragma once
// Light reaching each dust cluster through the others (docs/model.md,
// Rendering, step 4: lighting): the sun's and the sky's transmittance, and
// multiple scattering by the octave approximation of Wrenninge, Kulla &
// Lundqvist ("Oz: the great and volumetric", SIGGRAPH 2013 talk).
//
// Single scattering alone (albedo x (ambient + sun x phase)) leaves a thick
// cloud lit everywhere as if it were thin: no self-shadowing, and from the
// sun's side darker than the ground, because mineral dust scatters forward
// (g ~ 0.7) and little comes back. Real dust has a single-scattering albedo
// near 0.9: light scattered many times inside a thick cloud comes out in
// every direction, so its sunlit side is bright like a cumulus and its
// underside dark. The octave series sums scattering orders i = 0..3 as
// single scattering with the optical depth scaled by a^i (light that has
// scattered penetrates further), the contribution by b^i and the phase
// function's asymmetry by c^i (each scattering blurs the direction):
//   L = albedo [ sky sum_i w_i b^i exp(-a^i tau_up)
//              + sun sum_i w_i b^i p(c^i g) <exp(-a^i tau_sun)> ],
// with a = b = c = 1/2 (b <= a keeps the energy bounded). The orders past
// the first only arise where the cloud is thick: w_0 = 1 and, for i >= 1,
// w_i = 1 - exp(-tau_env), tau_env the optical depth of the whole line
// through the cluster along the sun (thin dust, tau_env -> 0, stays single
// scattering). <.> averages over the cluster along the sun's axis (3-point
// Gauss-Hermite), so a thick cluster's sunlit half counts as well as its
// centre. The optical depths come from a voxel grid of the clusters'
// extinction (exact cell integrals of each Gaussian) marched towards the
// sun and the zenith; the exact transmittance the metrics and the unlit
// frames use does not depend on any of this.

#include <array>
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "physics/cluster.h"

namespace brownout::render {

// The octave series' constants (Wrenninge et al. 2013).
// Orders summed: up to 10, so that a^o tau stays small for the last even
// deep in the demo's cloud (tau ~ 10), where a series cut at 4 leaves the
// inside black; orders 3 and up share one phase function (c^3 g < 0.07 is
// all but isotropic) and one slot.
inline constexpr int kScatteringOrders = 10;
inline constexpr int kPhaseSlots = 4;
inline constexpr double kOctaveAttenuation = 0.5;    // a
inline constexpr double kOctaveContribution = 0.5;   // b
inline constexpr double kOctaveEccentricity = 0.5;   // c

struct ClusterLight {
  // Sun weights w_i b^i exp(-a^i tau_sun) per scattering order, orders 3
  // and up summed in the last slot.
  std::array<float, kPhaseSlots> sun{1, 0, 0, 0};
  // Sky weight: sum_i w_i b^i exp(-a^i tau_up).
  float sky = 1;
  // The ground's light reflected up into the cluster (docs/model.md,
  // Rendering, step 4: the ground's light): its weight, the sky's mirror
  // image over the lower hemisphere, sum_i w_i b^i exp(-a^i tau_down), and
  // the sun's transmittance to the ground under the cloud there,
  // exp(-tau_sun). Without a grid (single scattering) no ground light.
  float ground = 0;
  float ground_sun = 1;
  // The cloud's extinction coefficient where the cluster is seen, 1/m
  // (all clusters, from the grid): how deep the lumps of its detail are
  // (dust_detail.h), so how dark their far sides.
  float extinction = 0;
  // The optical depth of the rest of the cloud between the eye and a
  // sigma in front of the cluster's centre, from the grid: how much of it
  // hides the cluster. Its light's weight in the frame's colour is
  // exp(-eye_depth) (dust.frag), and so is how far its lumps can show
  // (dust_pass.cpp). 0 without a grid.
  float eye_depth = 0;
};

// The clouds' shadow: the optical depth towards the sun from any point, on
// the lighting grid, for shading surfaces (terrain, aircraft) by the
// direct sun's transmittance exp(-tau). Texels: the grid's cells across
// the sun (a zero texel of padding on each side, so that points beside the
// cloud see none of it) by the cell faces along it (so that a point below
// the cloud sees the whole column, and one above sees nothing), x fastest.
// Sampled trilinearly, on the GPU as a 3-D texture with clamped edges.
struct SunShadow {
  std::array<int, 3> size{};
  std::vector<float> depth;
  Eigen::Matrix4d texture_from_world = Eigen::Matrix4d::Identity();  // to [0, 1]^3
  bool empty() const { return depth.empty(); }
  // The optical depth towards the sun from `world` as the GPU samples it.
  double optical_depth(const Eigen::Vector3d& world) const;
};

struct LightingGrid {
  int cells = 32;          // cells along the cloud's longest side (convergence: tests/render); 0: single scattering, unshadowed
  double epsilon = 1e-3;   // clusters with tau(0) below this are left out of the grid
  // The ground's height at (x, y) (m), for the ground's light; none (or
  // NaN at a point): no ground under the dust there, no ground's light.
  std::function<double(double x, double y)> ground_height = {};
};

// The light at each cluster (same order as `clusters`) seen from `eye`;
// `sun` unit, towards the sun. `shadow`, when given, receives the clouds'
// shadow from the same grid (empty without clusters or grid).
std::vector<ClusterLight> light_clusters(std::span<const physics::Cluster> clusters,
                                         const Eigen::Vector3d& sun, const Eigen::Vector3d& eye,
                                         const LightingGrid& grid = {}, SunShadow* shadow = nullptr);

// Optical depth from each point to infinity along unit `direction` through all
// clusters, by the grid (what light_clusters uses) and exactly (the
// reference for its convergence test).
std::vector<double> grid_optical_depth(std::span<const physics::Cluster> clusters,
                                       std::span<const Eigen::Vector3d> from, const Eigen::Vector3d& direction,
                                       const LightingGrid& grid = {});
double exact_optical_depth(std::span<const physics::Cluster> clusters, const Eigen::Vector3d& from,
                           const Eigen::Vector3d& direction);

}  // namespace brownout::render
