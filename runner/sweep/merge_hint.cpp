#include "runner/sweep/merge_hint.h"

#include <cctype>

#include "runner/sweep/emit.h"

namespace satsim::runner {

std::string merge_hint(const std::string& command, const std::filesystem::path& out, const Shard& shard) {
  const std::filesystem::path dir = out.lexically_normal();
  const std::filesystem::path folder = dir.has_filename() ? dir : dir.parent_path();
  const std::string name = folder.filename().string(), index = std::to_string(shard.index);
  // The last run of digits in the name that is exactly the index.
  std::size_t at = std::string::npos;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name.compare(i, index.size(), index) != 0) continue;
    const bool starts = i == 0 || std::isdigit(static_cast<unsigned char>(name[i - 1])) == 0;
    const std::size_t end = i + index.size();
    const bool ends = end == name.size() || std::isdigit(static_cast<unsigned char>(name[end])) == 0;
    if (starts && ends) at = i;
  }
  if (shard.count == 1 || at == std::string::npos) return command + " " + shell_quote(folder.string());
  auto named = [&](const std::string& part) {
    return (folder.parent_path() / (name.substr(0, at) + part + name.substr(at + index.size()))).string();
  };
  if (shard.count > 8) {  // a glob; the shell expands it, so the fixed parts are quoted
    const std::string before = (folder.parent_path() / name.substr(0, at)).string(), after = name.substr(at + index.size());
    return command + " " + shell_quote(before) + "*" + (after.empty() ? "" : shell_quote(after));
  }
  std::string text = command;
  for (std::size_t i = 0; i < shard.count; ++i) text += " " + shell_quote(named(std::to_string(i)));
  return text;
}

}  // namespace satsim::runner
