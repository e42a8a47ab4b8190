// Generates the default landing-zone terrain: 2 km x 2 km around the
// origin, a flat landing pad of 60 m radius at the centre, low dunes
// elsewhere. Deterministic (own hash noise, no <random> distributions, whose
// output differs between standard libraries). Writes binary PLY with linear
// vertex albedo, z up, x east, y north, metres.
//
// With --materials, the same ground as OBJ (OUT.obj and its OUT.mtl) in
// three named materials, a mixed landing zone: `pad`, a desert-pavement pad
// of 35 m radius at the origin; `sand`, a strip of desert sand 20 m wide
// from x = -70 to -50 m (a dry wash west of the pad); `field`, fine dust
// everywhere else. Material boundaries follow triangle edges, so the flat
// ground within 60 m of the origin is meshed at 2 m.
//
// usage: make_terrain OUT.ply [--seed N] [--size M] [--spacing M]
//        make_terrain OUT.obj --materials [--seed N] [--size M] [--spacing M]
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

// Integer hash (a variant of Wang's) to [0, 1): lattice values for noise.
double lattice(int ix, int iy, std::uint32_t seed) {
  std::uint32_t h = std::uint32_t(ix) * 0x8da6b343u ^ std::uint32_t(iy) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h = (h ^ (h >> 16)) * 0x7feb352du;
  h = (h ^ (h >> 15)) * 0x846ca68bu;
  h ^= h >> 16;
  return double(h) / 4294967296.0;
}

// Smooth value noise in [-1, 1] with cell size `cell` metres.
double value_noise(double x, double y, double cell, std::uint32_t seed) {
  const double fx = x / cell, fy = y / cell;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  const double tx = fx - ix, ty = fy - iy;
  auto fade = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const double c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  const double u = fade(tx), v = fade(ty);
  return 2.0 * ((a * (1 - u) + b * u) * (1 - v) + (c * (1 - u) + d * u) * v) - 1.0;
}

// Transverse dunes: crests across a wind from the west-south-west, a gentle
// windward slope and a steeper lee (an asymmetric profile), meandering crest
// lines, heights of a few metres. Typical of the low dune fields around
// desert landing zones.
double dune_height(double x, double y, std::uint32_t seed) {
  const double wind = 0.35;  // rad: wind direction off east
  const double along = x * std::cos(wind) + y * std::sin(wind);
  const double across = -x * std::sin(wind) + y * std::cos(wind);
  const double wavelength = 160.0;
  const double meander = 40.0 * value_noise(across, along, 300.0, seed);
  double phase = (along + meander) / wavelength;
  phase -= std::floor(phase);
  // Asymmetric profile: a long windward rise over 78% of the wavelength and
  // a short lee face (about 3:1 in slope, as in transverse dunes).
  const double profile = phase < 0.78 ? phase / 0.78 : (1.0 - phase) / 0.22;
  const double shaped = profile * profile * (3.0 - 2.0 * profile);
  const double amplitude = 6.0 + 3.0 * value_noise(x, y, 500.0, seed + 1);
  const double ripples = 0.8 * value_noise(x, y, 45.0, seed + 2) + 0.3 * value_noise(x, y, 15.0, seed + 3);
  return amplitude * shaped + ripples;
}

// The mixed landing zone's layout (see the top): which material a triangle
// with this centroid is.
enum Material { kPad, kField, kSand };
const char* const kMaterialNames[] = {"pad", "field", "sand"};
// Linear albedos of the covers each stands for (physics/ground_cover.cpp's
// presets desert_pavement, fine_dust, desert_sand).
const double kMaterialColors[3][3] = {{0.35, 0.28, 0.22}, {0.55, 0.45, 0.33}, {0.58, 0.46, 0.28}};
constexpr double kPadRadius = 35.0, kSandWest = -70.0, kSandEast = -50.0, kFineHalfWidth = 60.0, kFineSpacing = 2.0;

// A triangle's material from its vertices (after snap_to_pad_edge): the
// pad if none lies outside the pad's circle, else sand or field by its
// centroid (the strip's edges are grid lines).
Material material_of(const double (&x)[3], const double (&y)[3]) {
  bool outside = false;
  for (int k = 0; k < 3; ++k) outside |= std::hypot(x[k], y[k]) > kPadRadius + 1e-6;
  if (!outside) return kPad;
  const double cx = (x[0] + x[1] + x[2]) / 3;
  return cx > kSandWest && cx < kSandEast ? kSand : kField;
}

