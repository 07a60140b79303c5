#include "aif/files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "aif/error.hpp"

namespace aif {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  // A folder opens fine as an ifstream on Linux and only fails on read; say so up front.
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": cannot open file (a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return text.str();
}

std::vector<fs::directory_entry> list_folder(const std::string& path) {
  std::vector<fs::directory_entry> out;
  std::error_code ec;
  // Range-for would call operator++, which throws filesystem_error; increment(ec) does not.
  fs::directory_iterator it(path, ec), end;
  while (!ec && it != end) {
    out.push_back(*it);
    it.increment(ec);
  }
  if (ec) throw InputError(path + ": cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end(),
            [](const fs::directory_entry& a, const fs::directory_entry& b) { return a.path() < b.path(); });
  return out;
}

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string fnv1a64_hex(std::string_view bytes) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return buf;
}

}  // namespace aif
