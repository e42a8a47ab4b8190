#pragma once
// Aircraft definitions: the presets in assets/aircraft/*.yaml and inline
// definitions in scenes share one format (docs/scene-format.md, aircraft).

#include <filesystem>
#include <string>

#include "physics/rotor.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {

// Reads an aircraft definition (name, max_gross_weight, rotors) from `map`.
physics::AircraftSpec read_aircraft(YamlMap& map);

// The preset called `name` (UH-60M, CH-47F, Bell-407 / ARH-70; any case),
// from `assets_dir`/aircraft. Throws InputError naming `where` and the known
// presets when there is none.
physics::AircraftSpec load_aircraft_preset(const std::string& name,
                                           const std::filesystem::path& assets_dir,
                                           const FileLoc& where, const std::string& key);

}  // namespace brownout::tools
