#include "config/expectations.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/number_text.h"

namespace satsim::config {
namespace {

// "a", "b" -> "a.b".
std::string join(const std::string& prefix, const std::string& key) {
  std::string out = prefix;
  if (!out.empty()) out += '.';
  out += key;
  return out;
}

// Metric paths and file names are plain words: summary.json keys and algorithm names are,
// and toml++ writes a key holding a control character back unescaped (invalid TOML).
bool is_plain_name(const std::string& name, bool allow_slash) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.' || (allow_slash && c == '/');
    if (!ok) return false;
  }
  return true;
}

// Located at the key when it prints on one line, else at its table (the error stays one line).
[[noreturn]] void reject_name(const Section& s, const std::string& key, const std::string& message) {
  for (char c : key)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) s.fail_here(message + " (a key holds a control character)");
  s.fail(key, message);
}

bool is_band_table(const toml::table& t) {
  return t.contains("min") || t.contains("max") || t.contains("equals") || t.contains("tolerance") || t.empty();
}

MetricBand read_band(Section& b, const std::string& metric) {
  MetricBand band;
  band.metric = metric;
  constexpr Range any{};
  if (b.has("min")) band.min = b.number("min", 0.0, any);
  if (b.has("max")) band.max = b.number("max", 0.0, any);
  if (b.has("equals")) band.equals = b.number("equals", 0.0, any);
  band.tolerance = b.number("tolerance", 0.0, at_least(0.0));
  if (!band.min && !band.max && !band.equals) b.fail_here("a band needs min, max or equals");
  if (band.equals && (band.min || band.max)) b.fail("equals", "give equals or min/max, not both");
  if (b.has("tolerance") && !band.equals) b.fail("tolerance", "applies to equals only");
  if (band.min && band.max && *band.min > *band.max)
    b.fail("max", "must not be below min (" + significant_number(*band.min, 12) + ")");
  b.finish();
  return band;
}

// Walks nested tables so that unquoted dotted keys name the same path as quoted ones.
void read_bands(Section& s, const toml::table& t, const std::string& prefix, Expectations& out) {
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (prefix.empty() && key == "hashes") continue;
    const std::string metric = join(prefix, key);
    if (!is_plain_name(key, false)) reject_name(s, key, "a metric path holds only letters, digits, '_', '-' and '.'");
    if (!node.is_table()) s.fail(key, "must be a band such as { min = 0, max = 2 } or { equals = 0 }");
    Section child = *s.section(key);
    if (is_band_table(*node.as_table())) {
      for (const auto& b : out.bands)
        if (b.metric == metric) child.fail_here("metric '" + metric + "' has two bands");
      out.bands.push_back(read_band(child, metric));
    } else {
      read_bands(child, *node.as_table(), metric, out);
      child.finish();
    }
  }
}

bool is_hash(const std::string& h) {
  if (h.size() != 16) return false;
  for (char c : h)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

void read_hashes(Section& s, const toml::table& t, const std::string& prefix, Expectations& out) {
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    const std::string file = join(prefix, key);
    if (!is_plain_name(key, true))
      reject_name(s, key, "an output file name holds only letters, digits, '_', '-', '.' and '/'");
    if (node.is_table()) {
      Section child = *s.section(key);
      read_hashes(child, *node.as_table(), file, out);
      child.finish();
      continue;
    }
    const std::string h = s.text(key, "");
    if (!is_hash(h)) s.fail(key, "must be 16 lower-case hex digits (hex64 of fnv1a64), got '" + h + "'");
    const std::filesystem::path p(file);
    bool climbs = false;
    for (const auto& part : p) climbs = climbs || part == "..";
    if (file.empty() || p.is_absolute() || climbs)
      s.fail(key, "must name a file inside the output folder, got '" + file + "'");
    if (out.hashes.count(file) != 0) s.fail(key, "file '" + file + "' has two hashes");
    out.hashes[file] = h;
  }
}

}  // namespace

std::string MetricBand::describe() const {
  // A stream, not string concatenation: gcc 12 warns falsely (-Wrestrict) on the latter here.
  std::ostringstream ss;
  ss.precision(12);
  if (equals) {
    ss << "= " << *equals;
    if (tolerance > 0) ss << " ± " << tolerance;
  } else if (min && max) {
    ss << "[" << *min << ", " << *max << "]";
  } else if (min) {
    ss << ">= " << *min;
  } else if (max) {
    ss << "<= " << *max;
  } else {
    ss << "any";
  }
  return ss.str();
}

bool MetricBand::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (equals) return std::abs(value - *equals) <= tolerance;
  return (!min || value >= *min) && (!max || value <= *max);
}

Expectations read_expectations(const Document& doc, Section& root) {
  Expectations out;
  auto ex = root.section("expectations");
  if (!ex) return out;
  const toml::table& table = *doc.root.get("expectations")->as_table();
  read_bands(*ex, table, "", out);
  std::sort(out.bands.begin(), out.bands.end(),
            [](const MetricBand& a, const MetricBand& b) { return a.metric < b.metric; });
  if (auto h = ex->section("hashes")) {
    read_hashes(*h, *table.get("hashes")->as_table(), "", out);
    h->finish();
  }
  ex->finish();
  return out;
}

toml::table expectations_to_toml(const Expectations& e) {
  toml::table out;
  for (const auto& b : e.bands) {
    toml::table band;
    if (b.min) band.insert("min", *b.min);
    if (b.max) band.insert("max", *b.max);
    if (b.equals) band.insert("equals", *b.equals);
    if (b.equals && b.tolerance > 0) band.insert("tolerance", b.tolerance);
    band.is_inline(true);
    out.insert(b.metric, std::move(band));
  }
  if (!e.hashes.empty()) {
    toml::table hashes;
    for (const auto& [file, h] : e.hashes) hashes.insert(file, h);
    out.insert("hashes", std::move(hashes));
  }
  return out;
}

}  // namespace satsim::config
