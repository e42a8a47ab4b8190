#pragma once
// The gridded velocity table an external flow source reads: a CSV with
// header x,y,z,u,v,w (metres, m/s), one row per grid point of a complete
// regular grid, in any order (docs/scene-format.md, external_flow).

#include <filesystem>
#include <memory>
#include <string>

#include "physics/wind.h"

namespace brownout::tools {

std::unique_ptr<physics::GriddedFlow> read_wind_table(const std::filesystem::path& path);
std::unique_ptr<physics::GriddedFlow> parse_wind_table(const std::string& text,
                                                       const std::string& file);

}  // namespace brownout::tools
