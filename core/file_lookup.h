// Looking up an input file named by the user, without the exceptions std::filesystem throws
// for names the file system cannot hold (too long, a loop of links): those are bad input.
#pragma once

#include <filesystem>
#include <string>

namespace satsim {

// Empty if `path` is a regular file; otherwise why not, as the tail of an error message:
// `absent` (the caller's wording, e.g. "no such file") when nothing is there, else the
// system's reason ("File name too long").
std::string regular_file_problem(const std::filesystem::path& path, const std::string& absent);

}  // namespace satsim
