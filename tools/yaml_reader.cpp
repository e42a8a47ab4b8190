#include "tools/yaml_reader.h"

#include <cctype>
#include <cmath>
#include <map>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "render/input_file.h"

namespace brownout::tools {
namespace {

int line_of(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

// What yaml-cpp accepts silently but a scene must not hold: a key given
// twice in one mapping (yaml-cpp keeps the first, so a later correction is
// dropped) and a NUL inside a string (a path would end there). Aliased
// nodes are visited once (by their position in the text), so an alias
// bomb costs nothing here.
void check_nodes(const YAML::Node& node, const std::string& label, const std::string& path,
                 std::set<std::pair<int, int>>& visited, size_t& nodes) {
  ++nodes;
  const std::string where = path.empty() ? "document" : path;
  if (node.IsScalar()) {
    if (node.Scalar().find('\0') != std::string::npos)
      throw InputError({label, line_of(node)}, where, "contains a NUL character");
    return;
  }
  if (!node.IsMap() && !node.IsSequence()) return;
  if (!visited.insert({node.Mark().line, node.Mark().column}).second) return;
  if (node.IsSequence()) {
    size_t i = 0;
    for (const YAML::Node& item : node) check_nodes(item, label, where + "[" + std::to_string(i++) + "]", visited, nodes);
    return;
  }
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const std::string& key = kv.first.Scalar();
      const std::string name = path.empty() ? key : path + "." + key;
      if (key.find('\0') != std::string::npos)
        throw InputError({label, line_of(kv.first)}, name, "the key contains a NUL character");
      const auto [it, fresh] = first_line.emplace(key, line_of(kv.first));
      if (!fresh)
        throw InputError({label, line_of(kv.first)}, name,
                         "given twice in one mapping (first at line " + std::to_string(it->second) + ")");
      check_nodes(kv.second, label, name, visited, nodes);
    } else {
      check_nodes(kv.second, label, where, visited, nodes);
    }
  }
}

// Counts a text's documents without building them, stopping at the second.
// yaml-cpp 0.7's LoadAll never returns on a ',' outside any bracket at the
// top of a document (",", "--- ,", "[a] ,"): each call to read the next
// document consumes nothing and yields another empty one, so it loops and
// fills memory. Parsing document by document with a limit ends that loop;
// the start of the second document says where the stray text is.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// A number written with a leading zero ("020000"): YAML 1.1 and yaml-cpp
// read integers like that as octal, so refused rather than guessed.
bool leading_zero(const std::string& text) {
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

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap())
    throw InputError({file_, line_of(node_)}, path_.empty() ? "document" : path_,
                     "must be a mapping of keys to values");
}

YAML::Node YamlMap::load_file(const std::filesystem::path& file) {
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

YAML::Node YamlMap::parse_text(const std::string& text, const std::string& label) {
  // yaml-cpp's parser recurses once per nesting level: refuse depths no
  // scene needs before it can run out of stack. Flow brackets and block
  // indentation are both counted (roughly; quotes are not parsed here).
  // The same pass counts the values the text can hold (an upper bound:
  // every separator, bracket, list dash and line may start one), so that
  // the memory yaml-cpp would need is known before it is spent.
  if (text.size() > kMaxYamlBytes) throw InputError({label, 0}, "", too_large_message(text.size()));
  size_t values = 0;
  {
    int depth = 0, line = 1, deepest_line = 0;
    size_t indent = 0;
    bool at_line_start = true;
    for (char ch : text) {
      if (ch == '\n') {
        ++line;
        if (!at_line_start) ++values;
        at_line_start = true;
        indent = 0;
        continue;
      }
      if (at_line_start && (ch == ' ' || ch == '-')) {
        values += ch == '-';
        if (++indent > 256 && !deepest_line) deepest_line = line;
        continue;
      }
      at_line_start = false;
      values += ch == ',' || ch == ':' || ch == '[' || ch == '{';
      if (ch == '[' || ch == '{') {
        if (++depth > 64 && !deepest_line) deepest_line = line;
      } else if ((ch == ']' || ch == '}') && depth > 0) {
        --depth;
      }
    }
    if (deepest_line) throw InputError({label, deepest_line}, "", "nesting too deep (more than 64 levels)");
  }
  if (values > kMaxYamlValues)
    throw InputError({label, 0}, "",
                     "holds up to " + std::to_string(values) + " values; at most " + std::to_string(kMaxYamlValues) +
                         " are read (yaml-cpp keeps about " + std::to_string(kYamlBytesPerValue) +
                         " bytes a value: this would need about " +
                         std::to_string(values * kYamlBytesPerValue >> 20) +
                         " MiB; long data belongs in a CSV: trajectory.csv, dust.clusters)");
  YAML::Node document;
  try {
    // The rest of a file after a second "---" would be silently ignored.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    while (counter.starts.size() < 2 && parser.HandleNextDocument(counter)) {
    }
    if (counter.starts.size() > 1) {
      const YAML::Mark& second = counter.starts[1];
      const bool stray_comma = second.pos >= 0 && static_cast<size_t>(second.pos) < text.size() &&
                               text[static_cast<size_t>(second.pos)] == ',';
      throw InputError({label, second.line >= 0 ? second.line + 1 : 0}, "",
                       stray_comma ? "a ',' outside any [ ] or { } list"
                                   : "holds more than one YAML document (separated by ---); a scene is one document");
    }
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({label, e.mark.line >= 0 ? e.mark.line + 1 : 0}, "",
                     "YAML syntax error: " + e.msg);
  }
  if (!document || document.IsNull()) throw InputError({label, 0}, "", "the file is empty");
  size_t nodes = 0;
  std::set<std::pair<int, int>> visited;
  check_nodes(document, label, "", visited, nodes);
  return document;
}

