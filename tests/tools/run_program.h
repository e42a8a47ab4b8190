#pragma once
// Runs the brownout program from the repository root and captures its exit
// code and output, for command-line tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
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

}  // namespace brownout::testing
