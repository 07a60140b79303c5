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

// FNV-1a 64 of the bytes, as 16 lowercase hex digits (deterministic; not a cryptographic hash).
uint64_t fnv1a64(std::string_view bytes);
std::string fnv1a64_hex(std::string_view bytes);

}  // namespace aif
