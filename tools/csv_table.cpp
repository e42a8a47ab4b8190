#include "tools/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace brownout::tools {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path, const std::vector<std::string>& required,
                        const std::vector<std::string>& optional) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError({path.string(), 0}, "",
                     std::filesystem::exists(path, ec) ? "not a regular file" : "file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string(), 0}, "", "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string(), required, optional);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& file,
                         const std::vector<std::string>& required,
                         const std::vector<std::string>& optional) {
  CsvTable t;
  t.file_ = file;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = split(line);
    if (!have_header) {
      // Header: names only from the two lists, each once, all required ones.
      for (const std::string& name : cells) {
        if (std::find(required.begin(), required.end(), name) == required.end() &&
            std::find(optional.begin(), optional.end(), name) == optional.end())
          throw InputError({file, line_number}, "header",
                           "unknown column '" + name + "'");
        if (std::find(t.columns_.begin(), t.columns_.end(), name) != t.columns_.end())
          throw InputError({file, line_number}, "header", "column '" + name + "' appears twice");
        t.columns_.push_back(name);
      }
      for (const std::string& name : required)
        if (std::find(t.columns_.begin(), t.columns_.end(), name) == t.columns_.end())
          throw InputError({file, line_number}, "header", "missing column '" + name + "'");
      have_header = true;
      t.header_line_ = line_number;
      continue;
    }
    const size_t row = t.values_.size();
    const std::string where = "row " + std::to_string(row + 1);
    if (cells.size() != t.columns_.size())
      throw InputError({file, line_number}, where,
                       "has " + std::to_string(cells.size()) + " fields, the header has " +
                           std::to_string(t.columns_.size()));
    std::vector<double> values(cells.size());
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      const char* end = cell.data() + cell.size();
      auto [ptr, err] = std::from_chars(cell.data(), end, values[c]);
      if (cell.empty() || err != std::errc() || ptr != end)
        throw InputError({file, line_number}, where + ": " + t.columns_[c],
                         "not a number ('" + cell + "')");
      if (!std::isfinite(values[c]))
        throw InputError({file, line_number}, where + ": " + t.columns_[c],
                         "must be finite (got " + cell + ")");
    }
    t.values_.push_back(std::move(values));
    t.lines_.push_back(line_number);
  }
  if (!have_header) throw InputError({file, 0}, "", "the file is empty (no header row)");
  return t;
}

int CsvTable::column_index(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  return it == columns_.end() ? -1 : int(it - columns_.begin());
}

double CsvTable::at(size_t row, const std::string& name) const {
  return values_[row][size_t(column_index(name))];
}

void CsvTable::fail(size_t row, const std::string& column, const std::string& what) const {
  throw InputError(loc(row), "row " + std::to_string(row + 1) + ": " + column, what);
}

}  // namespace brownout::tools
