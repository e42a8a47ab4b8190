#include "tools/scene/ground_cover_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "physics/entrainment.h"
#include "render/image.h"
#include "render/input_file.h"
#include "tools/scene/value_limits.h"

namespace brownout::tools {
namespace {

using physics::GroundCover;
using physics::GroundCoverMap;

// The keys of one cover; with by_material or mask none of them may stand
// beside the map at the top of the section.
const char* const kCoverKeys[] = {
    "preset",    "diameter",        "particle_density",    "friction",  "displacement_height",
    "roughness", "surface_loading", "vertical_flux_ratio", "threshold", "albedo",
    "detail_amplitude", "detail_scale", "size_bins", "region"};

// "'a', 'b', 'c'" for messages.
std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

// The cover that `key` of `m` names: a preset name, `bare` (no loose
// material) or an inline cover (a mapping of the cover keys, named after
// the key). Covers named by the same preset are one cover.
int read_mapped_cover(YamlMap& m, const std::string& key, std::vector<GroundCover>& covers,
                      std::map<std::string, int>& by_preset) {
  if (m.is_map(key)) {
    YamlMap inline_cover = m.map(key);
    GroundCover c = read_cover(inline_cover);
    if (inline_cover.has("region"))
      inline_cover.fail("region", "a mapped cover lies where its material or colour is");
    inline_cover.finish();
    c.name = key;
    covers.push_back(c);
    return int(covers.size()) - 1;
  }
  const std::string name = m.string(key);
  if (name == "bare") return GroundCoverMap::kBare;
  if (const auto found = by_preset.find(name); found != by_preset.end()) return found->second;
  GroundCover c;
  if (!physics::ground_cover_preset(name, &c))
    m.fail(key, "unknown ground cover '" + name + "' (known: " +
                    physics::ground_cover_preset_names() + ", bare, or a mapping of cover keys)");
  covers.push_back(c);
  by_preset[name] = int(covers.size()) - 1;
  return by_preset[name];
}

// by_material: material name -> cover, `default` for the rest.
GroundCoverMap read_by_material(YamlMap& g, const std::filesystem::path& mesh_path,
                                const render::TriangleMesh& mesh,
                                std::shared_ptr<const physics::TerrainRaycast> raycast,
                                std::shared_ptr<const render::TriangleMesh>* painted) {
  YamlMap bm = g.map("by_material");
  std::vector<GroundCover> covers;
  std::map<std::string, int> by_preset;
  constexpr int kUnmapped = -2;
  std::vector<int> of_material(mesh.material_names.size(), kUnmapped);
  int fallback = kUnmapped;
  const std::vector<std::string> keys = bm.keys();
  if (keys.empty()) g.fail("by_material", "map at least one material (or default) to a cover");
  for (const std::string& key : keys) {
    const auto named = std::find(mesh.material_names.begin(), mesh.material_names.end(), key);
    if (named == mesh.material_names.end() && key != "default")
      bm.fail(key, "the mesh " + mesh_path.string() + " has no material '" + key +
                       "' (its materials: " + quoted_list(mesh.material_names) + ")");
    const int cover = read_mapped_cover(bm, key, covers, by_preset);
    if (named != mesh.material_names.end())
      of_material[size_t(named - mesh.material_names.begin())] = cover;
    if (key == "default") fallback = cover;
  }
  bm.finish();
  for (size_t m = 0; m < of_material.size(); ++m) {
    if (of_material[m] != kUnmapped) continue;
    if (fallback == kUnmapped)
      g.fail("by_material", "the mesh " + mesh_path.string() + " has material '" +
                                mesh.material_names[m] +
                                "', which no entry maps to a cover (map it, or give a default)");
    of_material[m] = fallback;
  }
  // Materials the file gives no colour show their cover's albedo.
  auto copy = std::make_shared<render::TriangleMesh>(mesh);
  bool any = false;
  for (size_t m = 0; m < of_material.size(); ++m)
    if (!mesh.material_colored[m] && of_material[m] != GroundCoverMap::kBare) {
      copy->paint_material(int(m), covers[size_t(of_material[m])].albedo);
      any = true;
    }
  if (any) *painted = copy;
  if (covers.empty()) g.fail("by_material", "every material is bare: nothing can be lifted");
  std::vector<int> of_triangle(mesh.triangle_count());
  for (size_t t = 0; t < of_triangle.size(); ++t)
    of_triangle[t] = of_material[size_t(mesh.triangle_material[t])];
  return GroundCoverMap(covers,
                        GroundCoverMap::by_triangle(std::move(raycast), std::move(of_triangle),
                                                    GroundCoverMap::kBare));
}

// "#rrggbb" -> 0xrrggbb, or -1.
long parse_hex_color(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') return -1;
  long v = 0;
  for (size_t i = 1; i < 7; ++i) {
    const char c = char(std::tolower(static_cast<unsigned char>(s[i])));
    if (!std::isxdigit(static_cast<unsigned char>(c))) return -1;
    v = v * 16 + (std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10);
  }
  return v;
}

std::string hex_color(long rgb) {
  char text[16];
  std::snprintf(text, sizeof text, "#%06lx", rgb);
  return text;
}

// mask: a PNG over the terrain's x-y extent (or `extent`), colour -> cover.
GroundCoverMap read_mask(YamlMap& g, const physics::TerrainRaycast& terrain,
                         const std::filesystem::path& dir) {
  YamlMap mk = g.map("mask");
  const std::filesystem::path image_path = dir / mk.string("image");
  if (const std::string why = render::unreadable_reason(image_path); !why.empty())
    mk.fail("image", why + ": " + image_path.string());
  // Where it lies: the terrain's extent unless given, and never beyond it.
  const Eigen::Vector2d lo = terrain.min_xy(), hi = terrain.max_xy();
  physics::CoverRaster raster;
  raster.min = lo;
  raster.max = hi;
  if (mk.has("extent")) {
    const std::vector<Eigen::Vector2d> corners = mk.length_pairs("extent", 2);
    if (corners.size() != 2)
      mk.fail("extent", "give two corners, [[x_min, y_min], [x_max, y_max]]");
    raster.min = corners[0];
    raster.max = corners[1];
    if (!(raster.max.x() > raster.min.x() && raster.max.y() > raster.min.y()))
      mk.fail("extent", "the second corner must lie north-east of the first");
    // A millimetre of slack: extents copied from a float mesh.
    constexpr double kSlack = 1e-3;
    if (raster.min.x() < lo.x() - kSlack || raster.min.y() < lo.y() - kSlack ||
        raster.max.x() > hi.x() + kSlack || raster.max.y() > hi.y() + kSlack)
      mk.fail("extent", "x " + format_number(raster.min.x()) + " to " +
                            format_number(raster.max.x()) + ", y " + format_number(raster.min.y()) +
                            " to " + format_number(raster.max.y()) + " is outside the terrain (x " +
                            format_number(lo.x()) + " to " + format_number(hi.x()) + ", y " +
                            format_number(lo.y()) + " to " + format_number(hi.y()) + ")");
  }
  render::Image image;
  try {
    image = render::read_png(image_path, kMaxMaskPixels);
  } catch (const InputError& e) {
    throw InputError(mk.loc("image"), mk.name("image"), e.what());
  }
  // Square pixels: the image's shape is the extent's.
  const Eigen::Vector2d size = raster.max - raster.min;
  const long want_height = std::lround(image.width * size.y() / size.x());
  if (want_height != image.height)
    mk.fail("image", image_path.string() + " is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " pixels; over " + format_number(size.x()) +
                         " m x " + format_number(size.y()) + " m its pixels must be square (" +
                         std::to_string(image.width) + "x" + std::to_string(want_height) + ")");
  // The colours.
  YamlMap cm = mk.map("colors");
  std::vector<GroundCover> covers;
  std::map<std::string, int> by_preset;
  std::map<long, int> of_color;
  for (const std::string& key : cm.keys()) {
    const long rgb = parse_hex_color(key);
    if (rgb < 0) cm.fail(key, "must be a colour written #rrggbb (got '" + key + "')");
    if (of_color.count(rgb)) cm.fail(key, "colour " + hex_color(rgb) + " is given twice");
    of_color[rgb] = read_mapped_cover(cm, key, covers, by_preset);
  }
  cm.finish();
  mk.finish();
  if (covers.empty())
    mk.fail("colors", "map at least one colour to a cover (bare alone lifts nothing)");
  raster.width = image.width;
  raster.height = image.height;
  raster.cover.resize(size_t(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const long rgb = (long(p[0]) << 16) | (long(p[1]) << 8) | long(p[2]);
      const auto found = of_color.find(rgb);
      if (found == of_color.end())
        mk.fail("colors", image_path.string() + ": pixel (" + std::to_string(x) + ", " +
                              std::to_string(y) + ") is " + hex_color(rgb) +
                              ", which no entry maps to a cover");
      // Image row 0 is the north edge; the raster's row 0 the south.
      raster.cover[size_t(image.height - 1 - y) * image.width + x] = std::int16_t(found->second);
    }
  return GroundCoverMap(covers, GroundCoverMap::by_raster(std::move(raster)));
}

}  // namespace

GroundCover read_cover(YamlMap& g) {
  GroundCover c;
  const std::string preset = g.string("preset", "fine_dust");
  if (!physics::ground_cover_preset(preset, &c))
    g.fail("preset", "unknown ground cover '" + preset +
                         "' (known: " + physics::ground_cover_preset_names() + ")");
  c.diameter = g.length_m("diameter", c.diameter);
  g.require_positive("diameter", c.diameter);
  if (c.diameter > 0.01)
    g.fail("diameter", "must be at most 1 cm (got " + format_number(c.diameter) + " m)");
  c.particle_density = g.number("particle_density", c.particle_density);
  g.require_positive("particle_density", c.particle_density);
  // Snow's 100 kg/m^3 to osmium's 22,590.
  g.require_range("particle_density", c.particle_density, 10.0, 25000.0);
  c.friction = g.number("friction", c.friction);
  g.require_positive("friction", c.friction);
  g.require_range("friction", c.friction, 0.0, 10.0);
  c.displacement_height = g.length_m("displacement_height", c.displacement_height);
  g.require_positive("displacement_height", c.displacement_height);
  g.require_range("displacement_height", c.displacement_height, 0.0, 100.0);
  c.roughness = g.length_m("roughness", c.roughness);
  g.require_positive("roughness", c.roughness);
  g.require_range("roughness", c.roughness, 0.0, 10.0);
  c.surface_loading = g.number("surface_loading", c.surface_loading);
  if (!(c.surface_loading >= 0))
    g.fail("surface_loading", "must be >= 0 kg/m^2 (got " + format_number(c.surface_loading) + ")");
  // 10 t/m^2: a loose layer about 4 m deep.
  if (c.surface_loading > 1e4)
    g.fail("surface_loading",
           "must be at most 10000 kg/m^2 (got " + format_number(c.surface_loading) + ")");
  c.vertical_flux_ratio = g.number("vertical_flux_ratio", c.vertical_flux_ratio);
  g.require_range("vertical_flux_ratio", c.vertical_flux_ratio, 0.0, 1.0);
  if (g.has("threshold")) {
    const std::string t = g.string("threshold");
    if (t != "equation1" && t != "shao_lu")
      g.fail("threshold", "must be equation1 or shao_lu (got '" + t + "')");
    c.threshold =
        t == "shao_lu" ? physics::ThresholdModel::kShaoLu : physics::ThresholdModel::kEquation1;
  }
  c.albedo = g.color("albedo", c.albedo);
  c.detail_amplitude = g.number("detail_amplitude", c.detail_amplitude);
  g.require_range("detail_amplitude", c.detail_amplitude, 0.0, kMaxDetailAmplitude);
  c.detail_scale = g.length_m("detail_scale", c.detail_scale);
  g.require_range("detail_scale", c.detail_scale, kMinDetailScale, kMaxDetailScale);
  if (g.has("size_bins")) {
    std::vector<YamlMap> bins = g.list_of_maps("size_bins");
    if (bins.empty() || bins.size() > size_t(physics::kMaxSizeBins))
      g.fail("size_bins", "give 1 to " + std::to_string(physics::kMaxSizeBins) + " bins");
    double sum = 0;
    for (YamlMap& b : bins) {
      const double d = b.length_m("diameter");
      b.require_positive("diameter", d);
      if (d > 0.01) b.fail("diameter", "must be at most 1 cm (got " + format_number(d) + " m)");
      const double f = b.number("fraction");
      b.require_range("fraction", f, 0.0, 1.0);
      b.finish();
      c.size_bins.push_back({d, f});
      sum += f;
    }
    if (std::abs(sum - 1.0) > 1e-6)
      g.fail("size_bins", "fractions must sum to 1 (sum " + format_number(sum) + ")");
  }
  return c;
}

physics::GroundCoverMap read_cover_map(YamlMap& g, const std::filesystem::path& mesh_path,
                                       const render::TriangleMesh* terrain,
                                       std::shared_ptr<const physics::TerrainRaycast> raycast,
                                       const std::filesystem::path& dir,
                                       std::shared_ptr<const render::TriangleMesh>* painted) {
  const bool by_material = g.has("by_material"), by_mask = g.has("mask");
  if (by_material || by_mask) {
    const std::string source = by_material ? "by_material" : "mask";
    if (by_material && by_mask) g.fail("mask", "give either by_material or mask, not both");
    for (const char* key : kCoverKeys)
      if (g.has(key))
        g.fail(key, std::string("with ") + source + " each cover is given there; remove this key");
    if (!terrain || !raycast)
      g.fail(source, "needs a terrain section: the covers are read from the terrain");
    physics::GroundCoverMap map =
        by_material ? read_by_material(g, mesh_path, *terrain, std::move(raycast), painted)
                    : read_mask(g, *raycast, dir);
    g.finish();
    return map;
  }
  GroundCover c = read_cover(g);
  if (!g.has("region")) {
    g.finish();
    return GroundCoverMap(c);
  }
  YamlMap r = g.map("region");
  physics::CoverRegion region;
  if (r.has("radius")) {
    region.kind = physics::CoverRegion::Kind::kCircle;
    const Eigen::Vector3d centre = r.length_vector3("centre", Eigen::Vector3d::Zero());
    require_coordinates(r, "centre", centre);
    region.centre = centre.head<2>();
    region.radius = r.length_m("radius");
    r.require_positive("radius", region.radius);
    r.require_range("radius", region.radius, 0.0, kMaxCoordinate);
  } else if (r.has("polygon")) {
    region.kind = physics::CoverRegion::Kind::kPolygon;
    region.polygon = r.length_pairs("polygon", 3);
    for (const Eigen::Vector2d& p : region.polygon)
      require_coordinates(r, "polygon", {p.x(), p.y(), 0.0});
  } else {
    r.fail("radius", "give centre and radius, or polygon");
  }
  // The landing site must lie on the terrain the scene flies over.
  if (terrain) {
    Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
    for (const auto& p : terrain->positions) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    std::vector<Eigen::Vector2d> corners = region.polygon;
    if (region.kind == physics::CoverRegion::Kind::kCircle) corners = {region.centre};
    for (const Eigen::Vector2d& c : corners)
      if (c.x() < lo.x() || c.y() < lo.y() || c.x() > hi.x() || c.y() > hi.y())
        r.fail(region.kind == physics::CoverRegion::Kind::kCircle ? "centre" : "polygon",
               "the landing site (" + format_number(c.x()) + ", " + format_number(c.y()) +
                   ") is outside the terrain (x " + format_number(lo.x()) + " to " +
                   format_number(hi.x()) + ", y " + format_number(lo.y()) + " to " +
                   format_number(hi.y()) + ")");
  }
  r.finish();
  g.finish();
  return GroundCoverMap(c, region);
}

}  // namespace brownout::tools
