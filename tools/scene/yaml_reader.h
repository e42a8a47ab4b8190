#pragma once
// Typed, located access to a YAML mapping. Every value read carries its
// file and line into error messages ("scene.yaml:12: camera.near: must be
// > 0 (got -1)"), and keys nobody asked for are reported as unknown.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "common/error.h"
#include "tools/scene/yaml_document.h"

namespace brownout::tools {

// Cap on a YAML file, checked before it is read: 16 MiB of text. The
// document then holds at most about 11 times its text (YamlDocument), so a
// file at the cap needs under 200 MB; a scene needs a few kB, ten thousand
// keyframes about 600 kB.
inline constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t(16) << 20;

class YamlMap {
 public:
  // `path` is the dotted key of this mapping ("" for the document root).
  YamlMap(YamlNode node, std::string file, std::string path);

  // Loads a document; throws InputError on syntax errors, an empty file or
  // a document that is not a mapping.
  static YamlNode load_file(const std::filesystem::path& file);
  // The same for text in memory; `label` names it in errors.
  static YamlNode parse_text(const std::string& text, const std::string& label);

  bool has(const std::string& key) const;
  // Whether the key holds a mapping (a section) rather than a value.
  bool is_map(const std::string& key) const;
  // The keys of this mapping in file order (each must be a plain name).
  std::vector<std::string> keys() const;
  // Each getter throws InputError when the key is missing (no default given),
  // of the wrong type, or not finite.
  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  // A number with an optional unit suffix: "12", 12, "12 m" or "40 ft".
  double length_m(const std::string& key, std::optional<double> fallback = std::nullopt);
  // A mass: 9979, "9979 kg" or "22000 lb".
  double mass_kg(const std::string& key, std::optional<double> fallback = std::nullopt);
  // A speed: 5, "5 m/s" or "10 kt".
  double speed_mps(const std::string& key, std::optional<double> fallback = std::nullopt);
  // Three lengths, each a number or a string with a unit.
  Eigen::Vector3d length_vector3(const std::string& key,
                                 std::optional<Eigen::Vector3d> fallback = std::nullopt);
  long integer(const std::string& key, std::optional<long> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  Eigen::Vector3d vector3(const std::string& key,
                          std::optional<Eigen::Vector3d> fallback = std::nullopt);
  // Three numbers in [0, 1].
  Eigen::Vector3f color(const std::string& key,
                        std::optional<Eigen::Vector3f> fallback = std::nullopt);
  // A list of [x, y] pairs of lengths (at least `min_count`).
  std::vector<Eigen::Vector2d> length_pairs(const std::string& key, size_t min_count);
  // A nested mapping (must be a mapping).
  YamlMap map(const std::string& key);
  // A list of mappings, each labelled key[i] in messages.
  std::vector<YamlMap> list_of_maps(const std::string& key);
  // The value itself, whatever its shape (a sweep's axis values are copied
  // into scenes); a null node when the key is absent.
  YamlNode node(const std::string& key);

  // Throws for the first key of this mapping that no getter asked for.
  void finish() const;

  // Location and dotted name of a key, for checks done by the caller.
  FileLoc loc(const std::string& key) const;
  std::string name(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Range checks that name the key and the value.
  void require_positive(const std::string& key, double value) const;
  void require_range(const std::string& key, double value, double lo, double hi) const;

  const std::string& file() const { return file_; }

 private:
  // The value under `key`, absent when missing or null; marks the key used.
  YamlNode find(const std::string& key);
  // find, failing "required key is missing" when absent and there is no fallback.
  YamlNode find_required(const std::string& key, bool has_fallback);
  // A scalar with an optional unit suffix from `units` (name -> factor to SI).
  double quantity(const std::string& key, const YamlNode& node,
                  const std::vector<std::pair<std::string, double>>& units, const char* example);
  YamlNode node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

// "%g" without trailing noise, for messages.
std::string format_number(double value);

}  // namespace brownout::tools
