#include "render/dust_detail.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/splitmix64.h"

namespace brownout::render {
namespace {

constexpr int kOctaves = 3;                        // lattices of 16, 8 and 4 texels
constexpr std::uint64_t kTileSeed = 0x6272776E74696C65ull;  // any fixed number: one tile for every run
constexpr double kContrast = 3.0;  // the contrast curve's steepness (bake_detail_tile)
// Where the field lies in the tile (one placement, any will do: the mean
// is the tile's whatever it is), and the unit directions each sample's
// lumps churn along.
constexpr double kPlacement[2][3] = {{0.3183, 0.6180, 0.1415}, {0.7071, 0.2718, 0.5772}};
constexpr double kChurn[2][3] = {{0.48, 0.60, 0.64}, {-0.64, 0.48, -0.60}};

// Quintic fade (Perlin 2002): value noise with a continuous second
// derivative, so the gradient the shading reads has no creases.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double fade_slope(double t) { return 30.0 * t * t * (t * (t - 2.0) + 1.0); }

// The value in [-1, 1) at lattice point (i, j, k) of octave o.
double lattice_value(int o, int i, int j, int k) {
  std::uint64_t z = splitmix64_mix(kTileSeed + std::uint64_t(o) * kSplitMix64Step);
  z = splitmix64_mix(z ^ std::uint64_t(i));
  z = splitmix64_mix(z ^ std::uint64_t(j));
  z = splitmix64_mix(z ^ std::uint64_t(k));
  return 2.0 * unit_interval(z) - 1.0;
}

double wrap01(double x) { return x - std::floor(x); }

}  // namespace

DetailTile bake_detail_tile() {
  const int n = kDetailTexels;
  const size_t texels = size_t(n) * size_t(n) * size_t(n);
  std::vector<double> sum(4 * texels, 0.0);
  double weight = 1.0;
  for (int o = 0; o < kOctaves; ++o) {
    const int cell = kDetailLatticeTexels >> o, period = n / cell;
    // The gradient in units of the coarsest cell: a finer octave's own
    // cell is 2^-o of it.
    const double to_coarse = double(kDetailLatticeTexels) / double(cell);
    std::vector<double> lattice(size_t(period) * size_t(period) * size_t(period));
    for (int k = 0; k < period; ++k)
      for (int j = 0; j < period; ++j)
        for (int i = 0; i < period; ++i)
          lattice[(size_t(k) * size_t(period) + size_t(j)) * size_t(period) + size_t(i)] = lattice_value(o, i, j, k);
    auto at = [&](int i, int j, int k) {
      return lattice[(size_t(k % period) * size_t(period) + size_t(j % period)) * size_t(period) + size_t(i % period)];
    };
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const int c[3] = {x / cell, y / cell, z / cell};
          const double t[3] = {double(x % cell) / cell, double(y % cell) / cell, double(z % cell) / cell};
          const double f[3] = {fade(t[0]), fade(t[1]), fade(t[2])};
          const double df[3] = {fade_slope(t[0]), fade_slope(t[1]), fade_slope(t[2])};
          double value = 0.0, grad[3] = {0.0, 0.0, 0.0};
          for (int corner = 0; corner < 8; ++corner) {
            const int b[3] = {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
            const double v = at(c[0] + b[0], c[1] + b[1], c[2] + b[2]);
            double w[3], dw[3];
            for (int a = 0; a < 3; ++a) {
              w[a] = b[a] ? f[a] : 1.0 - f[a];
              dw[a] = b[a] ? df[a] : -df[a];
            }
            value += v * w[0] * w[1] * w[2];
            grad[0] += v * dw[0] * w[1] * w[2];
            grad[1] += v * w[0] * dw[1] * w[2];
            grad[2] += v * w[0] * w[1] * dw[2];
          }
          double* out = &sum[4 * ((size_t(z) * size_t(n) + size_t(y)) * size_t(n) + size_t(x))];
          out[0] += weight * value;
          for (int a = 0; a < 3; ++a) out[1 + a] += weight * grad[a] * to_coarse;
        }
    weight *= kDetailOctaveGain;
  }
  // The sum of octaves is near Gaussian, its rms a quarter of its peak:
  // lumps would fade into each other. A contrast curve, tanh(k v) / tanh(k)
  // (its gradient by the chain rule), pushes it toward +-1: lumps with
  // edges, as a puff's boundary is sharp (the turbulent/non-turbulent
  // interface, Corrsin & Kistler 1955). Any curve will do for the mean:
  // the tile is centred afterwards.
  double raw_peak = 0.0;
  for (size_t i = 0; i < texels; ++i) raw_peak = std::max(raw_peak, std::abs(sum[4 * i]));
  for (size_t i = 0; i < texels; ++i) {
    double* t = &sum[4 * i];
    const double v = t[0] / raw_peak, th = std::tanh(kContrast * v);
    const double slope = kContrast * (1.0 - th * th) / (std::tanh(kContrast) * raw_peak);
    t[0] = th / std::tanh(kContrast);
    for (int a = 1; a < 4; ++a) t[a] *= slope;
  }
  // Zero mean exactly, then |n| <= 1 (so 1 + a n >= 0 for a <= 1).
  double mean = 0.0;
  for (size_t i = 0; i < texels; ++i) mean += sum[4 * i];
  mean /= double(texels);
  double peak = 0.0;
  for (size_t i = 0; i < texels; ++i) peak = std::max(peak, std::abs(sum[4 * i] - mean));
  DetailTile tile;
  tile.size = n;
  std::vector<float> level(4 * texels);
  for (size_t i = 0; i < texels; ++i) {
    level[4 * i] = float((sum[4 * i] - mean) / peak);
    for (int a = 1; a < 4; ++a) level[4 * i + size_t(a)] = float(sum[4 * i + size_t(a)] / peak);
  }
  // Float rounding leaves a mean of ~1e-9: remove it in float too.
  double left = 0.0;
  for (size_t i = 0; i < texels; ++i) left += level[4 * i];
  left /= double(texels);
  for (size_t i = 0; i < texels; ++i) level[4 * i] = float(double(level[4 * i]) - left);
  tile.levels.push_back(std::move(level));
  // Mip levels: 2 x 2 x 2 box averages (what trilinear filtering between
  // levels expects), each averaging to the level above's mean.
  for (int side = n / 2; side >= 1; side /= 2) {
    const std::vector<float>& above = tile.levels.back();
    const int up = side * 2;
    std::vector<float> next(4 * size_t(side) * size_t(side) * size_t(side));
    for (int z = 0; z < side; ++z)
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
          for (int ch = 0; ch < 4; ++ch) {
            double s = 0.0;
            for (int corner = 0; corner < 8; ++corner) {
              const int X = 2 * x + (corner & 1), Y = 2 * y + ((corner >> 1) & 1), Z = 2 * z + ((corner >> 2) & 1);
              s += above[4 * ((size_t(Z) * size_t(up) + size_t(Y)) * size_t(up) + size_t(X)) + size_t(ch)];
            }
            next[4 * ((size_t(z) * size_t(side) + size_t(y)) * size_t(side) + size_t(x)) + size_t(ch)] = float(s / 8.0);
          }
    tile.levels.push_back(std::move(next));
  }
  return tile;
}

DetailInstance detail_instance(const physics::Cluster& c) {
  DetailInstance d;
  const double a = std::clamp(double(c.detail_amplitude), 0.0, 1.0);
  const double lump = double(c.detail_scale);  // the coarsest lattice cell, m
  if (!(a > 0.0) || !(lump > 0.0)) return d;
  // The tile spans kDetailTexels / kDetailLatticeTexels lumps.
  const double per_metre = double(kDetailLatticeTexels) / (double(kDetailTexels) * lump);
  // The field is carried with the dust: a cluster reads it at its own
  // point x - position + origin. Clusters released together and carried
  // together read the same lumps where they overlap, so the lumps survive
  // the sum over the hundreds of clusters a ray meets in a cloud (with
  // noise drawn per cluster they average away as 1 / sqrt(N)). Each
  // sample's lumps also churn: they drift through the dust at their eddy
  // speed (epsilon l)^(1/3), in one direction per sample for all clusters,
  // so clusters of one age keep matching.
  const double scale[2] = {1.0, kDetailSecondScale};
  for (int s = 0; s < 2; ++s) {
    const double l = lump / scale[s];
    const double k = per_metre * scale[s];  // tile units per metre
    const double drift = std::cbrt(kDetailDissipation * l) * c.age;  // m
    Eigen::Vector4f& v = s == 0 ? d.first : d.second;
    // The second sample reads its axes turned (dust_detail.glsl: y, z, x).
    const int axis[2][3] = {{0, 1, 2}, {1, 2, 0}};
    for (int i = 0; i < 3; ++i) {
      const int j = axis[s][i];
      v[i] = float(wrap01((c.origin[j] + kChurn[s][j] * drift) * k + kPlacement[s][i]));
    }
  }
  d.first[3] = float(a);
  d.second[3] = float(per_metre);
  return d;
}

namespace {

// The noise's octaves, coarsest first: (lattice cell over the largest
// lump's, variance). The first sample's three on lattices of 16, 8 and 4
// texels, the second's at kDetailSecondScale the frequency and
// kDetailSecondWeight the amplitude (dust_detail.glsl adds them).
struct Octave {
  double scale, variance;
};
std::array<Octave, 6> detail_octaves() {
  std::array<Octave, 6> o{};
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 3; ++i) {
      const double amplitude = (s == 0 ? 1.0 : kDetailSecondWeight) * std::pow(kDetailOctaveGain, i);
      o[size_t(3 * s + i)] = {std::ldexp(1.0, -i) / (s == 0 ? 1.0 : kDetailSecondScale), amplitude * amplitude};
    }
  std::sort(o.begin(), o.end(), [](const Octave& a, const Octave& b) { return a.scale > b.scale; });
  return o;
}

}  // namespace

double detail_lost_share(double cells_per_lump) {
  double lost = 0, total = 0;
  for (const Octave& o : detail_octaves()) {
    total += o.variance;
    if (cells_per_lump * o.scale < kDetailCellsPerLattice * (1.0 - 1e-9)) lost += o.variance;
  }
  return std::sqrt(lost / total);
}

double detail_cells_per_lump(double visible, double tolerance) {
  if (!(visible > tolerance)) return 0.0;
  // The fewest octaves held, coarsest first, that bring the loss within
  // the tolerance: cells enough for the finest of them.
  const std::array<Octave, 6> octaves = detail_octaves();
  for (const Octave& o : octaves) {
    const double cells = kDetailCellsPerLattice / o.scale;
    if (visible * detail_lost_share(cells) <= tolerance) return cells;
  }
  return kDetailCellsPerLattice / octaves.back().scale;
}

}  // namespace brownout::render
