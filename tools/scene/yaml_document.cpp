#include "tools/scene/yaml_document.h"

#include <algorithm>
#include <cstdio>

#include "common/error.h"

namespace brownout::tools {

using Kind = YamlNode::Kind;

Kind YamlNode::kind() const {
  return document_ ? Kind(document_->nodes_[index_].kind) : Kind::kNull;
}

int YamlNode::line() const { return document_ ? int(document_->nodes_[index_].line) : 0; }

std::string_view YamlNode::scalar() const {
  if (!document_ || !is_scalar()) return {};
  const YamlDocument::Node& n = document_->nodes_[index_];
  return std::string_view(document_->text_).substr(n.begin, n.size);
}

size_t YamlNode::size() const {
  if (!document_) return 0;
  const YamlDocument::Node& n = document_->nodes_[index_];
  return n.kind == std::uint32_t(Kind::kSequence) || n.kind == std::uint32_t(Kind::kMap) ? n.size : 0;
}

YamlNode YamlNode::item(size_t i) const {
  if (!is_sequence() || i >= size()) return {};
  return {document_, document_->children_[document_->nodes_[index_].begin + i]};
}

YamlNode YamlNode::key(size_t i) const {
  if (!is_map() || i >= size()) return {};
  return {document_, document_->children_[document_->nodes_[index_].begin + 2 * i]};
}

YamlNode YamlNode::value(size_t i) const {
  if (!is_map() || i >= size()) return {};
  return {document_, document_->children_[document_->nodes_[index_].begin + 2 * i + 1]};
}

YamlNode YamlNode::get(std::string_view wanted) const {
  const size_t n = is_map() ? size() : 0;
  for (size_t i = 0; i < n; ++i)
    if (key(i).scalar() == wanted) return value(i);
  return {};
}

std::uint32_t YamlDocument::add_node(Kind kind, std::uint32_t line, std::uint32_t begin, std::uint32_t size) {
  // Grown by a quarter rather than doubled: the parser reserves its estimate
  // first, and an estimate a little short must not cost twice the memory.
  if (nodes_.size() == nodes_.capacity()) nodes_.reserve(nodes_.capacity() + nodes_.capacity() / 4 + 16);
  Node n;
  n.line = line;
  n.begin = begin;
  n.size = size;
  n.kind = std::uint32_t(kind);
  nodes_.push_back(n);
  return std::uint32_t(nodes_.size() - 1);
}

std::uint32_t YamlDocument::add_scalar(std::string_view text, std::uint32_t line) {
  const std::uint32_t begin = std::uint32_t(text_.size());
  text_.append(text);
  return add_node(Kind::kScalar, line, begin, std::uint32_t(text.size()));
}

std::uint32_t YamlDocument::copy_in(const YamlNode& from, bool keep_lines) {
  const std::uint32_t line = keep_lines ? std::uint32_t(from.line()) : 0;
  switch (from.kind()) {
    case Kind::kNull: return add_node(Kind::kNull, line, 0, 0);
    case Kind::kScalar: return add_scalar(std::string(from.scalar()), line);
    case Kind::kSequence:
    case Kind::kMap: {
      const bool map = from.is_map();
      std::vector<std::uint32_t> copied;
      for (size_t i = 0; i < from.size(); ++i) {
        if (map) copied.push_back(copy_in(from.key(i), keep_lines));
        copied.push_back(copy_in(map ? from.value(i) : from.item(i), keep_lines));
      }
      const std::uint32_t begin = std::uint32_t(children_.size());
      children_.insert(children_.end(), copied.begin(), copied.end());
      return add_node(from.kind(), line, begin, std::uint32_t(from.size()));
    }
  }
  return 0;
}

void YamlDocument::set_child(std::uint32_t container, size_t i, std::uint32_t node) {
  const Node& c = nodes_[container];
  children_[c.begin + (c.kind == std::uint32_t(Kind::kMap) ? 2 * i + 1 : i)] = node;
}

void YamlDocument::append_entry(std::uint32_t map, std::string_view key, std::uint32_t value) {
  const std::uint32_t key_node = add_scalar(key, 0);
  // A mapping's children are contiguous: moved to the end with the new pair.
  const Node old = nodes_[map];
  const std::vector<std::uint32_t> entries(children_.begin() + old.begin, children_.begin() + old.begin + 2 * old.size);
  nodes_[map].begin = std::uint32_t(children_.size());
  children_.insert(children_.end(), entries.begin(), entries.end());
  children_.push_back(key_node);
  children_.push_back(value);
  nodes_[map].size = old.size + 1;
}

std::uint32_t YamlDocument::add_map() { return add_node(Kind::kMap, 0, std::uint32_t(children_.size()), 0); }

size_t YamlDocument::bytes() const {
  return nodes_.capacity() * sizeof(Node) + children_.capacity() * sizeof(std::uint32_t) + text_.capacity();
}

YamlNode YamlDocument::scalar_document(std::string_view text) {
  auto doc = std::make_shared<YamlDocument>();
  doc->root_ = doc->add_scalar(text, 0);
  return {doc, doc->root_};
}

// The parser: recursive descent over the text, one call a level of
// nesting (at most kMaxDepth). Block structure is read from the column of
// each line's first character.
class YamlParser {
 public:
  YamlParser(std::string_view text, const std::string& label, YamlDocument& doc)
      : s_(text), label_(label), doc_(doc) {}

