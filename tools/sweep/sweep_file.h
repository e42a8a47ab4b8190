#pragma once
// A sweep file (docs/sweep.md): a base scene and the values to vary in it,
// as axes whose product is run or as a list of cases. Each case is the base
// scene with its values set at their key paths, parsed by the scene reader
// like any scene file, so every key the scene format knows can be swept and
// every value is checked the same way.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "tools/scene/scene.h"
#include "tools/scene/yaml_document.h"

namespace brownout::tools {

// Most cases one sweep may hold: a product of axes grows fast, and each
// case is one flight of seconds to minutes.
inline constexpr size_t kMaxSweepCases = 100'000;

// One step of a key path: a mapping key, or an item of a list.
struct KeyStep {
  std::string name;  // the mapping key
  long index = -1;   // >= 0: the item of the list under `name`
};

// One value a case sets: where the sweep file gave it, and how the CSV shows it.
struct SweepValue {
  YamlNode value;     // a copy without lines (errors then point at the sweep file)
  std::string label;  // the scalar as written, or the list in flow style
  FileLoc loc;        // in the sweep file
  std::string where;  // its key in the sweep file ("axes[1].values[2]", "cases[3]")
};

struct SweepSpec {
  std::filesystem::path file;        // the sweep file
  std::filesystem::path scene_file;  // the base scene, resolved against the sweep file's folder
  YamlNode base;                     // the base scene's document
  std::vector<std::string> keys;     // the key paths set, one CSV column each
  std::vector<std::vector<KeyStep>> paths;  // keys, parsed
  std::vector<FileLoc> key_locs;            // where each key is named in the sweep file
  bool product = false;  // axes (true) or listed cases
  // Each case's values, one per key. A product runs axis 0 slowest.
  std::vector<std::vector<SweepValue>> cases;
  // The wall time one case may take (case_time_limit_s); a case still
  // flying then fails with that reason and the sweep goes on. None: no limit.
  std::optional<double> case_time_limit_s;
  // A hash of the sweep and the base scene's text: a resumed sweep must be
  // the one that was interrupted.
  std::uint64_t fingerprint = 0;
};

// Reads and checks the sweep file's own shape (keys, axes, cases); InputError
// naming the file, line and key.
SweepSpec load_sweep(const std::filesystem::path& file);

// The base scene with case `index`'s values set: a document, and the scene
// parsed from it (InputError as the scene reader reports it).
YamlNode case_document(const SweepSpec& sweep, size_t index);
Scene case_scene(const SweepSpec& sweep, size_t index);

// "case 3 (aircraft.preset=CH-47F, aircraft.weight=50000 lb)".
std::string describe_case(const SweepSpec& sweep, size_t index);

// Parses every value alone in the base scene, then every case, before any
// case runs: the first the scene refuses is an InputError naming the sweep
// file's line, the case and the key, with the scene reader's own message.
void validate_sweep(const SweepSpec& sweep);

}  // namespace brownout::tools
