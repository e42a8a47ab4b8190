#include "tools/cli/cli_args.h"

#include <charconv>
#include <cmath>

#include "common/error.h"

namespace brownout::tools {

std::optional<std::string> CliArgs::option(const std::string& name) const {
  const auto it = options.find(name);
  if (it == options.end()) return std::nullopt;
  return it->second;
}

std::optional<long> CliArgs::integer_option(const std::string& name, long lo, long hi) const {
  const auto text = option(name);
  if (!text) return std::nullopt;
  long v = 0;
  const char* end = text->data() + text->size();
  auto [ptr, err] = std::from_chars(text->data(), end, v);
  if (err != std::errc() || ptr != end || v < lo || v > hi)
    throw InputError("command line: " + name + ": must be a whole number in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "] (got '" + *text + "')");
  return v;
}

std::optional<double> CliArgs::number_option(const std::string& name) const {
  const auto text = option(name);
  if (!text) return std::nullopt;
  double v = 0;
  const char* end = text->data() + text->size();
  auto [ptr, err] = std::from_chars(text->data(), end, v);
  if (err != std::errc() || ptr != end || !std::isfinite(v))
    throw InputError("command line: " + name + ": must be a number (got '" + *text + "')");
  return v;
}

CliArgs parse_cli(int argc, char** argv, int first, const std::set<std::string>& valued,
                  const std::set<std::string>& flags, const std::string& command) {
  CliArgs args;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      std::string name = a, value;
      const auto eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      if (valued.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argc)
            throw InputError("command line: " + name + ": needs a value (see brownout " +
                             command + " --help)");
          value = argv[++i];
        }
        args.options[name] = value;
      } else if (flags.count(name) && !inline_value) {
        args.flags.insert(name);
      } else {
        throw InputError("command line: unknown option '" + a + "' for brownout " + command +
                         " (see brownout " + command + " --help)");
      }
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

}  // namespace brownout::tools
