#include "core/input_error.h"

namespace satsim {

std::string format_input_error(const InputLocation& where, const std::string& key,
                               const std::string& message) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out += ':' + std::to_string(where.line);
    if (where.column > 0) out += ':' + std::to_string(where.column);
  }
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += message;
  // One line, always: a newline in a value would break grep-ability of the message.
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

InputError::InputError(InputLocation where, std::string key, const std::string& message)
    : std::runtime_error(format_input_error(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      detail_(message) {}

}  // namespace satsim
