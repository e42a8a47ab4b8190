#pragma once
// A numeric CSV table with a header row. Every cell is a finite number;
// errors name the file, the line, the row and the column.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/error.h"

namespace brownout::tools {

// Largest table read: 10 million rows (a cluster budget's worth; held as
// 8 bytes a value), from at most 2 GiB of text.
inline constexpr size_t kMaxCsvRows = 10'000'000;
inline constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t(2) << 30;

class CsvTable {
 public:
  // Reads `path`. `required` columns must all be present; `optional` ones
  // may be; any other column is an error. Blank lines are skipped.
  // At most `max_rows` data rows (counted before they are stored).
  static CsvTable read(const std::filesystem::path& path, const std::vector<std::string>& required,
                       const std::vector<std::string>& optional = {}, size_t max_rows = kMaxCsvRows);
  // The same from text already in memory (fuzzing, tests); `file` labels errors.
  static CsvTable parse(const std::string& text, const std::string& file,
                        const std::vector<std::string>& required,
                        const std::vector<std::string>& optional = {}, size_t max_rows = kMaxCsvRows);

  size_t rows() const { return lines_.size(); }
  const std::string& file() const { return file_; }
  int header_line() const { return header_line_; }
  bool has_column(const std::string& name) const { return column_index(name) >= 0; }
  // Value at data row `row` (0-based) of column `name` (must exist).
  double at(size_t row, const std::string& name) const;
  // Location of a data row, and an error there naming the column.
  FileLoc loc(size_t row) const { return {file_, lines_[row]}; }
  [[noreturn]] void fail(size_t row, const std::string& column, const std::string& what) const;

 private:
  int column_index(const std::string& name) const;
  std::string file_;
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row after row, one value a column
  std::vector<int> lines_;  // 1-based line of each data row
  int header_line_ = 0;
};

}  // namespace brownout::tools
