#include "fit/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "aif/error.hpp"
#include "aif/files.hpp"

namespace aif::fit {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw InputError(path + ": no column " + name);
  return static_cast<size_t>(it - header.begin());
}

std::string CsvTable::where(size_t row) const { return path + ":" + std::to_string(lines[row]); }

double CsvTable::number(size_t row, size_t col) const {
  const std::string& s = rows[row][col];
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw InputError(where(row) + ": " + header[col] + ": expected a number, got '" + s + "'");
  if (!std::isfinite(x))
    throw InputError(where(row) + ": " + header[col] + ": the score is " + s + ", not a finite number");
  return x;
}

long long CsvTable::integer(size_t row, size_t col) const {
  const std::string& s = rows[row][col];
  long long x = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw InputError(where(row) + ": " + header[col] + ": expected an integer, got '" + s + "'");
  return x;
}

bool present(const std::filesystem::path& file) {
  std::error_code ec;
  return std::filesystem::exists(file, ec);
}

CsvTable read_csv_table(const std::filesystem::path& file) {
  CsvTable csv;
  csv.path = file.string();
  const std::string text = read_file(csv.path);
  if (text.empty()) throw InputError(csv.path + ": empty file");
  if (text.back() != '\n') throw InputError(csv.path + ": truncated (the last line has no end)");
  size_t start = 0, line = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    ++line;
    std::vector<std::string> fields = split(text.substr(start, end - start));
    start = end + 1;
    if (line == 1) {
      csv.header = std::move(fields);
      continue;
    }
    if (fields.size() != csv.header.size())
      throw InputError(csv.path + ":" + std::to_string(line) + ": truncated or malformed row: " +
                       std::to_string(fields.size()) + " fields, the header has " + std::to_string(csv.header.size()));
    csv.rows.push_back(std::move(fields));
    csv.lines.push_back(line);
  }
  return csv;
}

}  // namespace aif::fit
