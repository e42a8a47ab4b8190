#include "tools/sweep/sweep_file.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "render/input_file.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {
namespace {

// FNV-1a, 64 bits: a fingerprint, not a defence against tampering.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A deep copy without lines: a value from the sweep file set in the base
// scene would otherwise carry the sweep file's line numbers into messages
// that name the scene file.
YamlNode unmarked_copy(const YamlNode& n) {
  auto doc = std::make_shared<YamlDocument>();
  const std::uint32_t root = doc->copy_in(n, false);
  return {doc, root};
}

// A value as one CSV cell shows it: a scalar as written, anything else in
// YAML flow style.
std::string label_of(const YamlNode& n) { return n.is_scalar() ? std::string(n.scalar()) : flow_text(n); }

// "trajectory.manoeuvres[0].glide_slope_deg" -> its steps.
std::vector<KeyStep> parse_key_path(const std::string& key, const FileLoc& loc, const std::string& where) {
  auto bad = [&](const std::string& why) {
    throw InputError(loc, where, "'" + key + "' is not a key path (" + why +
                                     "; write section.key, with [N] for the N-th item of a list)");
  };
  std::vector<KeyStep> steps;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    KeyStep step;
    const auto bracket = part.find('[');
    step.name = part.substr(0, bracket);
    if (step.name.empty()) bad("an empty name");
    for (const char c : step.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) bad("names are letters, digits and _");
    if (bracket != std::string::npos) {
      const std::string digits = part.substr(bracket + 1);
      if (digits.size() < 2 || digits.back() != ']') bad("an index is [N]");
      const std::string number = digits.substr(0, digits.size() - 1);
      if (number.size() > 6 || number.find_first_not_of("0123456789") != std::string::npos) bad("an index is a whole number");
      step.index = std::stol(number);
    }
    steps.push_back(step);
  }
  if (steps.empty() || key.back() == '.') bad("an empty name");
  return steps;
}

// Sets `value` at `path` in `doc`, creating missing mappings on the way;
// a list item must exist in the base scene. Returns why it cannot, or "".
std::string set_at(const std::shared_ptr<YamlDocument>& doc, const std::vector<KeyStep>& path, const YamlNode& value) {
  std::uint32_t at = doc->root();
  for (size_t i = 0; i < path.size(); ++i) {
    const KeyStep& s = path[i];
    const bool last = i + 1 == path.size();
    const YamlNode here(doc, at);
    if (!here.is_map()) return "the base scene has a value, not a mapping, above '" + s.name + "'";
    size_t slot = here.size();
    for (size_t j = 0; j < here.size(); ++j)
      if (here.key(j).scalar() == s.name) slot = j;
    // Puts `node` under s.name in `here`, as a new entry or in place of the old value.
    auto put = [&](std::uint32_t node) {
      if (slot == here.size()) doc->append_entry(at, s.name, node);
      else doc->set_child(at, slot, node);
    };
    if (s.index < 0) {
      if (last) {
        put(doc->copy_in(value, false));
        return "";
      }
      if (slot == here.size() || here.value(slot).is_null()) {
        const std::uint32_t section = doc->add_map();
        put(section);
        at = section;
      } else {
        at = here.value(slot).index();
      }
      continue;
    }
    const YamlNode list = slot == here.size() ? YamlNode() : here.value(slot);
    if (!list.is_sequence() || size_t(s.index) >= list.size())
      return "the base scene has no item " + std::to_string(s.index) + " in a list '" + s.name + "'" +
             (list.is_sequence() ? " (it has " + std::to_string(list.size()) + ")" : "");
    if (last) {
      doc->set_child(list.index(), size_t(s.index), doc->copy_in(value, false));
      return "";
    }
    at = list.item(size_t(s.index)).index();
  }
  return "";
}

// A copy of the base scene's document, to set a case's values in.
std::shared_ptr<YamlDocument> base_copy(const SweepSpec& sweep) {
  return std::make_shared<YamlDocument>(*sweep.base.document());
}

