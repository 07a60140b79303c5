// The CSV files aif writes (steps.csv, candidates.csv), read back for a fit: a header, then
// rows of as many fields, every line ending in a newline. A missing last newline or a short
// row means the file was cut off, and is refused with its line. And whether a folder holds a
// file at all.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aif::fit {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<size_t> lines;  // each row's line number (1-based)

  // The index of the column `name`; InputError "<path>: no column <name>" if there is none.
  size_t column(const std::string& name) const;
  // "<path>:<line>" of a row, for messages.
  std::string where(size_t row) const;
  // Row `row`'s field in column `col` as a finite number, or as an integer; InputError
  // "<path>:<line>: <column>: ..." otherwise.
  double number(size_t row, size_t col) const;
  long long integer(size_t row, size_t col) const;
};

// InputError "<file>: empty file", "... truncated ...", or a row's line.
CsvTable read_csv_table(const std::filesystem::path& file);

// Whether a run or eval folder holds `file` (false, not an error, where it cannot be looked at).
bool present(const std::filesystem::path& file);

}  // namespace aif::fit