  void parse_document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = line_start_ = 3;  // a UTF-8 byte-order mark
    check_indentation();
    skip_to_content(true);
    if (!at_end() && ch() == '%')
      fail(line_, "directives (lines starting with %) are not read: remove the line");
    const int first_line = line_;
    if (at_marker("...")) {  // a document end with no document: empty
      doc_.root_ = null_node(first_line);
    } else if (at_marker("---")) {
      pos_ += 3;
      doc_.root_ = parse_value(-1, true, 0, false);
    } else if (at_end()) {
      doc_.root_ = null_node(first_line);
    } else {
      doc_.root_ = parse_here(0, true);
    }
    skip_to_content(true);
    if (at_marker("...")) {
      pos_ += 3;
      skip_to_content(true);
      if (!at_end()) several_documents();
    }
    if (at_marker("---")) several_documents();
    if (!at_end()) {
      if (ch() == ',') stray_comma();
      syntax("'" + printable_here() + "' after the end of the document's value (indented less than the value it belongs to?)");
    }
  }

 private:
  // --- characters ---------------------------------------------------------
  bool at_end() const { return pos_ >= s_.size(); }
  // The character `k` ahead, or -1 past the end.
  int ch(size_t k = 0) const { return pos_ + k < s_.size() ? static_cast<unsigned char>(s_[pos_ + k]) : -1; }
  static bool is_break(int c) { return c == '\n' || c == '\r'; }
  static bool is_blank(int c) { return c == ' ' || c == '\t'; }
  static bool blank_or_end(int c) { return c < 0 || is_blank(c) || is_break(c); }
  static bool is_flow_indicator(int c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; }
  int column() const { return int(pos_ - line_start_); }

  void newline() {
    if (ch() == '\r' && ch(1) == '\n') ++pos_;
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }

  // A tab before a line's first character would make its indentation
  // ambiguous (YAML forbids it); blank and comment lines may hold tabs.
  void check_indentation() const {
    size_t p = pos_;
    bool tab = false;
    while (p < s_.size() && (s_[p] == ' ' || s_[p] == '\t')) tab |= s_[p++] == '\t';
    if (tab && p < s_.size() && s_[p] != '#' && s_[p] != '\n' && s_[p] != '\r')
      syntax_at(line_, "a tab in the indentation (indent with spaces)");
  }

  void skip_blanks() {
    while (is_blank(ch())) ++pos_;
  }

  // Past blanks, a comment and line breaks to the next character of content.
  // In block context each new line's indentation is checked for tabs.
  void skip_to_content(bool block) {
    for (;;) {
      skip_blanks();
      if (ch() == '#')
        while (!at_end() && !is_break(ch())) ++pos_;
      if (!is_break(ch())) return;
      newline();
      if (block) check_indentation();
    }
  }

  bool at_marker(const char* marker) const {
    return column() == 0 && s_.compare(pos_, 3, marker) == 0 &&
           (pos_ + 3 >= s_.size() || is_blank(s_[pos_ + 3]) || is_break(s_[pos_ + 3]));
  }
  bool at_document_marker() const { return at_marker("---") || at_marker("..."); }
  // "- " (or "-" at the end of a line): a block list item.
  bool dash_entry() const { return ch() == '-' && blank_or_end(ch(1)); }
  // ": " (or ":" at the end of a line): a block mapping's value indicator.
  bool block_colon() const { return ch() == ':' && blank_or_end(ch(1)); }

