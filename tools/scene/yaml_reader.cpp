#include "tools/scene/yaml_reader.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "render/input_file.h"

namespace brownout::tools {
namespace {

// A YAML 1.2 number: [+-] digits [. digits] [e [+-] digits], or .inf, .nan
// in their three spellings. Quoted or not, as yaml-cpp read them before.
bool decode_double(std::string_view text, double& out) {
  std::string_view t = text;
  const bool negative = !t.empty() && t[0] == '-';
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  size_t i = 0, digits = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exponent = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  if (i != t.size()) return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) {
    // Beyond a double either way: strtod's infinity (then "must be finite")
    // or its zero or denormal for an underflow (1e-400), as yaml-cpp read it.
    v = std::strtod(std::string(t).c_str(), nullptr);
  } else if (ec != std::errc() || end != t.data() + t.size()) {
    return false;
  }
  out = negative ? -v : v;
  return true;
}

// [+-] digits, within a long.
bool decode_long(std::string_view text, long& out) {
  std::string_view t = text;
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty() || t == "-" || (text[0] == '+' && t[0] == '-')) return false;  // one sign at most
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && end == t.data() + t.size();
}

// YAML 1.1's booleans, as yaml-cpp read them: true/false, yes/no, on/off,
// y/n, each in lower case, Capitalised or UPPER CASE.
bool decode_bool(std::string_view text, bool& out) {
  static constexpr std::string_view kTrue[] = {"true", "True", "TRUE", "yes", "Yes", "YES",
                                                "on",   "On",   "ON",   "y",   "Y"};
  static constexpr std::string_view kFalse[] = {"false", "False", "FALSE", "no", "No", "NO",
                                                 "off",   "Off",   "OFF",   "n",  "N"};
  for (const std::string_view w : kTrue)
    if (text == w) return out = true, true;
  for (const std::string_view w : kFalse)
    if (text == w) return out = false, true;
  return false;
}

// A number written with a leading zero ("020000"): YAML 1.1 and yaml-cpp
// read integers like that as octal, so refused rather than guessed.
bool leading_zero(std::string_view text) {
  size_t i = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
  return text.size() > i + 1 && text[i] == '0' && (std::isdigit(static_cast<unsigned char>(text[i + 1])) ||
                                                   text[i + 1] == 'x' || text[i + 1] == 'X' ||
                                                   text[i + 1] == 'o' || text[i + 1] == 'O');
}

std::string too_large_message(std::uintmax_t bytes) {
  return "larger than " + std::to_string(kMaxYamlBytes >> 20) + " MiB (" + std::to_string(bytes) + " bytes)";
}

}  // namespace

std::string format_number(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  return buf;
}

YamlMap::YamlMap(YamlNode node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.is_map())
    throw InputError({file_, node_.line()}, path_.empty() ? "document" : path_,
                     "must be a mapping of keys to values");
}

YamlNode YamlMap::load_file(const std::filesystem::path& file) {
  if (const std::string why = render::unreadable_reason(file); !why.empty())
    throw InputError({file.string(), 0}, "", why);
  // The size cap is checked before the file is read.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxYamlBytes)
    throw InputError({file.string(), 0}, "", too_large_message(size));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string(), 0}, "", "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_text(text.str(), file.string());
}

YamlNode YamlMap::parse_text(const std::string& text, const std::string& label) {
  if (text.size() > kMaxYamlBytes) throw InputError({label, 0}, "", too_large_message(text.size()));
  const YamlNode document = YamlDocument::parse(text, label);
  if (document.is_null()) throw InputError({label, 0}, "", "the file is empty");
  return document;
}

std::string YamlMap::name(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

FileLoc YamlMap::loc(const std::string& key) const {
  const YamlNode value = node_.get(key);
  return {file_, value ? value.line() : node_.line()};
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw InputError(loc(key), name(key), what);
}

bool YamlMap::has(const std::string& key) const { return bool(node_.get(key)); }

bool YamlMap::is_map(const std::string& key) const { return node_.get(key).is_map(); }

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_.key(i).scalar());
  return out;
}

