#pragma once
// Outputs appear whole or not at all: everything is written to "<name>.tmp.<pid>"
// in the destination folder and renamed into place, which POSIX makes atomic.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace satsim {

// Writes `contents` to `path` atomically. Throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Reads a whole file. Throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

// 64-bit FNV-1a, for golden hashes of outputs. Stable across platforms.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xCBF29CE484222325ull);
std::string hex64(std::uint64_t value);

}  // namespace satsim