// An axis's values: a list, or a range {from, to, step} or {from, to,
// count}, numbers with an optional unit appended ("20 kt").
std::vector<SweepValue> read_axis_values(YamlMap& axis, const std::string& where) {
  std::vector<SweepValue> values;
  if (axis.has("values") == axis.has("range"))
    axis.fail("values", "give either values (a list) or range (from, to and step or count)");
  if (axis.has("values")) {
    const YamlNode list = axis.node("values");
    if (!list.is_sequence()) axis.fail("values", "must be a list");
    if (list.size() == 0) axis.fail("values", "is empty: an axis needs at least one value");
    for (size_t i = 0; i < list.size(); ++i)
      values.push_back({unmarked_copy(list.item(i)), label_of(list.item(i)), {axis.file(), list.item(i).line()},
                        where + ".values[" + std::to_string(i) + "]"});
    return values;
  }
  YamlMap range = axis.map("range");
  const double from = range.number("from"), to = range.number("to");
  if (range.has("step") == range.has("count")) range.fail("step", "give either step or count");
  long count = 0;
  double step = 0;
  if (range.has("count")) {
    count = range.integer("count");
    if (count < 1 || count > long(kMaxSweepCases))
      range.fail("count", "must be 1 to " + std::to_string(kMaxSweepCases) + " (got " + std::to_string(count) + ")");
    step = count > 1 ? (to - from) / double(count - 1) : 0.0;
  } else {
    step = range.number("step");
    if (!(step > 0)) range.fail("step", "must be > 0 (got " + format_number(step) + ")");
    if (to < from) range.fail("to", "must be >= from (got " + format_number(to) + " < " + format_number(from) + ")");
    // The last value is `to` when the steps land on it to within a millionth
    // of a step (0.1 steps do not add up exactly in binary).
    const double steps = (to - from) / step;
    if (steps > double(kMaxSweepCases)) range.fail("step", "makes more than " + std::to_string(kMaxSweepCases) + " values");
    count = long(std::floor(steps + 1e-6)) + 1;
  }
  const std::string unit = range.string("unit", "");
  range.finish();
  for (long i = 0; i < count; ++i) {
    // from + i step, and exactly `to` at the end of a counted range.
    const double v = (i == count - 1 && range.has("count") && count > 1) ? to : from + double(i) * step;
    char text[64];
    std::snprintf(text, sizeof text, "%.10g", std::abs(v) < 1e-12 * std::max(std::abs(from), std::abs(to)) ? 0.0 : v);
    const std::string label = unit.empty() ? std::string(text) : std::string(text) + " " + unit;
    values.push_back({YamlDocument::scalar_document(label), label, axis.loc("range"), where + ".range"});
  }
  return values;
}

// The scene reader's message about a swept key, without the scene file's
// location: the value came from the sweep file (named by the caller), and
// the line the reader finds for a value set by the sweep is meaningless.
std::string about_swept_key(const std::string& message, const std::string& scene_file, const std::string& key) {
  if (message.compare(0, scene_file.size() + 1, scene_file + ":") != 0) return message;
  size_t at = scene_file.size() + 1;
  while (at < message.size() && std::isdigit(static_cast<unsigned char>(message[at]))) ++at;
  if (message.compare(at, 1, ":") == 0) ++at;
  while (at < message.size() && message[at] == ' ') ++at;
  return message.compare(at, key.size() + 1, key + ":") == 0 ? message.substr(at) : message;
}

}  // namespace

