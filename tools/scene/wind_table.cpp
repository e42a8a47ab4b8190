#include "tools/scene/wind_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "tools/scene/csv_table.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

// Sorted distinct values of one coordinate; they must be evenly spaced.
std::vector<double> grid_axis(const CsvTable& t, const char* column) {
  std::vector<double> v;
  for (size_t i = 0; i < t.rows(); ++i) v.push_back(t.at(i, column));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  for (size_t k = 2; k < v.size(); ++k) {
    const double step = v[1] - v[0], here = v[k] - v[k - 1];
    if (std::abs(here - step) > 1e-6 * std::max(1.0, std::abs(step)))
      throw InputError(FileLoc{t.file(), t.header_line()}, column,
                       "grid spacing is not regular (" + format_number(step) + " then " +
                           format_number(here) + " m)");
  }
  return v;
}

std::unique_ptr<physics::GriddedFlow> build(const CsvTable& t) {
  if (t.rows() == 0) throw InputError(FileLoc{t.file(), t.header_line()}, "", "the table has no rows");
  for (size_t r = 0; r < t.rows(); ++r) {
    for (const char* c : {"x", "y", "z"})
      if (!(std::abs(t.at(r, c)) <= kMaxCoordinate))
        t.fail(r, c, "must be within " + format_number(kMaxCoordinate) + " m (1000 km) of the origin (got " +
                         format_number(t.at(r, c)) + ")");
    for (const char* c : {"u", "v", "w"})
      if (!(std::abs(t.at(r, c)) <= kMaxExternalFlowSpeed))
        t.fail(r, c, "must be within " + format_number(kMaxExternalFlowSpeed) + " m/s (got " +
                         format_number(t.at(r, c)) + ")");
  }
  const std::vector<double> xs = grid_axis(t, "x"), ys = grid_axis(t, "y"), zs = grid_axis(t, "z");
  const double n_points = double(xs.size()) * double(ys.size()) * double(zs.size());
  // Every grid point needs its row: fewer rows than points is an error found
  // before anything the size of the grid is allocated.
  if (n_points > double(t.rows()))
    throw InputError(FileLoc{t.file(), 0}, "",
                     "missing grid points: the coordinates span " + format_number(n_points) +
                         " grid points (" + std::to_string(xs.size()) + " x " + std::to_string(ys.size()) +
                         " x " + std::to_string(zs.size()) + ") but the table has " +
                         std::to_string(t.rows()) + " rows");
  const size_t n = size_t(n_points);
  std::vector<Eigen::Vector3d> u(n, Eigen::Vector3d::Zero());
  std::vector<char> seen(n, 0);
  auto index = [](const std::vector<double>& axis, double v) {
    return size_t(std::lower_bound(axis.begin(), axis.end(), v) - axis.begin());
  };
  for (size_t r = 0; r < t.rows(); ++r) {
    const size_t i = index(xs, t.at(r, "x")), j = index(ys, t.at(r, "y")), k = index(zs, t.at(r, "z"));
    const size_t at = (k * ys.size() + j) * xs.size() + i;
    if (seen[at]) t.fail(r, "x,y,z", "grid point given twice");
    seen[at] = 1;
    u[at] = {t.at(r, "u"), t.at(r, "v"), t.at(r, "w")};
  }
  (void)seen;
  auto step = [](const std::vector<double>& a) { return a.size() > 1 ? a[1] - a[0] : 1.0; };
  return std::make_unique<physics::GriddedFlow>(
      Eigen::Vector3d(xs[0], ys[0], zs[0]), Eigen::Vector3d(step(xs), step(ys), step(zs)),
      int(xs.size()), int(ys.size()), int(zs.size()), std::move(u));
}

const std::vector<std::string> kColumns = {"x", "y", "z", "u", "v", "w"};

}  // namespace

std::unique_ptr<physics::GriddedFlow> read_wind_table(const std::filesystem::path& path) {
  return build(CsvTable::read(path, kColumns));
}

std::unique_ptr<physics::GriddedFlow> parse_wind_table(const std::string& text,
                                                       const std::string& file) {
  return build(CsvTable::parse(text, file, kColumns));
}

}  // namespace brownout::tools