YamlNode YamlMap::find_required(const std::string& key, bool has_fallback) {
  YamlNode n = find(key);
  if (!n && !has_fallback) fail(key, "required key is missing");
  return n;
}

YamlNode YamlMap::find(const std::string& key) {
  used_.insert(key);
  YamlNode found = node_.get(key);
  if (found.is_null()) return {};
  return found;
}

namespace {
// How a value that is not a scalar shows in a message.
std::string shown(const YamlNode& n) {
  if (!n.is_scalar()) return "a list or mapping";
  std::string out(1, '\'');
  out.append(n.scalar());
  out += '\'';
  return out;
}
}  // namespace

double YamlMap::number(const std::string& key, std::optional<double> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  double v = 0.0;
  if (n.is_scalar() && leading_zero(n.scalar()))
    fail(key, "must be a plain decimal number (got " + shown(n) + "; a leading zero reads as octal in YAML)");
  if (!n.is_scalar() || !decode_double(n.scalar(), v)) fail(key, "must be a number (got " + shown(n) + ")");
  if (!std::isfinite(v)) fail(key, "must be finite (got " + std::string(n.scalar()) + ")");
  return v;
}

namespace {
const std::vector<std::pair<std::string, double>> kLengthUnits = {
    {"m", 1.0}, {"km", 1000.0}, {"ft", 0.3048}};  // international foot, exact
const std::vector<std::pair<std::string, double>> kMassUnits = {
    {"kg", 1.0}, {"lb", 0.45359237}};  // avoirdupois pound, exact
const std::vector<std::pair<std::string, double>> kSpeedUnits = {
    {"m/s", 1.0}, {"kt", 1852.0 / 3600.0}, {"km/h", 1.0 / 3.6}};  // knot: 1852 m/h, exact
}  // namespace

double YamlMap::quantity(const std::string& key, const YamlNode& node,
                         const std::vector<std::pair<std::string, double>>& units,
                         const char* example) {
  if (!node.is_scalar()) fail(key, std::string("must be a number such as ") + example);
  const std::string text(node.scalar());
  double value = 0.0;
  int consumed = 0;
  if (leading_zero(text))
    fail(key, "must be a plain decimal number (got '" + text + "'; a leading zero reads as octal in YAML)");
  if (std::sscanf(text.c_str(), "%lf%n", &value, &consumed) != 1)
    fail(key, std::string("must be a number such as ") + example + " (got '" + text + "')");
  std::string rest = text.substr(size_t(consumed));
  rest.erase(0, rest.find_first_not_of(" \t"));
  rest.erase(rest.find_last_not_of(" \t") + 1);
  double scale = 1.0;
  if (!rest.empty()) {
    bool known = false;
    std::string names;
    for (const auto& [unit, factor] : units) {
      names += (names.empty() ? "" : ", ") + unit;
      if (rest == unit) {
        scale = factor;
        known = true;
      }
    }
    if (!known) fail(key, "unknown unit '" + rest + "' (use " + names + ")");
  }
  if (!std::isfinite(value)) fail(key, "must be finite (got " + text + ")");
  return value * scale;
}

double YamlMap::length_m(const std::string& key, std::optional<double> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, n, kLengthUnits, "12 or \"40 ft\"");
}

double YamlMap::mass_kg(const std::string& key, std::optional<double> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, n, kMassUnits, "9979 or \"22000 lb\"");
}

double YamlMap::speed_mps(const std::string& key, std::optional<double> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, n, kSpeedUnits, "5 or \"10 kt\"");
}

Eigen::Vector3d YamlMap::length_vector3(const std::string& key,
                                        std::optional<Eigen::Vector3d> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n.is_sequence() || n.size() != 3) fail(key, "must be a list of three lengths [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = quantity(key, n.item(size_t(i)), kLengthUnits, "12 or \"40 ft\"");
  return v;
}

