#pragma once
// Aircraft definitions: the presets in assets/aircraft/*.yaml and inline
// definitions in scenes share one format (docs/scene-format.md, aircraft).

#include <filesystem>
#include <string>

#include "physics/rotor.h"
#include "render/airframe.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {

// An aircraft file's two parts: what the physics flies, and the outline the
// outside views draw.
struct AircraftDefinition {
  physics::AircraftSpec spec;
  render::Airframe airframe;
};

// Reads an aircraft definition (name, max_gross_weight, pilot_eye,
// airframe, rotors) from `map`.
AircraftDefinition read_aircraft(YamlMap& map);

// The preset called `name` (UH-60M, CH-47F, Bell-407 / ARH-70; any case),
// from `assets_dir`/aircraft. Throws InputError naming `where` and the known
// presets when there is none.
AircraftDefinition load_aircraft_definition(const std::string& name, const std::filesystem::path& assets_dir,
                                            const FileLoc& where, const std::string& key);
// Its physics part alone.
physics::AircraftSpec load_aircraft_preset(const std::string& name, const std::filesystem::path& assets_dir,
                                           const FileLoc& where, const std::string& key);

}  // namespace brownout::tools
