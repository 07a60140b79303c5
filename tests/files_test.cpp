// The file helpers (include/aif/files.hpp): reading, listing folders, FNV-1a 64.
#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

namespace fs = std::filesystem;

using aif::testing::error_of;
using aif::testing::file_names;

TEST(Files, ReadListAndDigest) {
  const fs::path dir = fs::temp_directory_path() / ("aif_files_test." + std::to_string(::getpid()));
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

// What StagedFolder may replace in these tests: files named "*.out".
bool is_out(const fs::directory_entry& e) {
  return e.is_regular_file() && e.path().extension() == ".out";
}
const StagedFolder::Contents kOut{is_out, "an .out file"};

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

class Staged : public aif::testing::ScratchFixture {
 protected:
  Staged() : ScratchFixture("aif_staged_") {}
};

TEST_F(Staged, AppearsWholeOrNotAtAll) {
  const fs::path target = dir_ / "a" / "b" / "out";
  {
    StagedFolder f(target.string(), "--out", kOut);
    put(fs::path(f.path()) / "one.out", "1");
    EXPECT_FALSE(fs::exists(target));  // nothing at the target until commit
    EXPECT_EQ(fs::path(f.path()).parent_path(), target.parent_path());
  }
  // Not committed: nothing left, not even the parents it made.
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  {
    StagedFolder f(target.string(), "--out", kOut);
    put(fs::path(f.path()) / "one.out", "1");
    put(fs::path(f.path()) / "two.out", "2");
    f.commit();
  }
  EXPECT_EQ(file_names(target), (std::vector<std::string>{"one.out", "two.out"}));
  // Again into the same folder: replaced whole, nothing beside it.
  {
    StagedFolder f(target.string() + "/", "--out", kOut);
    put(fs::path(f.path()) / "three.out", "3");
    f.commit();
  }
  EXPECT_EQ(file_names(target), std::vector<std::string>{"three.out"});
  EXPECT_EQ(file_names(target.parent_path()), std::vector<std::string>{"out"});
  // An error while writing names the target as given, not the temporary folder.
  StagedFolder f(target.string(), "--out", kOut);
  EXPECT_EQ(f.as_target(f.path() + "/x.out: write failed"), target.string() + "/x.out: write failed");
}

TEST_F(Staged, RefusesWhatItMayNotReplace) {
  const fs::path target = dir_ / "out";
  fs::create_directories(target / "sub");
  put(target / "keep.out", "k");
  const auto check = [&](const fs::path& t) {
    return error_of([&] { StagedFolder::check(t.string(), "--out", kOut); });
  };
  EXPECT_EQ(check(target), "--out " + target.string() +
                               ": holds the folder sub, which is not an .out file; name a new or empty "
                               "folder, or one holding only such files (they are replaced whole)");
  fs::remove(target / "sub");
  put(target / "notes.txt", "mine");
  EXPECT_NE(check(target).find(": holds notes.txt, which is not an .out file"), std::string::npos);
  EXPECT_EQ(error_of([&] { StagedFolder f(target.string(), "--out", kOut); }), check(target));
  EXPECT_EQ(file_names(target), (std::vector<std::string>{"keep.out", "notes.txt"}));
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"out"});  // no temporary folder made
  EXPECT_EQ(check(target / "notes.txt"), "--out " + (target / "notes.txt").string() + ": exists and is not a folder");
  EXPECT_NE(check(target / "notes.txt" / "x").find("is not a folder"), std::string::npos);
  // The current folder and those above it cannot be renamed away from under the shell.
  for (const fs::path& p : {fs::path("."), fs::current_path(), fs::current_path().parent_path(), fs::path("/")})
    EXPECT_NE(check(p).find("is the current folder or one above it"), std::string::npos) << p;
  // Written meanwhile by someone else: commit refuses and leaves it alone.
  fs::remove(target / "notes.txt");
  StagedFolder f(target.string(), "--out", kOut);
  put(fs::path(f.path()) / "new.out", "n");
  put(target / "late.txt", "meanwhile");
  EXPECT_NE(error_of([&] { f.commit(); }).find("holds late.txt (written meanwhile)"), std::string::npos);
  EXPECT_EQ(file_names(target), (std::vector<std::string>{"keep.out", "late.txt"}));
}

TEST(Files, FileErrorsAreInputOrSystemFailures) {
  const auto kind = [](int err) -> std::string {
    try {
      throw_file_error("x", err);
    } catch (const InputError&) {
      return "input";
    } catch (const IoError&) {
      return "system";
    }
    return "none";
  };
  for (int err : {ENOENT, ENOTDIR, EISDIR, EACCES, EROFS}) EXPECT_EQ(kind(err), "input") << err;
  for (int err : {ENOSPC, EDQUOT, EIO, EMFILE}) EXPECT_EQ(kind(err), "system") << err;
  EXPECT_EQ(error_of([] { throw_file_error("out/a.csv: write failed", ENOENT); }),
            "out/a.csv: write failed: No such file or directory");
}

}  // namespace
}  // namespace aif
