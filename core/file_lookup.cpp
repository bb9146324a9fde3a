#include "core/file_lookup.h"

#include <system_error>

namespace satsim {

std::string regular_file_problem(const std::filesystem::path& path, const std::string& absent) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::is_regular_file(st)) return "";
  if (!ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory) return absent;
  return ec.message();
}

}  // namespace satsim
