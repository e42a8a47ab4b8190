#include "tools/trajectory_csv.h"

#include <numbers>

#include "tools/csv_table.h"
#include "tools/yaml_reader.h"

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
    if (t.has_column("heading_deg")) k.heading = t.at(i, "heading_deg") * kDeg;
    if (t.has_column("pitch_deg")) k.pitch = t.at(i, "pitch_deg") * kDeg;
    if (t.has_column("roll_deg")) k.roll = t.at(i, "roll_deg") * kDeg;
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
