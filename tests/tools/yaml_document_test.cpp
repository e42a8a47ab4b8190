// The YAML reader (tools/scene/yaml_document.h): against yaml-cpp on every YAML
// file of the repository, its subset feature by feature, what it refuses and
// where, and the memory a document holds.
#include "tools/scene/yaml_document.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.h"

namespace brownout::tools {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first difference between our tree and yaml-cpp's, or "".
std::string difference(const YamlNode& mine, const YAML::Node& theirs, const std::string& path) {
  const int their_line = theirs.Mark().line + 1;
  if (theirs.IsNull()) return mine.is_null() ? "" : path + ": yaml-cpp reads a null";
  if (mine.line() != their_line)
    return path + ": at line " + std::to_string(mine.line()) + ", yaml-cpp says " + std::to_string(their_line);
  if (theirs.IsScalar()) {
    if (!mine.is_scalar()) return path + ": yaml-cpp reads a scalar";
    return mine.scalar() == theirs.Scalar() ? ""
                                             : path + ": '" + std::string(mine.scalar()) + "', yaml-cpp '" +
                                                   theirs.Scalar() + "'";
  }
  if (theirs.IsSequence()) {
    if (!mine.is_sequence() || mine.size() != theirs.size()) return path + ": yaml-cpp reads a list of " + std::to_string(theirs.size());
    for (size_t i = 0; i < mine.size(); ++i)
      if (std::string d = difference(mine.item(i), theirs[i], path + "[" + std::to_string(i) + "]"); !d.empty())
        return d;
    return "";
  }
  if (!mine.is_map() || mine.size() != theirs.size()) return path + ": yaml-cpp reads a mapping of " + std::to_string(theirs.size());
  size_t i = 0;
  for (const auto& kv : theirs) {
    const std::string name = path + "." + kv.first.Scalar();
    if (mine.key(i).scalar() != kv.first.Scalar()) return name + ": key '" + std::string(mine.key(i).scalar()) + "'";
    if (std::string d = difference(mine.value(i), kv.second, name); !d.empty()) return d;
    ++i;
  }
  return "";
}

std::string error_of(const std::string& text) {
  try {
    YamlDocument::parse(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

YamlNode parse(const std::string& text) { return YamlDocument::parse(text, "t.yaml"); }

// Every scene, aircraft, ground-cover, sweep and golden file the project
// ships or tests with reads as yaml-cpp reads it: the same tree, the same
// text and the same line for every value. The bad-input corpus is compared
// where both accept a file (it holds what we refuse on purpose).
TEST(YamlDocument, ReadsEveryYamlFileOfTheRepositoryAsYamlCppDoes) {
  size_t compared = 0, bad_inputs_compared = 0;
  const fs::path root = BROWNOUT_TEST_SOURCE_DIR;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    std::error_code ec;
    if (it->is_directory(ec) && (name == ".git" || name.rfind("build", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!fs::is_regular_file(p, ec) || (p.extension() != ".yaml" && p.extension() != ".yml")) continue;
    const bool bad_input = p.parent_path().filename() == "bad_inputs";
    const std::string text = read_text(p);
    YamlNode mine;
    try {
      mine = YamlDocument::parse(text, p.string());
    } catch (const InputError& e) {
      EXPECT_TRUE(bad_input) << e.what();
      continue;
    }
    YAML::Node theirs;
    try {
      theirs = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      ADD_FAILURE() << p << ": we read it, yaml-cpp does not: " << e.what();
      continue;
    }
    EXPECT_EQ(difference(mine, theirs, p.lexically_relative(root).string()), "");
    ++(bad_input ? bad_inputs_compared : compared);
  }
  std::printf("compared %zu files, and %zu of the bad-input corpus\n", compared, bad_inputs_compared);
  EXPECT_GE(compared, 30u);
  EXPECT_GE(bad_inputs_compared, 100u);
}

TEST(YamlDocument, BlockAndFlowCollectionsQuotesAndComments) {
  const YamlNode doc = parse(
      "# a scene\n"
      "image: {width: 64, height: 36}   # flow\n"
      "views:\n"
      "- name: chase\n"
      "  distance: 45 m\n"
      "- {name: 'it''s', note: \"a\\tb \\u00e9\"}\n"
      "list: [1, -2.5e3, \"x, y\",\n"
      "       [nested], {k: v},  # comment inside\n"
      "      ]\n"
      "empty:\n"
      "tilde: ~\n"
      "text: a, b [c] {d} # e\n"
      "url: http://x:80/y\n");
  ASSERT_TRUE(doc.is_map());
  EXPECT_EQ(doc.get("image").get("height").scalar(), "36");
  const YamlNode views = doc.get("views");
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views.item(0).get("distance").scalar(), "45 m");
  EXPECT_EQ(views.item(0).line(), 4);
  EXPECT_EQ(views.item(1).get("name").scalar(), "it's");
  EXPECT_EQ(views.item(1).get("note").scalar(), "a\tb \xC3\xA9");
  const YamlNode list = doc.get("list");
  ASSERT_EQ(list.size(), 5u);  // a trailing comma ends a flow list
  EXPECT_EQ(list.item(1).scalar(), "-2.5e3");
  EXPECT_EQ(list.item(2).scalar(), "x, y");
  EXPECT_EQ(list.item(3).item(0).scalar(), "nested");
  EXPECT_EQ(list.item(4).get("k").scalar(), "v");
  EXPECT_EQ(list.item(4).line(), 8);
  EXPECT_TRUE(doc.get("empty").is_null());
  EXPECT_TRUE(doc.get("empty"));  // present, with a null value
  EXPECT_TRUE(doc.get("tilde").is_null());
  EXPECT_FALSE(doc.get("missing"));
  EXPECT_EQ(doc.get("text").scalar(), "a, b [c] {d}");
  EXPECT_EQ(doc.get("url").scalar(), "http://x:80/y");
}

TEST(YamlDocument, QuotedTextFoldsLinesAndDocumentMarkersLineEndsAndAByteOrderMarkAreRead) {
  EXPECT_EQ(parse("a: \"one\n   two\n\n   three\"\n").get("a").scalar(), "one two\nthree");
  EXPECT_EQ(parse("a: 'x  \n  y'\n").get("a").scalar(), "x y");
  EXPECT_EQ(parse("a: \"join\\\n   ed\"\n").get("a").scalar(), "joined");
  // An escaped break keeps the blanks before it; blank lines after it are newlines.
  EXPECT_EQ(parse("a: \"a  \\\n\n  b\"\n").get("a").scalar(), "a  \nb");
  EXPECT_TRUE(parse("...\n").is_null());
  EXPECT_EQ(parse("a: {b:\n  }\n").get("a").get("b").line(), 1);  // a null names its key's line
  EXPECT_EQ(parse("---\na: 1\n...\n# after\n").get("a").scalar(), "1");
  EXPECT_EQ(parse("--- {a: 1}\n").get("a").scalar(), "1");
  EXPECT_EQ(parse("a: 1\r\nb:\r\n  - 2\r\n").get("b").item(0).scalar(), "2");
  EXPECT_EQ(parse("\xEF\xBB\xBF" "a: 1\n").get("a").line(), 1);
  EXPECT_TRUE(parse("# only a comment\n").is_null());
  EXPECT_TRUE(parse("").is_null());
  // A list under a key may sit at the key's own indentation.
  EXPECT_EQ(parse("k:\n- a\n- b\nn: 1\n").get("k").size(), 2u);
  // Compact nesting in list items.
  EXPECT_EQ(parse("- - a\n  - b\n- c\n").item(0).item(1).scalar(), "b");
}

TEST(YamlDocument, WhatItDoesNotReadIsRefusedWithItsLine) {
  EXPECT_EQ(error_of("a: 1\nb: &x {k: 1}\n"),
            "t.yaml:2: b: anchors (&name) and aliases (*name) are not read: write the value out in full");
  EXPECT_EQ(error_of("a: [*x]\n"), "t.yaml:1: a[0]: anchors (&name) and aliases (*name) are not read: write the value out in full");
  EXPECT_NE(error_of("a: !!str 1\n").find("t.yaml:1: a: tags (!)"), std::string::npos);
  EXPECT_NE(error_of("a:\n  b: |\n    text\n").find("t.yaml:2: a.b: block scalars"), std::string::npos);
  EXPECT_NE(error_of("x: 1\n? [a]\n: 2\n").find("t.yaml:2: keys must be plain names"), std::string::npos);
  EXPECT_NE(error_of("[a, b]: 2\n").find("t.yaml:1: keys must be plain names"), std::string::npos);
  EXPECT_NE(error_of("a: 1\nnull: 2\n").find("t.yaml:2: a null key"), std::string::npos);
  EXPECT_NE(error_of("a: {~: 2}\n").find("t.yaml:1: a: a null key"), std::string::npos);
  EXPECT_NE(error_of("%YAML 1.2\n---\na: 1\n").find("t.yaml:1: directives"), std::string::npos);
  EXPECT_NE(error_of("a:\n\tb: 1\n").find("t.yaml:2: a: YAML syntax error: a tab in the indentation"), std::string::npos);
  EXPECT_NE(error_of("a: one\n  two\n").find("t.yaml:2: YAML syntax error: indented deeper than the keys"),
            std::string::npos);
  EXPECT_NE(error_of("a: b: c\n").find("t.yaml:1: a: YAML syntax error: a mapping cannot start on the line of its key"),
            std::string::npos);
  EXPECT_NE(error_of("a: - b\n").find("t.yaml:1: a: YAML syntax error: a list cannot start"), std::string::npos);
  EXPECT_NE(error_of("a: 1\n- b\n").find("t.yaml:2: YAML syntax error: a list item where a key"), std::string::npos);
  EXPECT_NE(error_of("a:\n  b: [1, 2\n  c: 3\n").find("YAML syntax error: expected ',' or ']'"), std::string::npos);
  EXPECT_NE(error_of("a: [1, 2\n").find("t.yaml:1: a: YAML syntax error: the '[' is never closed"), std::string::npos);
  EXPECT_NE(error_of("a: \"open\n").find("t.yaml:1: a: YAML syntax error: the \" is never closed"), std::string::npos);
  EXPECT_NE(error_of("a: \"\\q\"\n").find("unknown escape '\\q'"), std::string::npos);
  EXPECT_NE(error_of("a: [1,, 2]\n").find("an empty item before ','"), std::string::npos);
  EXPECT_NE(error_of("a: {b, c: 1}\n").find("expected ':' after a key"), std::string::npos);
  EXPECT_NE(error_of("a: \"x\" y\n").find("'y' after a value"), std::string::npos);
  EXPECT_EQ(error_of("a: 1\n---\nb: 2\n"),
            "t.yaml:2: holds more than one YAML document (separated by ---); a scene is one document");
  EXPECT_EQ(error_of("a: 1\n...\nb: 2\n"),
            "t.yaml:3: holds more than one YAML document (separated by ---); a scene is one document");
}

TEST(YamlDocument, KeysTwiceAndNulBytesAreRefusedByTheirKeyPath) {
  EXPECT_EQ(error_of("a: 1\nb:\n  c: 1\n  d: 2\n  c: 3\n"), "t.yaml:5: b.c: given twice in one mapping (first at line 3)");
  EXPECT_EQ(error_of("l:\n- {k: 1, j: 2, k: 3}\n"), "t.yaml:2: l[0].k: given twice in one mapping (first at line 2)");
  // The earliest repeat is named, whichever key sorts first.
  EXPECT_EQ(error_of("z: 1\na: 1\nz: 2\na: 2\n"), "t.yaml:3: z: given twice in one mapping (first at line 1)");
  EXPECT_NE(error_of("a: \"x\\0y\"\n").find("t.yaml:1: a: contains a NUL character"), std::string::npos);
  EXPECT_NE(error_of(std::string("a\0b: 1\n", 7)).find("the key contains a NUL character"), std::string::npos);
}

TEST(YamlDocument, NestingIsBoundedBeforeTheStackIs) {
  std::string deep;
  for (int i = 0; i < YamlDocument::kMaxDepth; ++i) deep += "[";
  for (int i = 0; i < YamlDocument::kMaxDepth; ++i) deep += "]";
  EXPECT_EQ(error_of(deep), "");
  EXPECT_EQ(error_of("[" + deep + "]"), "t.yaml:1: nesting too deep (more than 64 levels)");
  std::string block;
  for (int i = 0; i <= YamlDocument::kMaxDepth; ++i) block += std::string(size_t(i), ' ') + "k:\n";
  block += std::string(YamlDocument::kMaxDepth + 1, ' ') + "k: 1\n";
  EXPECT_NE(error_of(block).find("nesting too deep"), std::string::npos);
  // A million open brackets: refused at the 65th, not a stack overflow.
  EXPECT_NE(error_of(std::string(1'000'000, '[')).find("nesting too deep"), std::string::npos);
}

TEST(YamlDocument, FlowTextReadsBackAsTheSameValue) {
  const YamlNode doc = parse("v: [0, 0, -50, 'a, b', '', '~', {k: \"x: y\"}, ' lead', \"q\\\"\"]\n");
  const std::string flow = flow_text(doc.get("v"));
  EXPECT_EQ(flow, "[0, 0, -50, \"a, b\", \"\", \"~\", {k: \"x: y\"}, \" lead\", q\"]");
  const YamlNode again = parse("v: " + flow + "\n");
  ASSERT_EQ(again.get("v").size(), doc.get("v").size());
  for (size_t i = 0; i < doc.get("v").size(); ++i)
    EXPECT_EQ(flow_text(again.get("v").item(i)), flow_text(doc.get("v").item(i)));
  // What the fuzzer found: text that reads as a document marker or a
  // byte-order mark at the start of a line is quoted.
  EXPECT_EQ(flow_text(parse(" ---\n")), "\"---\"");
  EXPECT_EQ(flow_text(parse(" ...\n")), "\"...\"");
  EXPECT_EQ(flow_text(parse("\xEF\xBB\xBF\xEF\xBB\xBF")), "\"\xEF\xBB\xBF\"");
}

// yaml-cpp held about 600 bytes a value, 150-300 times the text of a list of
// small numbers. The document holds 12 bytes a node, 4 a child and the text
// of its scalars: about 8.5 times the text for one-digit numbers in a flow
// list, the densest YAML there is.
TEST(YamlDocument, ADocumentHoldsASmallMultipleOfItsText) {
  struct Case {
    const char* what;
    std::string text;
    double at_most;  // bytes held per byte of text
  };
  std::string flow = "[", block, keyframes = "keyframes:\n";
  for (int i = 0; i < 500'000; ++i) flow += "1,";
  flow += "1]";
  for (int i = 0; i < 500'000; ++i) block += "- 1\n";
  for (int i = 0; i < 50'000; ++i)
    keyframes += "  - {t: " + std::to_string(i) + ".5, position: [12.5, -40.25, 30], heading_deg: 90}\n";
  for (const Case& c : {Case{"flow list of one-digit numbers", flow, 9.0},
                        Case{"block list of one-digit numbers", block, 5.0},
                        Case{"keyframes", keyframes, 4.0}}) {
    const YamlNode doc = YamlDocument::parse(c.text, "t.yaml");
    const double ratio = double(doc.document()->bytes()) / double(c.text.size());
    EXPECT_LE(ratio, c.at_most) << c.what;
    EXPECT_GT(ratio, 0.5) << c.what;  // the values are all there
    std::printf("%s: %zu bytes of text, %zu held (%.2f times)\n", c.what, c.text.size(), doc.document()->bytes(), ratio);
  }
}

long status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return -1;
}

// The peak while parsing, not only what is kept: the process's peak
// resident size (reset through /proc/self/clear_refs) over 8 MB of the
// densest text. Without a sanitizer, which keeps freed memory.
TEST(YamlDocument, ParsingPeaksAtASmallMultipleOfItsText) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine";
#endif
#endif
  std::string flow = "[";
  for (int i = 0; i < 4'000'000; ++i) flow += "1,";
  flow += "1]";
  {
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5";
    if (!reset.flush()) GTEST_SKIP() << "cannot reset the peak resident size here";
  }
  const long before = status_kib("VmRSS:");
  const YamlNode doc = YamlDocument::parse(flow, "t.yaml");
  const long peak = status_kib("VmHWM:");
  ASSERT_GT(before, 0);
  const double ratio = double(peak - before) * 1024.0 / double(flow.size());
  std::printf("peak %.1f MiB over %.1f MiB of text: %.2f times\n", double(peak - before) / 1024.0,
              double(flow.size()) / 1048576.0, ratio);
  EXPECT_EQ(doc.size(), 4'000'001u);
  EXPECT_LE(ratio, 13.0);
}

}  // namespace
}  // namespace brownout::tools
