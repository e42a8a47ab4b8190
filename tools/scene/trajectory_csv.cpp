#include "tools/scene/trajectory_csv.h"

#include <cmath>
#include <numbers>

#include "tools/scene/csv_table.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

const std::vector<std::string> kRequired = {"t", "x", "y", "z"};
const std::vector<std::string> kOptional = {"heading_deg", "pitch_deg", "roll_deg"};

std::vector<physics::Keyframe> keyframes_from(const CsvTable& t) {
  if (t.rows() < 2)
    throw InputError(FileLoc{t.file(), t.header_line()}, "", "a trajectory needs at least two rows");
  if (t.rows() > 10'000'000) throw InputError(FileLoc{t.file(), 0}, "", "more than 10 million keyframes");
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<physics::Keyframe> keys;
  for (size_t i = 0; i < t.rows(); ++i) {
    physics::Keyframe k;
    k.t = t.at(i, "t");
    if (!keys.empty() && !(k.t > keys.back().t))
      t.fail(i, "t", "times must increase strictly (" + format_number(k.t) + " after " +
                         format_number(keys.back().t) + ")");
    k.position = {t.at(i, "x"), t.at(i, "y"), t.at(i, "z")};
    for (int c = 0; c < 3; ++c)
      if (!(std::abs(k.position[c]) <= kMaxCoordinate))
        t.fail(i, c == 0 ? "x" : c == 1 ? "y" : "z",
               "must be within " + format_number(kMaxCoordinate) + " m (1000 km) of the origin (got " +
                   format_number(k.position[c]) + ")");
    // The same attitude bounds as keyframes in the scene file.
    auto angle = [&](const char* column, double limit) {
      const double deg = t.at(i, column);
      if (!(std::abs(deg) <= limit))
        t.fail(i, column, "must be in [" + format_number(-limit) + ", " + format_number(limit) + "] deg (got " +
                              format_number(deg) + ")");
      return deg * kDeg;
    };
    if (t.has_column("heading_deg")) k.heading = angle("heading_deg", kMaxAngleDeg);
    if (t.has_column("pitch_deg")) k.pitch = angle("pitch_deg", kMaxAttitudeDeg);
    if (t.has_column("roll_deg")) k.roll = angle("roll_deg", kMaxAttitudeDeg);
    if (!keys.empty()) {
      const double speed = (k.position - keys.back().position).norm() / (k.t - keys.back().t);
      if (!(speed <= kMaxFlightSpeed))
        t.fail(i, "t", "the aircraft would fly " + format_number(speed) + " m/s from the row before; at most " +
                           format_number(kMaxFlightSpeed) + " m/s");
    }
    keys.push_back(k);
  }
  return keys;
}

}  // namespace

std::vector<physics::Keyframe> read_trajectory_csv(const std::filesystem::path& path) {
  return keyframes_from(CsvTable::read(path, kRequired, kOptional));
}

std::vector<physics::Keyframe> parse_trajectory_csv(const std::string& text, const std::string& file) {
  return keyframes_from(CsvTable::parse(text, file, kRequired, kOptional));
}

}  // namespace brownout::tools
