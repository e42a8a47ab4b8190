#include "tools/scene/cluster_csv.h"

#include <cmath>

#include "tools/scene/csv_table.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

const std::vector<std::string> kRequired = {"x", "y", "z", "sigma", "count", "diameter"};
// A flight's clusters as `snapshot` writes them also carry what the lit
// frames' detail reads (physics/cluster.h): where each was released, its
// age and its cover's lumps. Without them a row holds still, fine_dust's.
const std::vector<std::string> kOptional = {"r",   "g",   "b",   "origin_x",         "origin_y",
                                            "origin_z", "age", "detail_amplitude", "detail_scale"};
// Whether the table has all of `names` (true), none (false), or fails.
bool all_or_none(const CsvTable& t, const std::vector<std::string>& names) {
  size_t n = 0;
  for (const std::string& name : names) n += t.has_column(name) ? 1 : 0;
  if (n != 0 && n != names.size()) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ",") + name;
    throw InputError(FileLoc{t.file(), t.header_line()}, "header", "give all of " + list + " or none of them");
  }
  return n != 0;
}

std::vector<physics::Cluster> clusters_from(const CsvTable& t, const Eigen::Vector3f& fallback) {
  const bool has_color = all_or_none(t, {"r", "g", "b"});
  const bool has_origin = all_or_none(t, {"origin_x", "origin_y", "origin_z"});
  std::vector<physics::Cluster> clusters(t.rows());
  for (size_t i = 0; i < t.rows(); ++i) {
    physics::Cluster& c = clusters[i];
    c.id = i + 1;  // the row
    c.position = {t.at(i, "x"), t.at(i, "y"), t.at(i, "z")};
    c.origin = c.position;  // still clusters: their detail lumps lie fixed in the world
    if (has_origin)
      for (int k = 0; k < 3; ++k) {
        const char* name = k == 0 ? "origin_x" : k == 1 ? "origin_y" : "origin_z";
        c.origin[k] = t.at(i, name);
        if (!(std::abs(c.origin[k]) <= kMaxCoordinate))
          t.fail(i, name, "must be within " + format_number(kMaxCoordinate) + " m (1000 km) of the origin (got " +
                              format_number(c.origin[k]) + ")");
      }
    if (t.has_column("age")) {
      c.age = t.at(i, "age");
      if (!(c.age >= 0.0 && c.age <= kMaxClusterAge))
        t.fail(i, "age", "must be in [0, " + format_number(kMaxClusterAge) + "] s (got " + format_number(c.age) + ")");
    }
    if (t.has_column("detail_amplitude")) {
      const double a = t.at(i, "detail_amplitude");
      if (!(a >= 0.0 && a <= kMaxDetailAmplitude))
        t.fail(i, "detail_amplitude",
               "must be in [0, " + format_number(kMaxDetailAmplitude) + "] (got " + format_number(a) + ")");
      c.detail_amplitude = float(a);
    }
    if (t.has_column("detail_scale")) {
      const double l = t.at(i, "detail_scale");
      if (!(l >= kMinDetailScale && l <= kMaxDetailScale))
        t.fail(i, "detail_scale", "must be in [" + format_number(kMinDetailScale) + ", " +
                                      format_number(kMaxDetailScale) + "] m (got " + format_number(l) + ")");
      c.detail_scale = float(l);
    }
    c.sigma = t.at(i, "sigma");
    c.count = t.at(i, "count");
    c.diameter = t.at(i, "diameter");
    if (!(c.sigma > 0)) t.fail(i, "sigma", "must be > 0 (got " + format_number(c.sigma) + ")");
    if (!(c.count >= 0)) t.fail(i, "count", "must be >= 0 (got " + format_number(c.count) + ")");
    if (!(c.diameter > 0))
      t.fail(i, "diameter", "must be > 0 m (got " + format_number(c.diameter) + ")");
    // Bounds from meaning and from the float renderer, which sums every
    // cluster into one optical depth: one row out of float range (x = 1e39,
    // sigma = 1e-300) would turn the whole frame black.
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(c.position[k]) <= kMaxCoordinate))
        t.fail(i, k == 0 ? "x" : k == 1 ? "y" : "z",
               "must be within " + format_number(kMaxCoordinate) + " m (1000 km) of the origin (got " +
                   format_number(c.position[k]) + ")");
    if (!(c.sigma >= kMinClusterSigma && c.sigma <= kMaxClusterSigma))
      t.fail(i, "sigma", "must be in [" + format_number(kMinClusterSigma) + ", " + format_number(kMaxClusterSigma) +
                             "] m (got " + format_number(c.sigma) + ")");
    if (!(c.count <= kMaxClusterCount))
      t.fail(i, "count", "must be at most " + format_number(kMaxClusterCount) + " particles (got " +
                             format_number(c.count) + ")");
    if (!(c.diameter >= kMinParticleDiameter && c.diameter <= kMaxParticleDiameter))
      t.fail(i, "diameter", "must be in [" + format_number(kMinParticleDiameter) + ", " +
                                format_number(kMaxParticleDiameter) + "] m (got " + format_number(c.diameter) + ")");
    c.color = fallback;
    if (has_color)
      for (int k = 0; k < 3; ++k) {
        const char* name = k == 0 ? "r" : (k == 1 ? "g" : "b");
        const double v = t.at(i, name);
        if (v < 0 || v > 1) t.fail(i, name, "must be in [0, 1] (got " + format_number(v) + ")");
        c.color[k] = float(v);
      }
  }
  return clusters;
}

}  // namespace

std::vector<physics::Cluster> read_cluster_csv(const std::filesystem::path& path,
                                               const Eigen::Vector3f& default_color) {
  return clusters_from(CsvTable::read(path, kRequired, kOptional), default_color);
}

std::vector<physics::Cluster> parse_cluster_csv(const std::string& text, const std::string& file,
                                                const Eigen::Vector3f& default_color) {
  return clusters_from(CsvTable::parse(text, file, kRequired, kOptional), default_color);
}

}  // namespace brownout::tools
