#include "config/key_table.h"

#include <cctype>
#include <string>

namespace satsim::config {
namespace {

// "1000000" -> "10^6" for every run of digits that is a power of ten from 10^4 up, so the
// README's ranges read as its prose does.
std::string powers_of_ten(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '1' && (i == 0 || !std::isdigit(static_cast<unsigned char>(text[i - 1])))) {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] == '0') ++j;
      const bool digits_end = j == text.size() || !(std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.');
      if (digits_end && j - i - 1 >= 4) {
        out += "10^" + std::to_string(j - i - 1);
        i = j;
        continue;
      }
    }
    out += text[i++];
  }
  return out;
}

}  // namespace

std::string integer_text(long long v) { return powers_of_ten(std::to_string(v)); }

std::string range_with_powers(const Range& r) { return powers_of_ten(range_text(r)); }

std::string key_table_markdown(const std::vector<KeyRow>& rows) {
  std::string md = "| key | unit / type | default | range / meaning |\n|---|---|---|---|\n";
  for (const KeyRow& r : rows)
    md += "| `" + r.key + "` | " + r.unit + " | " + r.default_value + " | " + r.meaning + " |\n";
  return md;
}

}  // namespace satsim::config