  std::string printable_here() const {
    const int c = ch();
    if (c >= 0x20 && c < 0x7f) return std::string(1, char(c));
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c & 0xff));
    return buf;
  }

  // --- errors ---------------------------------------------------------------
  // Errors name the key path being read ("terrain.mesh", "views[1]").
  std::string path_name() const {
    std::string out;
    for (const Step& step : path_) {
      if (step.item) {
        out = (out.empty() ? "document" : out) + "[" + std::to_string(step.index) + "]";
      } else {
        const YamlDocument::Node& k = doc_.nodes_[step.key];
        const std::string_view key = std::string_view(doc_.text_).substr(k.begin, k.size);
        out = out.empty() ? std::string(key) : out + "." + std::string(key);
      }
    }
    return out;
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError({label_, line}, path_name(), what);
  }
  [[noreturn]] void syntax_at(int line, const std::string& what) const { fail(line, "YAML syntax error: " + what); }
  [[noreturn]] void syntax(const std::string& what) const { syntax_at(line_, what); }
  [[noreturn]] void stray_comma() const { fail(line_, "a ',' outside any [ ] or { } list"); }
  [[noreturn]] void several_documents() const {
    fail(line_, "holds more than one YAML document (separated by ---); a scene is one document");
  }
  void enter(int level) const {
    if (level > YamlDocument::kMaxDepth)  // without the path: 64 steps of it
      throw InputError({label_, line_}, "",
                       "nesting too deep (more than " + std::to_string(YamlDocument::kMaxDepth) + " levels)");
  }

  // A mapping's key must be a scalar: not a list, a mapping or a null.
  void check_key(std::uint32_t key) const {
    const YamlDocument::Node& k = doc_.nodes_[key];
    if (k.kind == std::uint32_t(Kind::kNull))
      fail(int(k.line), "a null key (~ or null): quote it (\"null\") if it is a name");
    if (k.kind != std::uint32_t(Kind::kScalar)) fail(int(k.line), "keys must be plain names, not lists or mappings");
  }

  // --- nodes ----------------------------------------------------------------
  std::uint32_t null_node(int line) { return doc_.add_node(Kind::kNull, std::uint32_t(line), 0, 0); }

  // Moves the children read since `base` into the document.
  std::uint32_t finish_container(Kind kind, int line, size_t base) {
    const std::uint32_t begin = std::uint32_t(doc_.children_.size());
    const size_t need = begin + pending_.size() - base;
    if (need > doc_.children_.capacity()) doc_.children_.reserve(std::max(need, doc_.children_.capacity() + doc_.children_.capacity() / 4));
    doc_.children_.insert(doc_.children_.end(), pending_.begin() + std::ptrdiff_t(base), pending_.end());
    const size_t count = (pending_.size() - base) / (kind == Kind::kMap ? 2 : 1);
    pending_.resize(base);
    return doc_.add_node(kind, std::uint32_t(line), begin, std::uint32_t(count));
  }

  // A value after "key:" or "- ": on this line, or on the following lines
  // indented deeper than `floor` (a list may sit at `floor` itself under a
  // mapping key, when `list_at_floor`). Nothing there: a null.
  // `compact`: a block list or mapping may start on this line ("- a: 1").
  std::uint32_t parse_value(int floor, bool list_at_floor, int depth, bool compact) {
    skip_blanks();
    if (ch() == '#' || blank_or_end(ch())) {
      const int line = line_;
      skip_to_content(true);
      if (at_end() || at_document_marker()) return null_node(line);
      const int c = column();
      if (c > floor || (list_at_floor && c == floor && dash_entry())) return parse_here(depth, true);
      return null_node(line);
    }
    return parse_here(depth, compact);
  }

  // The node at the current character: a block list, a block mapping (a
  // key followed by ": "), or a flow collection or scalar alone on its line.
  std::uint32_t parse_here(int depth, bool compact) {
    const int c = column();
    if (dash_entry()) {
      if (!compact) syntax("a list cannot start on the line of its key: start it on the next line");
      return parse_block_list(c, depth);
    }
    const std::uint32_t node = parse_inline(depth, false);
    skip_blanks();
    if (block_colon()) {
      if (!compact)
        syntax("a mapping cannot start on the line of its key ('a: b: c'): nest it on the next line, or write a: {b: c}");
      return parse_block_map(c, node, depth);
    }
    if (!(ch() == '#' || blank_or_end(ch())))
      syntax("'" + printable_here() + "' after a value (quote a value that holds it)");
    return node;
  }

  std::uint32_t parse_block_list(int indent, int depth) {
    const int level = depth + 1;
    enter(level);
    const int first_line = line_;
    const size_t base = pending_.size();
    for (;;) {
      ++pos_;  // the '-'
      path_.push_back({0, (pending_.size() - base), true});
      pending_.push_back(parse_value(indent, false, level, true));
      path_.pop_back();
      skip_to_content(true);
      if (at_end() || at_document_marker() || column() < indent) break;
      if (column() > indent)
        syntax("indented deeper than the items of the list at line " + std::to_string(first_line) +
               " (a value cannot go on over several lines: write it on one line, or quote it)");
      if (!dash_entry()) break;
    }
    return finish_container(Kind::kSequence, first_line, base);
  }

  std::uint32_t parse_block_map(int indent, std::uint32_t key, int depth) {
    const int level = depth + 1;
    enter(level);
    const int first_line = int(doc_.nodes_[key].line);
    const size_t base = pending_.size();
    for (;;) {
      check_key(key);
      ++pos_;  // the ':'
      path_.push_back({key, 0, false});
      const std::uint32_t value = parse_value(indent, true, level, false);
      path_.pop_back();
      pending_.push_back(key);
      pending_.push_back(value);
      skip_to_content(true);
      if (at_end() || at_document_marker() || column() < indent) break;
      if (column() > indent)
        syntax("indented deeper than the keys of the mapping at line " + std::to_string(first_line) +
               " (a value cannot go on over several lines: write it on one line, or quote it)");
      if (dash_entry())
        syntax("a list item where a key of the mapping at line " + std::to_string(first_line) + " was expected");
      key = parse_inline(level, false);
      skip_blanks();
      if (!block_colon())
        syntax("expected 'key: value' in the mapping at line " + std::to_string(first_line));
    }
    return finish_container(Kind::kMap, first_line, base);
  }

  // A flow collection or a scalar; `flow`: inside [ ] or { }, where , [ ] { }
  // end a plain scalar.
  std::uint32_t parse_inline(int depth, bool flow) {
    const int c = ch();
    switch (c) {
      case '[': return parse_flow_list(depth);
      case '{': return parse_flow_map(depth);
      case '"': return parse_quoted('"');
      case '\'': return parse_quoted('\'');
      case '&':
      case '*': fail(line_, "anchors (&name) and aliases (*name) are not read: write the value out in full");
      case '!': fail(line_, "tags (!) are not read: write the value without one");
      case '|':
      case '>':
        fail(line_, "block scalars (| and >) are not read: write the text on one line, in quotes if it holds ': ' or ' #'");
      case '%':
      case '@':
      case '`': fail(line_, std::string("a value cannot start with '") + char(c) + "' (reserved in YAML): quote it");
      case ',':
        if (!flow) stray_comma();
        syntax("an empty item before ','");
      case ']':
      case '}': syntax(std::string("a '") + char(c) + "' without its opening bracket");
      default: break;
    }
    if (c == '?' && blank_or_end(ch(1)))
      fail(line_, "keys must be plain names, not lists or mappings ('? key' is not read)");
    if (c == ':' && (blank_or_end(ch(1)) || (flow && is_flow_indicator(ch(1)))))
      syntax("a ':' without a key before it");
    if (c == '-' && blank_or_end(ch(1))) syntax("a '- ' list item inside [ ] or { }: separate items with ','");
    return parse_plain(flow);
  }

  std::uint32_t parse_plain(bool flow) {
    const size_t start = pos_;
    size_t end = pos_;
    while (!at_end()) {
      const int c = ch();
      if (is_break(c)) break;
      if (c == ':' && (blank_or_end(ch(1)) || (flow && is_flow_indicator(ch(1))))) break;
      if (c == '#' && pos_ > start && is_blank(s_[pos_ - 1])) break;
      if (flow && is_flow_indicator(c)) break;
      ++pos_;
      if (!is_blank(c)) end = pos_;
    }
    pos_ = end;
    const std::string_view text = s_.substr(start, end - start);
    if (text == "~" || text == "null" || text == "Null" || text == "NULL") return null_node(line_);
    return doc_.add_scalar(text, std::uint32_t(line_));
  }

  // Blanks, line breaks and comments between the parts of [ ] and { }.
  void skip_flow_space(int open_line, char open) {
    skip_to_content(false);
    if (at_end()) syntax_at(open_line, std::string("the '") + open + "' is never closed");
  }

  // After an item of [ ] or { }: its closing bracket (true) or a ',' (skipped).
  bool closes_flow(char close, const char* item, int open_line) {
    if (ch() == close) return true;
    if (ch() != ',')
      syntax(std::string("expected ',' or '") + close + "' after " + item + " opened at line " +
             std::to_string(open_line) + " (a value cannot go on over several lines: quote it)");
    ++pos_;
    return false;
  }

  std::uint32_t parse_flow_list(int depth) {
    const int level = depth + 1;
    enter(level);
    const int open_line = line_;
    const size_t base = pending_.size();
    ++pos_;
    for (;;) {
      skip_flow_space(open_line, '[');
      if (ch() == ']') break;
      path_.push_back({0, pending_.size() - base, true});
      pending_.push_back(parse_inline(level, true));
      path_.pop_back();
      skip_flow_space(open_line, '[');
      if (ch() == ':') syntax("a 'key: value' inside [ ]: write it as {key: value}");
      if (closes_flow(']', "an item of the list", open_line)) break;
    }
    ++pos_;
    return finish_container(Kind::kSequence, open_line, base);
  }

  std::uint32_t parse_flow_map(int depth) {
    const int level = depth + 1;
    enter(level);
    const int open_line = line_;
    const size_t base = pending_.size();
    ++pos_;
    for (;;) {
      skip_flow_space(open_line, '{');
      if (ch() == '}') break;
      if (ch() == ',') syntax("an empty entry before ','");
      const std::uint32_t key = parse_inline(level, true);
      check_key(key);
      skip_flow_space(open_line, '{');
      // {a, b} (keys without values, read as nulls by YAML) is refused: it
      // is not how a scene is written, and its nulls would cost 16 bytes
      // for every 2 of text.
      if (ch() != ':') syntax("expected ':' after a key of the mapping opened at line " + std::to_string(open_line));
      ++pos_;
      path_.push_back({key, 0, false});
      skip_flow_space(open_line, '{');
      const std::uint32_t value =
          (ch() == ',' || ch() == '}') ? null_node(int(doc_.nodes_[key].line)) : parse_inline(level, true);
      path_.pop_back();
      skip_flow_space(open_line, '{');
      pending_.push_back(key);
      pending_.push_back(value);
      if (closes_flow('}', "an entry of the mapping", open_line)) break;
    }
    ++pos_;
    return finish_container(Kind::kMap, open_line, base);
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  // \xHH, \uHHHH, \UHHHHHHHH.
  std::uint32_t hex_escape(int digits) {
    std::uint32_t cp = 0;
    for (int i = 0; i < digits; ++i) {
      const int c = ch();
      int v = -1;
      if (c >= '0' && c <= '9') v = c - '0';
      if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
      if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
      if (v < 0) syntax("an escape needs " + std::to_string(digits) + " hexadecimal digits");
      cp = cp * 16 + std::uint32_t(v);
      ++pos_;
    }
    if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) syntax("an escape names no Unicode character");
    return cp;
  }

  // A line break inside quotes folds into one space, or into one newline
  // per blank line that follows it; blanks around the break are dropped.
  void fold_break(size_t keep) {
    scratch_.resize(keep);
    newline();
    int blank_lines = 0;
    for (;;) {
      skip_blanks();
      if (!is_break(ch())) break;
      newline();
      ++blank_lines;
    }
    if (blank_lines == 0) scratch_ += ' ';
    else scratch_.append(size_t(blank_lines), '\n');
  }

  std::uint32_t parse_quoted(char quote) {
    const int open_line = line_;
    scratch_.clear();
    size_t keep = 0;  // scratch_ without the blanks that end the current line
    ++pos_;
    for (;;) {
      if (at_end()) syntax_at(open_line, std::string("the ") + quote + " is never closed");
      const int c = ch();
      if (c == quote) {
        if (quote == '\'' && ch(1) == '\'') {  // '' is a quote inside single quotes
          scratch_ += '\'';
          keep = scratch_.size();
          pos_ += 2;
          continue;
        }
        ++pos_;
        break;
      }
      if (is_break(c)) {
        fold_break(keep);
        keep = scratch_.size();
        continue;
      }
      if (c == '\\' && quote == '"') {
        ++pos_;
        const int e = ch();
        if (e < 0) syntax_at(open_line, "the \" is never closed");
        if (is_break(e)) {  // an escaped line break joins the lines; blank lines after it are newlines
          newline();
          for (;;) {
            skip_blanks();
            if (!is_break(ch())) break;
            newline();
            scratch_ += '\n';
          }
          keep = scratch_.size();
          continue;
        }
        ++pos_;
        switch (e) {
          case '0': scratch_ += '\0'; break;
          case 'a': scratch_ += '\a'; break;
          case 'b': scratch_ += '\b'; break;
          case 't':
          case '\t': scratch_ += '\t'; break;
          case 'n': scratch_ += '\n'; break;
          case 'v': scratch_ += '\v'; break;
          case 'f': scratch_ += '\f'; break;
          case 'r': scratch_ += '\r'; break;
          case 'e': scratch_ += '\x1b'; break;
          case ' ': scratch_ += ' '; break;
          case '"': scratch_ += '"'; break;
          case '/': scratch_ += '/'; break;
          case '\\': scratch_ += '\\'; break;
          case 'N': append_utf8(scratch_, 0x85); break;
          case '_': append_utf8(scratch_, 0xA0); break;
          case 'L': append_utf8(scratch_, 0x2028); break;
          case 'P': append_utf8(scratch_, 0x2029); break;
          case 'x': append_utf8(scratch_, hex_escape(2)); break;
          case 'u': append_utf8(scratch_, hex_escape(4)); break;
          case 'U': append_utf8(scratch_, hex_escape(8)); break;
          default:
            syntax("an unknown escape '\\" + std::string(1, char(e)) + "' inside double quotes");
        }
        keep = scratch_.size();
        continue;
      }
      scratch_ += char(c);
      ++pos_;
      if (!is_blank(c)) keep = scratch_.size();
    }
    return doc_.add_scalar(scratch_, std::uint32_t(open_line));
  }

  std::string_view s_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t line_start_ = 0;
  const std::string& label_;
  YamlDocument& doc_;
  std::vector<std::uint32_t> pending_;  // children of the containers being read
  struct Step {
    std::uint32_t key;  // a mapping's key (its node), or
    size_t index;       // a list's item
    bool item;
  };
  std::vector<Step> path_;  // where the parser is, for messages
  std::string scratch_;                 // a quoted scalar being unescaped
};

