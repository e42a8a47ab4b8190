#pragma once
// Error types shared by every layer. Errors are raised where input enters and
// caught once in main, which maps them to exit codes (docs/errors.md).

#include <sstream>
#include <stdexcept>
#include <string>

namespace brownout {

// Where a value came from: a file and, when known, a line (1-based) or row.
struct FileLoc {
  std::string file;
  int line = 0;  // 0: unknown / whole file
};

// Bad input from the user: a scene, CSV or mesh that cannot be used. Exit 2.
// The message reads "file:line: key: what is wrong".
class InputError : public std::runtime_error {
 public:
  InputError(const FileLoc& loc, const std::string& key, const std::string& what)
      : std::runtime_error(printable(format(loc, key, what))) {}
  explicit InputError(const std::string& message) : std::runtime_error(printable(message)) {}

  // The message as one visible line: control characters (a NUL, a CR from
  // an old Mac file, an escape) and the invisible byte-order mark are
  // written as escapes, so what the user sees is what the file holds.
  static std::string printable(const std::string& text) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c == 0xef && text.compare(i, 3, "\xef\xbb\xbf") == 0) {
        out += "\\ufeff";
        i += 2;
      } else if (c == '\0') {
        out += "\\0";
      } else if (c == '\r') {
        out += "\\r";
      } else if (c == '\n') {
        out += "\\n";
      } else if (c == '\t') {
        out += "\\t";
      } else if (c < 0x20 || c == 0x7f) {
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 15];
      } else {
        out += char(c);
      }
    }
    return out;
  }

  static std::string format(const FileLoc& loc, const std::string& key, const std::string& what) {
    std::ostringstream out;
    out << loc.file;
    if (loc.line > 0) out << ':' << loc.line;
    if (!loc.file.empty()) out << ": ";
    if (!key.empty()) out << key << ": ";
    out << what;
    return out.str();
  }
};

// The machine cannot do what was asked (no GL context, ffmpeg missing,
// a driver error). Exit 3.
class SystemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace brownout
