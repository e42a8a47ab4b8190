// Writes a stand-in brownout cloud as a cluster CSV: a toroidal ring of
// Gaussian clusters around a hovering rotor, the shape a rotor's outwash
// lifts (a ring of dust rolling outwards, densest near the ground at one to
// two rotor radii). Used by the demo and the test scenes until the physics
// (wake + entrainment + transport) produces clusters itself.
//
// usage: make_demo_cloud OUT.csv [--count N] [--radius M] [--seed N]
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/splitmix64.h"

namespace {

// Deterministic uniform [0, 1) from an index (SplitMix64's output function).
double uniform(std::uint64_t i, std::uint64_t seed) {
  return brownout::unit_interval(brownout::splitmix64_mix(i * brownout::kSplitMix64Step + seed));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_demo_cloud OUT.csv [--count N] [--radius M] [--seed N]\n");
    return 2;
  }
  int count = 600;
  double rotor_radius = 8.18;  // UH-60M main rotor, 26.83 ft (docs/sources.md)
  std::uint64_t seed = 7;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count")) count = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--radius")) rotor_radius = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = std::stoull(argv[i + 1]);
    else {
      std::fprintf(stderr, "make_demo_cloud: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  FILE* out = std::fopen(argv[1], "w");
  if (!out) {
    std::fprintf(stderr, "make_demo_cloud: %s: cannot create (%s)\n", argv[1], std::strerror(errno));
    return 3;
  }
  std::fprintf(out, "x,y,z,sigma,count,diameter\n");
  const double pi = 3.14159265358979;
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * pi * uniform(4 * i, seed);
    // Ring from 0.8 R to 3 R, thinning outwards.
    const double u = uniform(4 * i + 1, seed);
    const double r = rotor_radius * (0.8 + 2.2 * std::sqrt(u));
    // Heights exponentially distributed (a soft top, no ceiling), the scale
    // growing outwards as the wall jet separates and rolls up.
    const double height_scale = rotor_radius * (0.25 + 0.35 * u);
    const double h = 0.5 - height_scale * std::log(1.0 - 0.95 * uniform(4 * i + 2, seed));
    // Higher clusters have diffused longer: larger and fainter.
    const double sigma = (1.5 + 2.0 * uniform(4 * i + 3, seed)) * (1.0 + h / rotor_radius);
    // 10 um silt; central optical depths of ~0.1 to 1 per cluster.
    const double diameter = 10e-6;
    const double a = 0.5 * diameter;
    const double tau0 = (0.15 + 0.85 * (1.0 - u)) / (1.0 + h / rotor_radius);
    const double n = tau0 * 2.0 * sigma * sigma / (2.0 * a * a);  // tau0 = Q a^2 N / (2 sigma^2)
    std::fprintf(out, "%.3f,%.3f,%.3f,%.3f,%.6g,%.3g\n", r * std::cos(angle), r * std::sin(angle),
                 h, sigma, n, diameter);
  }
  // stdio keeps the first write error: checked once, with the flush and
  // the close, and a partial file is not left under the name.
  const bool failed = std::ferror(out) != 0;
  const int err = errno;
  if (std::fclose(out) != 0 || failed) {
    std::fprintf(stderr, "make_demo_cloud: %s: cannot write (%s)\n", argv[1], std::strerror(failed ? err : errno));
    std::remove(argv[1]);
    return 3;
  }
  return 0;
}