std::string YamlMap::name(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

FileLoc YamlMap::loc(const std::string& key) const {
  const YAML::Node value = node_[key];
  return {file_, value ? line_of(value) : line_of(node_)};
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw InputError(loc(key), name(key), what);
}

bool YamlMap::has(const std::string& key) const { return bool(node_[key]); }

bool YamlMap::is_map(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n && n.IsMap();
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError({file_, line_of(kv.first)}, path_.empty() ? "document" : path_,
                       "keys must be plain names, not lists or mappings");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

std::optional<YAML::Node> YamlMap::find_required(const std::string& key, bool has_fallback) {
  std::optional<YAML::Node> n = find(key);
  if (!n && !has_fallback) fail(key, "required key is missing");
  return n;
}

std::optional<YAML::Node> YamlMap::find(const std::string& key) {
  used_.insert(key);
  YAML::Node found = node_[key];
  if (!found || found.IsNull()) return std::nullopt;
  return found;
}

double YamlMap::number(const std::string& key, std::optional<double> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  double v = 0.0;
  if (n->IsScalar() && leading_zero(n->Scalar()))
    fail(key, "must be a plain decimal number (got '" + n->Scalar() + "'; a leading zero reads as octal in YAML)");
  if (!n->IsScalar() || !YAML::convert<double>::decode(*n, v))
    fail(key, "must be a number (got " + (n->IsScalar() ? "'" + n->Scalar() + "'" : "a list or mapping") + ")");
  if (!std::isfinite(v)) fail(key, "must be finite (got " + n->Scalar() + ")");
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

double YamlMap::quantity(const std::string& key, const YAML::Node& node,
                         const std::vector<std::pair<std::string, double>>& units,
                         const char* example) {
  if (!node.IsScalar()) fail(key, std::string("must be a number such as ") + example);
  const std::string text = node.Scalar();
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
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, *n, kLengthUnits, "12 or \"40 ft\"");
}

double YamlMap::mass_kg(const std::string& key, std::optional<double> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, *n, kMassUnits, "9979 or \"22000 lb\"");
}

double YamlMap::speed_mps(const std::string& key, std::optional<double> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  return quantity(key, *n, kSpeedUnits, "5 or \"10 kt\"");
}

Eigen::Vector3d YamlMap::length_vector3(const std::string& key,
                                        std::optional<Eigen::Vector3d> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n->IsSequence() || n->size() != 3) fail(key, "must be a list of three lengths [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = quantity(key, (*n)[i], kLengthUnits, "12 or \"40 ft\"");
  return v;
}

long YamlMap::integer(const std::string& key, std::optional<long> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  long v = 0;
  if (n->IsScalar() && leading_zero(n->Scalar()))
    fail(key, "must be a whole number in plain decimal (got '" + n->Scalar() +
                  "'; a leading zero would read as octal or hex)");
  if (!n->IsScalar() || !YAML::convert<long>::decode(*n, v))
    fail(key, "must be a whole number (got " + (n->IsScalar() ? "'" + n->Scalar() + "'" : "a list or mapping") + ")");
  return v;
}

bool YamlMap::boolean(const std::string& key, std::optional<bool> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  bool v = false;
  if (!n->IsScalar() || !YAML::convert<bool>::decode(*n, v))
    fail(key, "must be true or false");
  return v;
}

std::string YamlMap::string(const std::string& key, std::optional<std::string> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n->IsScalar()) fail(key, "must be a string");
  return n->Scalar();
}

Eigen::Vector3d YamlMap::vector3(const std::string& key, std::optional<Eigen::Vector3d> fallback) {
  const std::optional<YAML::Node> n = find_required(key, fallback.has_value());
  if (!n) return *fallback;
  if (!n->IsSequence() || n->size() != 3) fail(key, "must be a list of three numbers [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const YAML::Node e = (*n)[i];
    if (!e.IsScalar() || leading_zero(e.Scalar()) || !YAML::convert<double>::decode(e, v[i]))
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
  const YAML::Node n = node_[key];
  if (!n) fail(key, "required section is missing");
  if (!n.IsMap()) fail(key, "must be a mapping of keys to values");
  return YamlMap(n, file_, name(key));
}

std::vector<Eigen::Vector2d> YamlMap::length_pairs(const std::string& key, size_t min_count) {
  const std::optional<YAML::Node> n = find(key);
  if (!n) fail(key, "required key is missing");
  if (!n->IsSequence() || n->size() < min_count)
    fail(key, "must be a list of at least " + std::to_string(min_count) + " [x, y] points");
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < n->size(); ++i) {
    const YAML::Node p = (*n)[i];
    if (!p.IsSequence() || p.size() != 2) fail(key, "point " + std::to_string(i + 1) + " must be [x, y]");
    out.emplace_back(quantity(key, p[0], kLengthUnits, "12 or \"40 ft\""),
                     quantity(key, p[1], kLengthUnits, "12 or \"40 ft\""));
  }
  return out;
}

std::vector<YamlMap> YamlMap::list_of_maps(const std::string& key) {
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n) fail(key, "required key is missing");
  if (!n.IsSequence()) fail(key, "must be a list");
  std::vector<YamlMap> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw InputError({file_, line_of(n[i])}, name(key) + "[" + std::to_string(i) + "]",
                       "must be a mapping of keys to values");
    out.emplace_back(n[i], file_, name(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

YAML::Node YamlMap::node(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError({file_, line_of(kv.first)}, path_.empty() ? "document" : path_,
                       "keys must be plain names, not lists or mappings");
    const std::string key = kv.first.Scalar();
    if (!used_.count(key))
      throw InputError({file_, line_of(kv.first)}, name(key), "unknown key");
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