namespace {

// A key path, built only for a message: "views[1].name".
struct PathStep {
  const PathStep* up;
  std::string_view key;  // a mapping's key, or
  size_t index;          // a list's item when key is empty and up is set
  bool item;
};

std::string path_name(const PathStep* step) {
  if (!step) return "";
  const std::string up = path_name(step->up);
  if (step->item) return (up.empty() ? "document" : up) + "[" + std::to_string(step->index) + "]";
  return up.empty() ? std::string(step->key) : up + "." + std::string(step->key);
}

// What a mapping must not hold though the syntax allows it: a key given
// twice (which one would win?) and a NUL inside a key or a string (a path
// would end there). Checked after parsing; the key path names it.
void check_tree(const YamlNode& node, const std::string& label, const PathStep* path,
                std::vector<std::uint32_t>& order) {
  if (node.is_scalar()) {
    if (node.scalar().find('\0') != std::string_view::npos) {
      const std::string where = path_name(path);
      throw InputError({label, node.line()}, where.empty() ? "document" : where, "contains a NUL character");
    }
    return;
  }
  if (node.is_sequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      const YamlNode item = node.item(i);
      if (item.is_null()) continue;
      const PathStep step{path, {}, i, true};
      check_tree(item, label, &step, order);
    }
    return;
  }
  if (!node.is_map()) return;
  // Keys sorted by text, then position: a run of equal keys is a duplicate,
  // reported at its earliest second occurrence.
  const size_t n = node.size();
  std::vector<std::string_view> keys(n);
  for (size_t i = 0; i < n; ++i) keys[i] = node.key(i).scalar();
  order.resize(n);
  for (size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  size_t repeat = n, first = n;
  for (size_t i = 1; i < n; ++i) {
    const bool second_of_run = keys[order[i]] == keys[order[i - 1]] && (i < 2 || keys[order[i - 2]] != keys[order[i]]);
    if (second_of_run && order[i] < repeat) {
      repeat = order[i];
      first = order[i - 1];
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const PathStep step{path, keys[i], 0, false};
    if (keys[i].find('\0') != std::string_view::npos)
      throw InputError({label, node.key(i).line()}, path_name(&step), "the key contains a NUL character");
    if (i == repeat)
      throw InputError({label, node.key(i).line()}, path_name(&step),
                       "given twice in one mapping (first at line " + std::to_string(node.key(first).line()) + ")");
    check_tree(node.value(i), label, &step, order);
  }
}

// Whether `text` reads back as the same string when written plain.
bool plain_safe(std::string_view text) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") return false;
  if (std::string_view(",[]{}#&*!|>'\"%@` \t").find(text.front()) != std::string_view::npos) return false;
  // - ? : start a plain scalar only when a non-blank follows ("-50").
  if (std::string_view("-?:").find(text.front()) != std::string_view::npos && (text.size() == 1 || text[1] == ' '))
    return false;
  if (text.back() == ' ' || text.back() == '\t' || text.back() == ':') return false;
  // A document marker, or a byte-order mark, at the start of a line.
  if (text.substr(0, 3) == "---" || text.substr(0, 3) == "..." || text.substr(0, 3) == "\xEF\xBB\xBF") return false;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || std::string_view(",[]{}").find(char(c)) != std::string_view::npos) return false;
    if (c == ':' && i + 1 < text.size() && text[i + 1] == ' ') return false;
    if (c == '#' && i > 0 && text[i - 1] == ' ') return false;
  }
  return true;
}

}  // namespace