// Vertices within 1.5 m of the pad's circle are moved onto it, so the pad's
// edge runs along triangle edges instead of a staircase of grid squares: a
// square's diagonal is 2.83 m, so no triangle then has one vertex inside
// the band and another beyond it on the far side. (Where two neighbours on
// one ray meet on the circle a triangle loses its area; it draws nothing
// and stops no ray.)
void snap_to_pad_edge(double* x, double* y) {
  const double r = std::hypot(*x, *y);
  if (r > 0 && std::abs(r - kPadRadius) < 0.75 * kFineSpacing) {
    *x *= kPadRadius / r;
    *y *= kPadRadius / r;
  }
}

// Grid lines along one axis: every `spacing` m from -half to half, and with
// `fine` every 2 m within 60 m of the origin.
std::vector<double> grid_lines(double half, double spacing, bool fine) {
  std::vector<double> lines;
  const int n = int(std::lround(2 * half / spacing));
  for (int i = 0; i <= n; ++i) {
    const double v = -half + i * spacing;
    if (!fine || std::abs(v) > kFineHalfWidth + 1e-9) lines.push_back(v);
  }
  if (fine)
    for (double v = -kFineHalfWidth; v <= kFineHalfWidth + 1e-9; v += kFineSpacing) lines.push_back(v);
  std::sort(lines.begin(), lines.end());
  return lines;
}

// Writes the checked stdio stream's end: 0, or 3 with the reason printed
// and the partial file removed.
int close_checked(FILE* out, const char* path) {
  const bool failed = std::ferror(out) != 0;
  const int err = errno;
  if (std::fclose(out) != 0 || failed) {
    std::fprintf(stderr, "make_terrain: %s: cannot write (%s)\n", path, std::strerror(failed ? err : errno));
    std::remove(path);
    return 3;
  }
  return 0;
}

