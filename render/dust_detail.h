#pragma once
// Sub-cluster detail (docs/model.md, Rendering: detail): lit frames draw
// each cluster's density as its Gaussian times 1 + a n, where n is a
// zero-mean noise field carried with the dust: a cluster reads it at
// x - position + origin, its own frame placed where it was released, so
// the lumps move with it and clusters carried together share them. The
// lumps' size and a are its ground cover's; finer lumps churn with its age.
// The noise comes from one periodic tile (bake_detail_tile), sampled twice
// at two scales.
//
// Why it keeps the mean: the tile averages to zero exactly, so over the
// field's placement in the tile (uniform), the expected n at every point
// of every cluster is 0: the expected optical depth of every ray is the
// Gaussians'. Mip levels are box averages of the tile, so they average to
// zero too. One placement is drawn; the frame's mean transmittance is
// measured against the smooth one's (tests/render/dust_detail_test.cpp).

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "physics/cluster.h"

namespace brownout::render {

// The tile: kDetailTexels^3 texels, periodic, three octaves of value noise
// on lattices of 16, 8 and 4 texels. The coarsest lattice cell is the
// largest lump, the cover's detail_scale (m).
inline constexpr int kDetailTexels = 64;
inline constexpr int kDetailLatticeTexels = 16;  // the coarsest octave's cell
// The second sample's frequency over the first's: not a power of two, so
// the two samples' lattices never line up (2.63 ~ 2^1.4).
inline constexpr double kDetailSecondScale = 2.63;
// Its amplitude: kDetailOctaveGain per octave over log2(2.63) octaves,
// 2.63^(-1/3).
inline constexpr double kDetailSecondWeight = 0.7244606;
// Each octave's amplitude over the next coarser one's: Kolmogorov-Obukhov-
// Corrsin, a passive scalar's fluctuation at scale l goes as l^(1/3) in the
// inertial range (Corrsin 1951), so 2^(-1/3) an octave.
inline constexpr double kDetailOctaveGain = 0.7937005259840998;
// The dissipation rate that sets how fast the lumps churn: eddies of size l
// turn over at speed (epsilon l)^(1/3) (Kolmogorov 1941). By epsilon ~
// u'^3 / L (Taylor 1935): the wall jet, u' ~ 0.2 x 15 m/s over L ~ 1 m,
// ~30 m^2/s^3; a cloud drifting off, u' ~ 0.5 m/s over 5 m, ~0.03. 1 (1 m/s
// over 1 m) sits between: dust a few seconds out of the jet.
inline constexpr double kDetailDissipation = 1.0;

struct DetailTile {
  int size = 0;  // texels a side of level 0
  // Mip levels 0 (size^3) to log2(size) (1 texel), each RGBA per texel:
  // n, then its gradient per lump (the coarsest lattice cell). Level 0
  // averages to zero; |n| <= 1.
  std::vector<std::vector<float>> levels;
};

// The tile: fixed arithmetic (SplitMix64), the same on every machine.
DetailTile bake_detail_tile();

// A cluster's per-instance constants (dust.vert's a_detail0, a_detail1):
// the two samples' offsets in the tile (texture coordinates, [0, 1)) of
// its origin, drifted by its age, with the amplitude; and the tile
// coordinates per metre of the first sample. Amplitude 0: no detail.
struct DetailInstance {
  Eigen::Vector4f first = Eigen::Vector4f::Zero();   // offset xyz, amplitude a
  Eigen::Vector4f second = Eigen::Vector4f::Zero();  // offset xyz, first sample's tile units per metre
};
DetailInstance detail_instance(const physics::Cluster& c);

// The fast pass's cells across a cluster's largest lump (its coarsest
// lattice cell) so that its lumps lose at most `tolerance` of the
// `visible` 8-bit levels they could move a pixel by (dust_pass.cpp). An
// octave's lumps are held when kDetailCellsPerLattice cells span its
// lattice cell, and lost otherwise; the share of the noise's rms in the
// octaves lost is what it loses (the six octaves of the two samples, each
// kDetailOctaveGain of the next coarser). 0 when none need holding
// (visible <= tolerance): the cluster's own size sets its cells, and the
// texture's mip levels filter its lumps.
inline constexpr double kDetailCellsPerLattice = 4.0;
double detail_cells_per_lump(double visible, double tolerance);

// The share of the noise's rms in octaves finer than `cells_per_lump`
// cells across the largest lump hold (the model above): 1 at 0.
double detail_lost_share(double cells_per_lump);

}  // namespace brownout::render