YamlNode YamlDocument::parse(std::string_view text, const std::string& label) {
  // 512 MiB: a scalar unescaped (\L, 2 bytes, is 3) then still fits the
  // nodes' 30-bit sizes.
  if (text.size() >= (std::size_t(1) << 29))
    throw InputError({label, 0}, "", "larger than 512 MiB: not read as YAML");
  auto doc = std::make_shared<YamlDocument>();
  // Nodes and children allocated once, not doubled as they fill: nearly
  // every node starts after one of , : [ { or a line break, which makes
  // this about their number (a block mapping shares its start with its
  // first key; growth by a quarter covers the rest).
  size_t estimate = 2;
  for (const char c : text) estimate += c == ',' || c == ':' || c == '[' || c == '{' || c == '\n';
  doc->nodes_.reserve(estimate);
  doc->children_.reserve(estimate);
  YamlParser(text, label, *doc).parse_document();
  // Comments and quoted text make the estimate high: the extra given back.
  if (doc->nodes_.capacity() > doc->nodes_.size() + doc->nodes_.size() / 2) doc->nodes_.shrink_to_fit();
  if (doc->children_.capacity() > doc->children_.size() + doc->children_.size() / 2) doc->children_.shrink_to_fit();
  if (doc->text_.capacity() > doc->text_.size() + doc->text_.size() / 2) doc->text_.shrink_to_fit();
  const YamlNode root(doc, doc->root_);
  std::vector<std::uint32_t> order;
  check_tree(root, label, nullptr, order);
  return root;
}

std::string flow_text(const YamlNode& node) {
  switch (node.kind()) {
    case Kind::kNull: return "~";
    case Kind::kScalar: {
      const std::string_view s = node.scalar();
      if (plain_safe(s)) return std::string(s);
      std::string out = "\"";
      for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
          out += '\\';
          out += ch;
        } else if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c));
          out += buf;
        } else {
          out += ch;
        }
      }
      return out + "\"";
    }
    case Kind::kSequence: {
      std::string out = "[";
      for (size_t i = 0; i < node.size(); ++i) out += (i ? ", " : "") + flow_text(node.item(i));
      return out + "]";
    }
    case Kind::kMap: {
      std::string out = "{";
      for (size_t i = 0; i < node.size(); ++i)
        out += (i ? ", " : "") + flow_text(node.key(i)) + ": " + flow_text(node.value(i));
      return out + "}";
    }
  }
  return "";
}

}  // namespace brownout::tools