// The mixed landing zone as OBJ + MTL (see the top).
int write_materials(const std::string& obj_path, std::uint32_t seed, double size, double spacing) {
  const double half = 0.5 * size;
  const double pad_radius = 60.0, blend = 80.0;  // the flat ground, then a blend into the dunes
  const std::vector<double> lines = grid_lines(half, spacing, true);
  const int n = int(lines.size());
  std::string mtl_path = obj_path.substr(0, obj_path.size() - 4) + ".mtl";
  const std::string mtl_name = mtl_path.substr(mtl_path.find_last_of('/') + 1);
  FILE* mtl = std::fopen(mtl_path.c_str(), "w");
  if (!mtl) {
    std::fprintf(stderr, "make_terrain: %s: cannot create (%s)\n", mtl_path.c_str(), std::strerror(errno));
    return 3;
  }
  std::fprintf(mtl, "# brownout mixed landing zone: linear albedo of each cover\n");
  for (int m = 0; m < 3; ++m)
    std::fprintf(mtl, "newmtl %s\nKd %.3f %.3f %.3f\n", kMaterialNames[m], kMaterialColors[m][0],
                 kMaterialColors[m][1], kMaterialColors[m][2]);
  if (const int rc = close_checked(mtl, mtl_path.c_str())) return rc;
  FILE* out = std::fopen(obj_path.c_str(), "w");
  if (!out) {
    std::fprintf(stderr, "make_terrain: %s: cannot create (%s)\n", obj_path.c_str(), std::strerror(errno));
    return 3;
  }
  std::fprintf(out, "# brownout mixed landing zone, seed %u: pad, field, sand (make_terrain --materials)\nmtllib %s\n",
               seed, mtl_name.c_str());
  std::vector<double> vx(size_t(n) * n), vy(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double x = lines[i], y = lines[j];
      snap_to_pad_edge(&x, &y);
      vx[size_t(j) * n + i] = x;
      vy[size_t(j) * n + i] = y;
      const double w = std::clamp((std::hypot(x, y) - pad_radius) / blend, 0.0, 1.0);
      const double z = w * w * (3.0 - 2.0 * w) * dune_height(x, y, seed);
      std::fprintf(out, "v %.3f %.3f %.3f\n", x, y, z);
    }
  // Faces by material, counter-clockwise from above; OBJ indices are 1-based.
  long faces = 0;
  for (int m = 0; m < 3; ++m) {
    std::fprintf(out, "usemtl %s\n", kMaterialNames[m]);
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const long a = long(j) * n + i + 1, b = a + 1, c = a + n, d = c + 1;
        const long triangles[2][3] = {{a, b, d}, {a, d, c}};
        for (const auto& t : triangles) {
          const double x[3] = {vx[t[0] - 1], vx[t[1] - 1], vx[t[2] - 1]};
          const double y[3] = {vy[t[0] - 1], vy[t[1] - 1], vy[t[2] - 1]};
          if (material_of(x, y) != m) continue;
          std::fprintf(out, "f %ld %ld %ld\n", t[0], t[1], t[2]);
          ++faces;
        }
      }
  }
  if (const int rc = close_checked(out, obj_path.c_str())) return rc;
  std::printf("wrote %s and %s: %d x %d vertices, %ld triangles in materials pad, field, sand\n", obj_path.c_str(),
              mtl_path.c_str(), n, n, faces);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: make_terrain OUT.ply [--seed N] [--size M] [--spacing M]\n"
                 "       make_terrain OUT.obj --materials [--seed N] [--size M] [--spacing M]\n");
    return 2;
  }
  std::uint32_t seed = 20261213;
  double size = 2000.0, spacing = 10.0;
  bool materials = false;
  for (int i = 2; i < argc; i += 2) {
    if (!std::strcmp(argv[i], "--materials")) {
      materials = true;
      --i;  // a flag: no value
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "make_terrain: %s needs a value\n", argv[i]);
      return 2;
    }
    if (!std::strcmp(argv[i], "--seed")) seed = std::uint32_t(std::stoul(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--size")) size = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--spacing")) spacing = std::stod(argv[i + 1]);
    else {
      std::fprintf(stderr, "make_terrain: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const std::string path = argv[1];
  const bool obj = path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0;
  if (materials != obj) {
    std::fprintf(stderr, "make_terrain: --materials writes OBJ (OUT.obj), the plain terrain PLY (OUT.ply)\n");
    return 2;
  }
  if (materials) return write_materials(path, seed, size, spacing);
  const int n = int(std::lround(size / spacing)) + 1;
  const double half = 0.5 * size;
  const double pad_radius = 60.0, blend = 80.0;  // flat pad, then a blend into the dunes

  struct Vertex {
    float x, y, z;
    std::uint8_t r, g, b;
  };
  std::vector<Vertex> vertices;
  vertices.reserve(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -half + i * spacing, y = -half + j * spacing;
      const double r = std::hypot(x, y);
      const double w = std::clamp((r - pad_radius) / blend, 0.0, 1.0);
      const double z = w * w * (3.0 - 2.0 * w) * dune_height(x, y, seed);
      // Linear albedo: sand (sRGB 194,178,128 ~ linear 0.54,0.45,0.22),
      // varied a little; the compacted pad darker.
      const double tint = 0.06 * value_noise(x, y, 60.0, seed + 4);
      double cr = 0.52 + tint, cg = 0.43 + tint * 0.9, cb = 0.24 + tint * 0.6;
      if (r < pad_radius) {
        cr = 0.42;
        cg = 0.34;
        cb = 0.22;
      }
      auto byte = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
      vertices.push_back({float(x), float(y), float(z), byte(cr), byte(cg), byte(cb)});
    }

  FILE* out = std::fopen(argv[1], "wb");
  if (!out) {
    std::fprintf(stderr, "make_terrain: %s: cannot create (%s)\n", argv[1], std::strerror(errno));
    return 3;
  }
  const long faces = 2L * (n - 1) * (n - 1);
  std::fprintf(out,
               "ply\nformat binary_little_endian 1.0\ncomment brownout landing zone, seed %u\n"
               "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face %ld\nproperty list uchar int vertex_indices\nend_header\n",
               seed, vertices.size(), faces);
  for (const Vertex& v : vertices) {
    std::fwrite(&v.x, 4, 3, out);
    std::fwrite(&v.r, 1, 3, out);
  }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::int32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const std::uint8_t three = 3;
      const std::int32_t t1[3] = {a, b, d}, t2[3] = {a, d, c};  // counter-clockwise from above
      std::fwrite(&three, 1, 1, out);
      std::fwrite(t1, 4, 3, out);
      std::fwrite(&three, 1, 1, out);
      std::fwrite(t2, 4, 3, out);
    }
  // stdio keeps the first write error: checked once, with the flush and
  // the close, and a partial file is not left under the name.
  const bool failed = std::ferror(out) != 0;
  const int err = errno;
  if (std::fclose(out) != 0 || failed) {
    std::fprintf(stderr, "make_terrain: %s: cannot write (%s)\n", argv[1], std::strerror(failed ? err : errno));
    std::remove(argv[1]);
    return 3;
  }
  std::printf("wrote %s: %d x %d vertices, %ld triangles\n", argv[1], n, n, faces);
  return 0;
}
