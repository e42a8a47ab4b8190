#pragma once
// A YAML document in the subset brownout's files are written in, read into
// a compact tree (docs/scene-format.md, "The YAML brownout reads").
//
// Why not a general YAML library: yaml-cpp 0.7 keeps about 600 bytes a
// value (150-300 times the text of a list of small numbers), its scanner
// holds every token of a flow list until the list closes (a 3 MB [1, 1, ...]
// took 280 MB with no tree built), and two inputs made it loop forever.
// Here a node is 12 bytes, a child 4 and a scalar its unescaped text, so a
// document holds at most about 9 times its text (a flow list of one-digit
// numbers, measured in tests/tools/yaml_document_test.cpp) and typically
// 2-4 times.
//
// The subset: block mappings and lists by indentation (spaces), flow
// [lists] and {mappings} over any number of lines, plain, 'single' and
// "double" quoted scalars, comments, one document with an optional ---
// before it and ... after it. Refused with a message saying so: anchors
// and aliases, tags, block scalars (| and >), complex keys (?), directives
// (%), a plain value continued on the next line, tabs in indentation.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace brownout::tools {

class YamlDocument;

// A node of a document. The handle keeps its document alive; a
// default-constructed handle is "absent" (a key that is not there).
class YamlNode {
 public:
  enum class Kind : std::uint8_t { kNull, kScalar, kSequence, kMap };

  YamlNode() = default;
  YamlNode(std::shared_ptr<const YamlDocument> document, std::uint32_t index)
      : document_(std::move(document)), index_(index) {}

  explicit operator bool() const { return document_ != nullptr; }
  Kind kind() const;
  bool is_null() const { return kind() == Kind::kNull; }
  bool is_scalar() const { return kind() == Kind::kScalar; }
  bool is_sequence() const { return kind() == Kind::kSequence; }
  bool is_map() const { return kind() == Kind::kMap; }
  // 1-based line where the node starts; 0 for values made by the program.
  int line() const;
  // A scalar's text (quotes and escapes resolved); empty for other kinds.
  std::string_view scalar() const;
  // Items of a list, entries of a mapping; 0 for scalars and nulls.
  size_t size() const;
  YamlNode item(size_t i) const;   // the i-th item of a list
  YamlNode key(size_t i) const;    // the i-th key of a mapping
  YamlNode value(size_t i) const;  // the i-th value of a mapping
  // The value under `key` in a mapping; absent when there is none or this
  // is not a mapping.
  YamlNode get(std::string_view key) const;

  const std::shared_ptr<const YamlDocument>& document() const { return document_; }
  std::uint32_t index() const { return index_; }

 private:
  std::shared_ptr<const YamlDocument> document_;
  std::uint32_t index_ = 0;
};

class YamlDocument {
 public:
  // Most levels of nesting (lists and mappings, block or flow): the parser
  // recurses once a level.
  static constexpr int kMaxDepth = 64;

  // Parses `text`; throws InputError "label:line: what" for anything outside
  // the subset, a syntax error, a key given twice in one mapping or a NUL
  // inside a key or a string. An empty document is a null root.
  static YamlNode parse(std::string_view text, const std::string& label);
  // A document of one plain scalar without a line (a value made by the
  // program, such as a sweep's range value).
  static YamlNode scalar_document(std::string_view text);

  // Editing, for sweeps, which set values in a copy of a base scene.
  // A deep copy of `from` (of any document) appended to this one; its lines
  // are kept or, with keep_lines false, set to 0. Returns its index.
  std::uint32_t copy_in(const YamlNode& from, bool keep_lines);
  // Sets the i-th item of a list, or the value of the i-th entry of a map.
  void set_child(std::uint32_t container, size_t i, std::uint32_t node);
  // Appends `key: value` to a mapping.
  void append_entry(std::uint32_t map, std::string_view key, std::uint32_t value);
  // A new empty mapping without a line.
  std::uint32_t add_map();
  std::uint32_t root() const { return root_; }

  // Bytes held (nodes, children, text), for the memory test.
  size_t bytes() const;

 private:
  friend class YamlNode;
  friend class YamlParser;
  // 12 bytes: a document of a few million values fits in tens of MB.
  struct Node {
    std::uint32_t line;       // 1-based, 0 for none
    std::uint32_t begin;      // scalar: offset in text_; list, map: in children_
    std::uint32_t size : 30;  // scalar: bytes; list: items; map: entries (key, value pairs)
    std::uint32_t kind : 2;   // YamlNode::Kind
  };
  std::uint32_t add_node(YamlNode::Kind kind, std::uint32_t line, std::uint32_t begin, std::uint32_t size);
  std::uint32_t add_scalar(std::string_view text, std::uint32_t line);
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> children_;  // a map's are key, value, key, value, ...
  std::string text_;
  std::uint32_t root_ = 0;
};

// A value as YAML flow text ("[0, 0, -50]", "{a: 1}", a scalar as written,
// quoted where plain text would read back differently): a sweep's CSV cell.
std::string flow_text(const YamlNode& node);

}  // namespace brownout::tools
