// libFuzzer target: the bounded reader (files.hpp read_file) on any byte string, held in a file
// of a kind the input chooses: a regular file (directly or through a symbolic link), a FIFO with
// no writer, a folder, a device (/dev/zero, /dev/null), a socket, a dangling link. The first
// byte picks the kind, the second the limit (16 bytes a step), the rest is the content. The
// reader must return exactly the content of a regular file within the limit, and refuse
// everything else with an InputError, without blocking (libFuzzer's -timeout catches a hang)
// and without reading more than the limit.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "aif/error.hpp"
#include "aif/files.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("aif_read_fuzz." + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const int kind = data[0] % 9;
  const size_t limit = static_cast<size_t>(data[1]) * 16;
  const std::string content(reinterpret_cast<const char*>(data) + 2, size - 2);
  const fs::path dir = scratch();
  const fs::path file = dir / "input", target = dir / "target";
  std::error_code ec;
  fs::remove_all(file, ec);
  fs::remove_all(target, ec);
  bool regular = false;
  switch (kind) {
    case 0: case 1:  // a regular file, or a link to one
      std::ofstream(kind == 0 ? file : target, std::ios::binary) << content;
      if (kind == 1) fs::create_symlink(target, file);
      regular = true;
      break;
    case 2: ::mkfifo(file.c_str(), 0600); break;
    case 3: fs::create_directory(file); break;
    case 4: fs::create_symlink("/dev/zero", file); break;
    case 5: fs::create_symlink("/dev/null", file); break;
    case 6: fs::create_symlink(target, file); break;  // to nothing
    case 7: ::mkfifo(target.c_str(), 0600); fs::create_symlink(target, file); break;
    case 8: {
      const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
      sockaddr_un addr{};
      addr.sun_family = AF_UNIX;
      std::strncpy(addr.sun_path, file.c_str(), sizeof addr.sun_path - 1);
      ::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
      ::close(s);
      break;
    }
  }
  try {
    const std::string got = aif::read_file(file.string(), limit);
    if (!regular || content.size() > limit || got != content) __builtin_trap();
  } catch (const aif::InputError&) {
    if (regular && content.size() <= limit) __builtin_trap();
  }
  return 0;
}