SweepSpec load_sweep(const std::filesystem::path& file) {
  SweepSpec sweep;
  sweep.file = file;
  YamlMap root(YamlMap::load_file(file), file.string(), "");
  const std::string scene = root.string("scene");
  sweep.scene_file = file.parent_path() / scene;
  if (const std::string why = render::unreadable_reason(sweep.scene_file); !why.empty())
    root.fail("scene", why + ": " + sweep.scene_file.string());
  sweep.base = YamlMap::load_file(sweep.scene_file);

  auto add_key = [&](const std::string& key, const FileLoc& loc, const std::string& where) {
    for (const std::string& k : sweep.keys)
      if (k == key) throw InputError(loc, where, "'" + key + "' is swept twice");
    sweep.paths.push_back(parse_key_path(key, loc, where));
    sweep.keys.push_back(key);
    sweep.key_locs.push_back(loc);
  };
  if (root.has("axes") == root.has("cases"))
    root.fail("axes", "give either axes (their product is run) or cases (a list of cases)");
  sweep.product = root.has("axes");
  if (sweep.product) {
    std::vector<YamlMap> axes = root.list_of_maps("axes");
    if (axes.empty()) root.fail("axes", "is empty: give at least one axis");
    std::vector<std::vector<SweepValue>> values;
    size_t product = 1;
    for (size_t a = 0; a < axes.size(); ++a) {
      const std::string where = "axes[" + std::to_string(a) + "]";
      add_key(axes[a].string("key"), axes[a].loc("key"), where + ".key");
      values.push_back(read_axis_values(axes[a], where));
      axes[a].finish();
      product *= values.back().size();
      if (product > kMaxSweepCases)
        axes[a].fail("values", "the product of the axes is more than " + std::to_string(kMaxSweepCases) + " cases");
    }
    // Axis 0 varies slowest, as nested loops in the order written.
    for (size_t c = 0; c < product; ++c) {
      std::vector<SweepValue> one(values.size());
      size_t rest = c;
      for (size_t a = values.size(); a-- > 0;) {
        one[a] = values[a][rest % values[a].size()];
        rest /= values[a].size();
      }
      sweep.cases.push_back(std::move(one));
    }
  } else {
    const YamlNode cases = root.node("cases");
    if (!cases.is_sequence()) root.fail("cases", "must be a list of mappings (key path: value)");
    if (cases.size() == 0) root.fail("cases", "is empty: give at least one case");
    if (cases.size() > kMaxSweepCases) root.fail("cases", "more than " + std::to_string(kMaxSweepCases) + " cases");
    for (size_t c = 0; c < cases.size(); ++c) {
      const YamlNode item = cases.item(c);
      const std::string where = "cases[" + std::to_string(c) + "]";
      const FileLoc loc{file.string(), item.line()};
      if (!item.is_map() || item.size() == 0) throw InputError(loc, where, "must be a mapping of key paths to values");
      // Every case sets the same keys: one column each.
      std::vector<SweepValue> one(sweep.keys.size());
      std::set<std::string> seen;
      for (size_t e = 0; e < item.size(); ++e) {
        const std::string key(item.key(e).scalar());
        const FileLoc key_loc{file.string(), item.key(e).line()};
        if (c == 0) {
          add_key(key, key_loc, where);
          one.emplace_back();
        }
        size_t column = 0;
        while (column < sweep.keys.size() && sweep.keys[column] != key) ++column;
        if (column == sweep.keys.size())
          throw InputError(key_loc, where, "sets '" + key + "', which cases[0] does not (every case sets the same keys)");
        if (!seen.insert(key).second) throw InputError(key_loc, where, "sets '" + key + "' twice");
        one[column] = {unmarked_copy(item.value(e)), label_of(item.value(e)), key_loc, where + "." + key};
      }
      if (seen.size() != sweep.keys.size())
        for (const std::string& k : sweep.keys)
          if (!seen.count(k)) throw InputError(loc, where, "does not set '" + k + "' (every case sets the same keys)");
      sweep.cases.push_back(std::move(one));
    }
  }
  if (root.has("case_time_limit_s")) {
    // Up to a year: a limit is a budget for a job on shared machines.
    const double limit = root.number("case_time_limit_s");
    root.require_range("case_time_limit_s", limit, 1e-3, 3.2e7);
    sweep.case_time_limit_s = limit;
  }
  root.finish();
  sweep.fingerprint = fnv1a(file_text(sweep.scene_file), fnv1a(file_text(file)));
  return sweep;
}

