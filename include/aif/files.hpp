// Whole files and folder listings, with every failure an InputError naming the path, and the
// FNV-1a 64 digest that run identities use to tell file contents apart.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "aif/temp_paths.hpp"

namespace aif {

// The most bytes each kind of input file may hold (docs/outputs.md "Limits"). A config, a scene
// (at most 1000 boxes: under 100 kB as aif writes it), a suite's manifest or a run.json is a few
// kilobytes; 4 MiB leaves room for comments and long lists. An episodes.jsonl holds about 1 kB a
// line: 1 GiB is about a million episodes.
inline constexpr size_t kInputFileLimit = size_t{4} << 20;
inline constexpr size_t kEpisodesFileLimit = size_t{1} << 30;

// "4 MiB", "1 GiB", "512 bytes": a size as the messages and docs give it.
std::string byte_size_text(size_t bytes);

// The bytes of a file: every file aif reads comes through here. Only a regular file is read
// (symbolic links followed), and it is opened without blocking, so a FIFO, a device
// (/dev/zero), a socket or a folder is refused at once, and one larger than `limit` before it is
// read. InputError "<path>: cannot open file" (no such file, no permission), "<path>: cannot open
// file (a directory)", "<path>: is a FIFO, not a regular file", "<path>: is 5000000 bytes, more
// than the 4 MiB this file may hold", or "<path>: cannot read file".
std::string read_file(const std::string& path, size_t limit = kInputFileLimit);

// The entries of a folder, sorted by path. InputError "<path>: cannot list the folder: <why>"
// (the iteration's own errors included, which std::filesystem would throw).
std::vector<std::filesystem::directory_entry> list_folder(const std::string& path);

// Throws "<what>: <strerror(err)>" as the error `err` calls for: an InputError (exit 2) when
// the path given is the problem (no such folder, not a folder, no permission, a read-only file
// system, ...), else an IoError (exit 1: a full disk, an I/O error, too many open files).
[[noreturn]] void throw_file_error(const std::string& what, int err);

// Checks, writing nothing, that an output file can be written beside `path` and renamed over
// it: `path` does not exist and the folder it goes in is a writable folder, or it is a regular
// file (a symbolic link is followed: the file it points to is replaced, the link kept) that is
// not a mount point. Anything else is never replaced: a device (/dev/null, /dev/full), a FIFO, a
// socket, a folder. Returns the path the output is renamed to (the link's target, or `path`).
// InputError "<what>: ..." otherwise; `what` names it as the user gave it ("--out x.yaml").
std::string check_output_file(const std::string& path, const std::string& what);

// Opens `tmp`, the temporary file of an output named `what`, for writing: made afresh
// (O_EXCL, never through a symbolic link); a regular file left there by an interrupted run is
// removed first, anything else refused.
std::FILE* open_temp_file(const std::string& tmp, const std::string& what);

// "a character device", "a FIFO", "a socket", "a folder", ... for a stat mode.
std::string file_kind(unsigned mode);

// Is the existing `path` a mount point (a file system or a file bind-mounted there), which no
// rename can replace? Compares the mount (statx's mount id where the kernel has it, else the
// device) with the folder above it.
bool is_mount_point(const std::string& path);

// Appends `line` (a whole line, newline included) to the file open as `fd` (O_APPEND, written by
// this process alone: the caller holds its lock) in one write(), so that the file only ever holds
// whole lines: a kill cannot cut it, and a short write (a full disk, the file size limit) is cut
// back to the end of the line before, then reported as IoError "<what>: write failed: <why>".
void append_whole_line(int fd, std::string_view line, const std::string& what);

// Whether `entry` is one of a command's own output files: a regular file (not a symbolic link)
// named one of `names`, or one of them + ".tmp" (left by a run that was killed). The test a
// StagedFolder::Contents makes of an existing output folder's entries.
bool is_output_named(const std::filesystem::directory_entry& entry, std::initializer_list<std::string_view> names);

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
  TempPath temp_;  // the temporary folder, removed on SIGINT and SIGTERM
  bool committed_ = false;
};

// FNV-1a 64 of the bytes, as 16 lowercase hex digits (deterministic; not a cryptographic hash).
uint64_t fnv1a64(std::string_view bytes);
std::string fnv1a64_hex(std::string_view bytes);

}  // namespace aif
