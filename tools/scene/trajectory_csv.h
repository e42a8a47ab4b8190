#pragma once
// Trajectory keyframes from a CSV: header t,x,y,z and optionally
// heading_deg,pitch_deg,roll_deg (s, m, deg), at least two rows, times
// strictly increasing (docs/scene-format.md, trajectory).

#include <filesystem>
#include <string>
#include <vector>

#include "physics/trajectory.h"

namespace brownout::tools {

std::vector<physics::Keyframe> read_trajectory_csv(const std::filesystem::path& path);
std::vector<physics::Keyframe> parse_trajectory_csv(const std::string& text, const std::string& file);

}  // namespace brownout::tools
