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
      : std::runtime_error(format(loc, key, what)) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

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
