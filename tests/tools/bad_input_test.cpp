// The bad-input corpus (tests/bad_inputs/cases.txt): each case must exit
// with code 2, name the file (and line, key or row where there is one) and
// leave no output behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_program.h"

namespace brownout {
namespace {

namespace fs = std::filesystem;

struct BadInputCase {
  std::string name, args;
  std::vector<std::string> expected;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<BadInputCase> load_cases() {
  std::vector<BadInputCase> cases;
  std::ifstream in(BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs/cases.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, '|')) fields.push_back(trim(f));
    if (fields.size() != 3) continue;
    BadInputCase c{fields[0], fields[1], {}};
    std::stringstream e(fields[2]);
    while (std::getline(e, f, ';'))
      if (!trim(f).empty()) c.expected.push_back(trim(f));
    cases.push_back(c);
  }
  return cases;
}

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, ExitsTwoNamingTheProblemAndWritesNothing) {
  const BadInputCase& c = GetParam();
  const fs::path out = fs::path(BROWNOUT_TEST_BINARY_DIR) / "bad-input-out" / c.name;
  fs::remove_all(out);
  std::string args = c.args;
  if (const auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, out.string());
  const testing::ProgramResult r = testing::run_brownout(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& e : c.expected)
    EXPECT_NE(r.output.find(e), std::string::npos) << "missing '" << e << "' in: " << r.output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "output left in " << out;
}

TEST(BadInputCorpus, HasAtLeastFortyCases) { EXPECT_GE(load_cases().size(), 40u); }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace brownout
