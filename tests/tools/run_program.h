#pragma once
// Runs the brownout program from the repository root and captures its exit
// code and output, for command-line tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace brownout::testing {

struct ProgramResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline ProgramResult run_brownout(const std::string& args) {
  const std::string command = std::string("cd '") + BROWNOUT_TEST_SOURCE_DIR + "' && '" +
                              BROWNOUT_PROGRAM + "' " + args + " 2>&1";
  ProgramResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// An empty (not yet created) folder under the build's `group` folder.
inline std::filesystem::path fresh_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / group / name;
  std::filesystem::remove_all(p);
  return p;
}

// A file's bytes.
inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace brownout::testing
