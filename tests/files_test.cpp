// The file helpers (include/aif/files.hpp): reading, listing folders, FNV-1a 64.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

namespace fs = std::filesystem;

using aif::testing::error_of;

TEST(Files, ReadListAndDigest) {
  const fs::path dir = fs::temp_directory_path() / "aif_files_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "b.txt", std::ios::binary) << "two\nlines";
  std::ofstream(dir / "a.txt", std::ios::binary) << "";
  EXPECT_EQ(read_file((dir / "b.txt").string()), "two\nlines");
  EXPECT_EQ(error_of([&] { read_file((dir / "sub").string()); }), (dir / "sub").string() + ": cannot open file (a directory)");
  EXPECT_EQ(error_of([&] { read_file((dir / "none").string()); }), (dir / "none").string() + ": cannot open file");
  const auto entries = list_folder(dir.string());
  ASSERT_EQ(entries.size(), 3u);  // sorted by path
  EXPECT_EQ(entries[0].path().filename(), "a.txt");
  EXPECT_EQ(entries[2].path().filename(), "sub");
  EXPECT_EQ(error_of([&] { list_folder((dir / "b.txt").string()); }).rfind((dir / "b.txt").string() + ": cannot list the folder: ", 0), 0u);
  EXPECT_EQ(error_of([&] { list_folder((dir / "none").string()); }).rfind((dir / "none").string() + ": cannot list the folder: ", 0), 0u);
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64_hex("foobar"), "85944171f73967e8");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aif
