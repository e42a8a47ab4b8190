#include "tools/scene/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "render/input_file.h"

namespace brownout::tools {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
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

std::string too_many_rows(size_t lines, size_t columns, size_t max_rows) {
  return "has " + std::to_string(lines) + " lines; at most " + std::to_string(max_rows) +
         " rows are read (they would need about " + std::to_string((lines * (columns * 8 + 4)) >> 20) +
         " MiB)";
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path, const std::vector<std::string>& required,
                        const std::vector<std::string>& optional, size_t max_rows) {
  if (const std::string why = render::unreadable_reason(path); !why.empty())
    throw InputError({path.string(), 0}, "", why);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  // The text is held whole while parsing: a file beyond the cap is refused
  // before it is read.
  if (!ec && size > kMaxCsvBytes)
    throw InputError({path.string(), 0}, "",
                     "larger than " + std::to_string(kMaxCsvBytes >> 20) + " MiB (" +
                         std::to_string(size >> 20) + " MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string(), 0}, "", "cannot open for reading");
  // Lines counted in chunks first: a table with too many rows is refused
  // before its text is held (20 million rows are 700 MB of text).
  {
    std::vector<char> chunk(1 << 20);
    size_t lines = 0;
    char previous = 0;
    while (in.read(chunk.data(), std::streamsize(chunk.size())) || in.gcount() > 0) {
      const size_t n = size_t(in.gcount());
      for (size_t i = 0; i < n; ++i) {
        const char c = chunk[i];
        lines += c == '\n' ? previous != '\r' : c == '\r';
        previous = c;
      }
    }
    if (lines > max_rows + 1)
      throw InputError({path.string(), 0}, "", too_many_rows(lines, required.size() + optional.size(), max_rows));
    in.clear();
    in.seekg(0);
  }
  std::string text(ec ? 0 : size_t(size), '\0');
  if (!ec && !in.read(text.data(), std::streamsize(text.size())))
    throw InputError({path.string(), 0}, "", "cannot read the whole file");
  if (ec) {
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  return parse(text, path.string(), required, optional, max_rows);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& file,
                         const std::vector<std::string>& required,
                         const std::vector<std::string>& optional, size_t max_rows) {
  CsvTable t;
  t.file_ = file;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the
  // first column's name.
  size_t at = text.compare(0, 3, "\xef\xbb\xbf") == 0 ? 3 : 0;
  // Rows are counted before anything is stored, so a huge table is refused
  // with its size, not after memory runs out. Line ends: LF, CRLF or CR.
  size_t lines = 0;
  for (size_t i = at; i < text.size(); ++i)
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++lines;
  if (lines > max_rows + 1)
    throw InputError({file, 0}, "", too_many_rows(lines, required.size() + optional.size(), max_rows));
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (at < text.size()) {
    const size_t stop = text.find_first_of("\r\n", at);
    line = text.substr(at, stop == std::string::npos ? std::string::npos : stop - at);
    at = stop == std::string::npos ? text.size() : stop + ((text[stop] == '\r' && stop + 1 < text.size() && text[stop + 1] == '\n') ? 2 : 1);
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
      t.values_.reserve(lines * t.columns_.size());
      t.lines_.reserve(lines);
      continue;
    }
    const size_t row = t.rows();
    const std::string where = "row " + std::to_string(row + 1);
    if (cells.size() != t.columns_.size())
      throw InputError({file, line_number}, where,
                       "has " + std::to_string(cells.size()) + " fields, the header has " +
                           std::to_string(t.columns_.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      const char* end = cell.data() + cell.size();
      double value = 0;
      auto [ptr, err] = std::from_chars(cell.data(), end, value);
      if (cell.empty() || err != std::errc() || ptr != end)
        throw InputError({file, line_number}, where + ": " + t.columns_[c],
                         "not a number ('" + cell + "')");
      if (!std::isfinite(value))
        throw InputError({file, line_number}, where + ": " + t.columns_[c],
                         "must be finite (got " + cell + ")");
      t.values_.push_back(value);
    }
    t.lines_.push_back(line_number);
  }
  if (!have_header) throw InputError({file, 0}, "", "the file is empty (no header row)");
  t.values_.shrink_to_fit();
  return t;
}

int CsvTable::column_index(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  return it == columns_.end() ? -1 : int(it - columns_.begin());
}

double CsvTable::at(size_t row, const std::string& name) const {
  return values_[row * columns_.size() + size_t(column_index(name))];
}

void CsvTable::fail(size_t row, const std::string& column, const std::string& what) const {
  throw InputError(loc(row), "row " + std::to_string(row + 1) + ": " + column, what);
}

}  // namespace brownout::tools