YamlNode case_document(const SweepSpec& sweep, size_t index) {
  const std::shared_ptr<YamlDocument> doc = base_copy(sweep);
  for (size_t k = 0; k < sweep.keys.size(); ++k) {
    const SweepValue& v = sweep.cases[index][k];
    const std::string why = set_at(doc, sweep.paths[k], v.value);
    if (!why.empty()) throw InputError(v.loc, v.where, sweep.keys[k] + ": " + why);
  }
  return {doc, doc->root()};
}

Scene case_scene(const SweepSpec& sweep, size_t index) {
  Scene scene = scene_from_yaml(case_document(sweep, index), sweep.scene_file.string(), sweep.scene_file.parent_path());
  if (!scene.flow || !scene.dust)
    throw InputError(FileLoc{sweep.scene_file.string(), 0}, scene.flow ? "ground_cover" : "aircraft",
                     "brownout sweep flies the scene over dust: it needs aircraft and ground_cover sections");
  return scene;
}

std::string describe_case(const SweepSpec& sweep, size_t index) {
  std::string s = "case " + std::to_string(index) + " (";
  for (size_t k = 0; k < sweep.keys.size(); ++k)
    s += (k ? ", " : "") + sweep.keys[k] + "=" + sweep.cases[index][k].label;
  return s + ")";
}

void validate_sweep(const SweepSpec& sweep) {
  // Each axis value alone first, so a refused value is blamed on its own
  // key rather than on whichever case meets it first (a listed case's
  // values belong to it alone: the case check below names them).
  for (size_t k = 0; k < sweep.keys.size() && sweep.product; ++k) {
    std::set<std::string> tried;
    for (size_t c = 0; c < sweep.cases.size(); ++c) {
      const SweepValue& v = sweep.cases[c][k];
      if (!tried.insert(v.where + "\n" + v.label).second) continue;  // a range's values share `where`
      const std::shared_ptr<YamlDocument> doc = base_copy(sweep);
      if (const std::string why = set_at(doc, sweep.paths[k], v.value); !why.empty())
        throw InputError(v.loc, v.where, sweep.keys[k] + ": " + why);
      try {
        const Scene scene = scene_from_yaml(YamlNode(doc, doc->root()), sweep.scene_file.string(),
                                            sweep.scene_file.parent_path());
      } catch (const InputError& e) {
        const std::string message = about_swept_key(e.what(), sweep.scene_file.string(), sweep.keys[k]);
        // A key the scene does not know is the key's fault, not the value's.
        if (message == sweep.keys[k] + ": unknown key")
          throw InputError(sweep.key_locs[k], sweep.keys[k], "the scene has no such key (docs/scene-format.md)");
        throw InputError(v.loc, v.where,
                         describe_case(sweep, c) + ": " + sweep.keys[k] + " = " + v.label + " is refused by the scene: " + message);
      }
    }
  }
  // Then every combination: values fine alone can clash (a weight beyond
  // one aircraft's limit but not another's).
  for (size_t c = 0; c < sweep.cases.size(); ++c) {
    try {
      case_scene(sweep, c);
    } catch (const InputError& e) {
      // Blamed on the value whose key the scene reader names, if any.
      size_t k = 0;
      std::string message = e.what();
      for (size_t j = 0; j < sweep.keys.size(); ++j)
        if (const std::string m = about_swept_key(message, sweep.scene_file.string(), sweep.keys[j]); m != message) {
          k = j;
          message = m;
          break;
        }
      const SweepValue& v = sweep.cases[c][k];
      throw InputError(v.loc, v.where, describe_case(sweep, c) + " is refused by the scene: " + message);
    }
  }
}

}  // namespace brownout::tools
