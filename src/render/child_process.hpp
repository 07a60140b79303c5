// Child processes started from an argument vector with posix_spawn, never through a shell: a
// program path or an argument holding quotes, spaces or "$(...)" is passed as it is and can run
// nothing else. Every program aif starts (ffmpeg, for `aif render`) goes through here.
#pragma once

#include <spawn.h>
#include <sys/types.h>

#include <string>
#include <vector>

#include "aif/temp_paths.hpp"

namespace aif::render {

// Starts argv[0] (a path, not looked up on PATH) with `argv`, the file actions applied in the
// child; returns its pid, or -1 with `error` set to the errno of the failure. With `guard`, the
// child is registered there (temp_paths.hpp) before SIGINT or SIGTERM can be handled, so the
// handler stops it before it removes the files the child writes.
pid_t spawn_program(const std::vector<std::string>& argv, const posix_spawn_file_actions_t* actions,
                    int& error, TempChild* guard = nullptr);

// What the program writes to its standard output (its stderr and stdin on /dev/null), at most
// `limit` bytes (the rest is read and dropped, so it never blocks on a full pipe); waits for it
// to end. Returns false when it could not be started or did not exit with status 0.
bool program_output(const std::vector<std::string>& argv, std::string& out, size_t limit = 1 << 20);

}  // namespace aif::render