long YamlMap::integer(const std::string& key, std::optional<long> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  long v = 0;
  if (n.is_scalar() && leading_zero(n.scalar()))
    fail(key, "must be a whole number in plain decimal (got " + shown(n) +
                  "; a leading zero would read as octal or hex)");
  if (!n.is_scalar() || !decode_long(n.scalar(), v)) fail(key, "must be a whole number (got " + shown(n) + ")");
  return v;
}

bool YamlMap::boolean(const std::string& key, std::optional<bool> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  bool v = false;
  if (!n.is_scalar() || !decode_bool(n.scalar(), v)) fail(key, "must be true or false");
  return v;
}

std::string YamlMap::string(const std::string& key, std::optional<std::string> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n.is_scalar()) fail(key, "must be a string");
  return std::string(n.scalar());
}

Eigen::Vector3d YamlMap::vector3(const std::string& key, std::optional<Eigen::Vector3d> fallback) {
  const YamlNode n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n.is_sequence() || n.size() != 3) fail(key, "must be a list of three numbers [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const YamlNode e = n.item(size_t(i));
    if (!e.is_scalar() || leading_zero(e.scalar()) || !decode_double(e.scalar(), v[i]))
      fail(key, "element " + std::to_string(i + 1) + " must be a number");
    if (!std::isfinite(v[i])) fail(key, "element " + std::to_string(i + 1) + " must be finite");
  }
  return v;
}

Eigen::Vector3f YamlMap::color(const std::string& key, std::optional<Eigen::Vector3f> fallback) {
  if (!has(key) && fallback) {
    used_.insert(key);
    return *fallback;
  }
  const Eigen::Vector3d v = vector3(key);
  for (int i = 0; i < 3; ++i)
    if (v[i] < 0.0 || v[i] > 1.0)
      fail(key, "colour components must be in [0, 1] (got " + format_number(v[i]) + ")");
  return v.cast<float>();
}

YamlMap YamlMap::map(const std::string& key) {
  used_.insert(key);
  const YamlNode n = node_.get(key);
  if (!n) fail(key, "required section is missing");
  if (!n.is_map()) fail(key, "must be a mapping of keys to values");
  return YamlMap(n, file_, name(key));
}

std::vector<Eigen::Vector2d> YamlMap::length_pairs(const std::string& key, size_t min_count) {
  const YamlNode n = find(key);
  if (!n) fail(key, "required key is missing");
  if (!n.is_sequence() || n.size() < min_count)
    fail(key, "must be a list of at least " + std::to_string(min_count) + " [x, y] points");
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const YamlNode p = n.item(i);
    if (!p.is_sequence() || p.size() != 2) fail(key, "point " + std::to_string(i + 1) + " must be [x, y]");
    out.emplace_back(quantity(key, p.item(0), kLengthUnits, "12 or \"40 ft\""),
                     quantity(key, p.item(1), kLengthUnits, "12 or \"40 ft\""));
  }
  return out;
}

std::vector<YamlMap> YamlMap::list_of_maps(const std::string& key) {
  used_.insert(key);
  const YamlNode n = node_.get(key);
  if (!n) fail(key, "required key is missing");
  if (!n.is_sequence()) fail(key, "must be a list");
  std::vector<YamlMap> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const YamlNode item = n.item(i);
    if (!item.is_map())
      throw InputError({file_, item.line()}, name(key) + "[" + std::to_string(i) + "]",
                       "must be a mapping of keys to values");
    out.emplace_back(item, file_, name(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

YamlNode YamlMap::node(const std::string& key) {
  used_.insert(key);
  return node_.get(key);
}

void YamlMap::finish() const {
  for (size_t i = 0; i < node_.size(); ++i) {
    const YamlNode k = node_.key(i);
    const std::string key(k.scalar());
    if (!used_.count(key)) throw InputError({file_, k.line()}, name(key), "unknown key");
  }
}

void YamlMap::require_positive(const std::string& key, double value) const {
  if (!(value > 0.0)) fail(key, "must be > 0 (got " + format_number(value) + ")");
}

void YamlMap::require_range(const std::string& key, double value, double lo, double hi) const {
  if (!(value >= lo && value <= hi))
    fail(key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "] (got " +
                  format_number(value) + ")");
}

}  // namespace brownout::tools
