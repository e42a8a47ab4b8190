#pragma once
// Command-line arguments of one subcommand: positionals, --key value
// options and --flags. Anything unknown is a usage error (exit 2).

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace brownout::tools {

struct CliArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::set<std::string> flags;

  std::optional<std::string> option(const std::string& name) const;
  bool flag(const std::string& name) const { return flags.count(name) > 0; }
  // A whole number option within [lo, hi]; throws a usage error naming it.
  std::optional<long> integer_option(const std::string& name, long lo, long hi) const;
  std::optional<double> number_option(const std::string& name) const;
};

// Parses argv[first..argc). `valued` options take the next argument;
// `flags` stand alone. Throws InputError("usage: ...") on anything else.
CliArgs parse_cli(int argc, char** argv, int first, const std::set<std::string>& valued,
                  const std::set<std::string>& flags, const std::string& command);

}  // namespace brownout::tools
