// Whole files and folder listings, with every failure an InputError naming the path, and the
// FNV-1a 64 digest that run identities use to tell file contents apart.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace aif {

// The bytes of a file. InputError "<path>: cannot open file" (also for a folder) or
// "<path>: cannot read file".
std::string read_file(const std::string& path);

// The entries of a folder, sorted by path. InputError "<path>: cannot list the folder: <why>"
// (the iteration's own errors included, which std::filesystem would throw).
std::vector<std::filesystem::directory_entry> list_folder(const std::string& path);

// Throws "<what>: <strerror(err)>" as the error `err` calls for: an InputError (exit 2) when
// the path given is the problem (no such folder, not a folder, no permission, a read-only file
// system, ...), else an IoError (exit 1: a full disk, an I/O error, too many open files).
[[noreturn]] void throw_file_error(const std::string& what, int err);

// A folder of outputs that appears whole or not at all. The files are written into a fresh
// folder beside the target (`<target>.aif-tmp-<random>`, on the same file system), which
// commit() renames to the target: a new target appears at once; an existing one (which may
// hold nothing but what `contents` allows to be replaced) is exchanged with it in one rename
// (renameat2 RENAME_EXCHANGE; moved aside first where the file system cannot exchange), then
// removed. Without commit() the destructor removes the temporary folder and the parent folders
// it made. Errors name the target as "<what> <target>" ("--out out/seed3").
class StagedFolder {
 public:
  // What an existing target may hold: entries `replaceable` replaced by the new outputs,
  // `described` in the error that refuses anything else ("a file aif run writes").
  struct Contents {
    bool (*replaceable)(const std::filesystem::directory_entry& entry);
    const char* described;
  };

  // Checks the target (see check), makes the parents it lacks and the temporary folder.
  StagedFolder(const std::string& target, const std::string& what, Contents contents);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write the files.
  const std::string& path() const { return staging_; }
  // `message` with the temporary folder's path replaced by the target's as given, for errors
  // of the writes into it ("out/topdown.png: write failed: ...").
  std::string as_target(const std::string& message) const;
  // Puts them in place; the target is checked again first (another program may have written
  // to it meanwhile).
  void commit();

  // Checks, writing nothing, that `target` can take a staged folder: it does not exist (its
  // nearest existing parent being a writable folder) or is a folder holding only what
  // `contents` allows, with a writable parent; and it is neither the current folder nor one
  // above it. InputError "<what> <target>: ..." otherwise.
  static void check(const std::string& target, const std::string& what, Contents contents);

 private:
  void clean_up();  // unless committed: the temporary folder and the parents made
  std::filesystem::path target_;  // absolute, symbolic links resolved
  std::string given_, what_, staging_;  // the target as given, "<what> <given>", the folder
  Contents contents_;
  std::vector<std::filesystem::path> made_;  // parent folders this made, outermost first
  bool committed_ = false;
};

// FNV-1a 64 of the bytes, as 16 lowercase hex digits (deterministic; not a cryptographic hash).
uint64_t fnv1a64(std::string_view bytes);
std::string fnv1a64_hex(std::string_view bytes);

}  // namespace aif
