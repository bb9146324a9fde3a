#include "runner/check/check.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "runner/mode_dispatch.h"
#include "runner/output/run_folder.h"

namespace satsim::runner {
namespace {

constexpr const char* kUpdateHint = "run satsim check --update if the change is intended";

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// The node a metric path names, or nullptr. An array is indexed by digits or by the
// "algorithm" field of its elements (config/expectations.h).
const nlohmann::json* find_metric(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  for (const std::string& part : split_path(path)) {
    if (node->is_object()) {
      const auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array()) {
      const nlohmann::json* found = nullptr;
      if (all_digits(part) && part.size() < 9) {
        const std::size_t i = std::stoul(part);
        if (i < node->size()) found = &(*node)[i];
      } else {
        for (const auto& e : *node)
          if (e.is_object() && e.contains("algorithm") && e["algorithm"] == part) found = &e;
      }
      if (found == nullptr) return nullptr;
      node = found;
    } else {
      return nullptr;
    }
  }
  return node;
}

// A fresh, empty folder of our own under the system's temporary folder.
std::filesystem::path make_temp_dir() {
  std::string templ = (std::filesystem::temp_directory_path() / "satsim-check-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder");
  return templ;
}

std::optional<std::string> read_if_present(const std::filesystem::path& p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  return read_file(p, kMaxStateBytes);
}

// Byte offset of a 1-based (line, column) position; columns count code points.
std::size_t offset_of(std::string_view text, std::size_t line, std::size_t column) {
  std::size_t pos = 0;
  for (std::size_t l = 1; l < line && pos < text.size(); ++l) {
    const std::size_t nl = text.find('\n', pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
  }
  for (std::size_t c = 1; c < column && pos < text.size(); ++c) {
    ++pos;
    while (pos < text.size() && (static_cast<unsigned char>(text[pos]) & 0xC0) == 0x80) ++pos;
  }
  return pos;
}

struct HashSite {
  std::string file;
  toml::source_position begin;
};

void collect_hash_sites(const toml::table& t, const std::string& prefix, std::vector<HashSite>& out) {
  for (const auto& [k, node] : t) {
    const std::string file = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) collect_hash_sites(*sub, file, out);
    else out.push_back({file, node.source().begin});
  }
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') out += ' ';
        else out += c;
    }
  }
  return out;
}

const char* status_text(CheckStatus s) {
  switch (s) {
    case CheckStatus::Pass: return "pass";
    case CheckStatus::Fail: return "FAIL";
    case CheckStatus::Updated: return "updated";
    case CheckStatus::BadInput: return "BAD INPUT";
  }
  return "?";
}

}  // namespace

bool ScenarioCheck::passed() const {
  if (!error.empty()) return false;
  for (const auto& r : rows)
    if (r.status == CheckStatus::Fail || r.status == CheckStatus::BadInput) return false;
  return true;
}

std::vector<CheckRow> evaluate_bands(const std::vector<config::MetricBand>& bands, std::string_view summary_json) {
  const nlohmann::json root = nlohmann::json::parse(summary_json);
  std::vector<CheckRow> rows;
  for (const auto& band : bands) {
    CheckRow row;
    row.what = band.metric;
    row.expected = band.describe();
    const nlohmann::json* node = find_metric(root, band.metric);
    if (node == nullptr) {
      row.status = CheckStatus::BadInput;
      row.note = "summary.json has no metric '" + band.metric + "'";
    } else if (node->is_number() || node->is_boolean()) {
      const double v = node->is_boolean() ? (node->get<bool>() ? 1.0 : 0.0) : node->get<double>();
      row.measured = significant_number(v, 10);
      row.status = band.contains(v) ? CheckStatus::Pass : CheckStatus::Fail;
      if (row.status == CheckStatus::Fail) row.note = "outside the band";
    } else {
      row.measured = node->dump();
      row.status = CheckStatus::Fail;
      row.note = "not a number";
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

CheckRow evaluate_hash(const std::string& file, const std::string& expected_hex,
                       const std::optional<std::string>& bytes) {
  CheckRow row;
  row.what = "hash " + file;
  row.expected = expected_hex;
  if (!bytes) {
    row.status = CheckStatus::BadInput;
    row.note = "the run wrote no file '" + file + "'";
    return row;
  }
  row.measured = hex64(fnv1a64(*bytes));
  if (row.measured != expected_hex) {
    row.status = CheckStatus::Fail;
    row.note = std::string("hash differs: ") + kUpdateHint;
  }
  return row;
}

std::string rewrite_hashes(std::string_view toml_text, const std::string& file_name,
                           const std::map<std::string, std::string>& hashes) {
  const toml::table root = config::parse_toml(toml_text, file_name);
  std::vector<HashSite> sites;
  if (const toml::table* h = root.at_path("expectations.hashes").as_table()) collect_hash_sites(*h, "", sites);
  // Edits from the end of the text backwards, so earlier offsets stay valid.
  std::vector<std::pair<std::size_t, std::string>> edits;
  for (const auto& [file, hex] : hashes) {
    const HashSite* site = nullptr;
    for (const auto& s : sites)
      if (s.file == file) site = &s;
    if (site == nullptr) throw InputError({file_name, 0, 0}, "expectations.hashes", "no entry for '" + file + "'");
    edits.emplace_back(offset_of(toml_text, site->begin.line, site->begin.column), hex);
  }
  std::sort(edits.begin(), edits.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out(toml_text);
  for (const auto& [at, hex] : edits) {
    const char quote = at < out.size() ? out[at] : '\0';
    const std::size_t end = (quote == '"' || quote == '\'') ? out.find(quote, at + 1) : std::string::npos;
    if (end == std::string::npos)
      throw InputError({file_name, 0, 0}, "expectations.hashes", "cannot locate a hash string to rewrite");
    out.replace(at + 1, end - at - 1, hex);
  }
  return out;
}

ScenarioCheck check_scenario(const std::filesystem::path& file, const CheckOptions& options) {
  ScenarioCheck check;
  check.file = file.string();
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::path dir;
  try {
    const config::LoadedScenario loaded = config::load_scenario(file);
    const config::Expectations ex = std::visit([](const auto& s) { return s.expectations; }, loaded.spec);
    check.name = std::visit([](const auto& s) { return s.name; }, loaded.spec);
    // A file with nothing to check would pass silently, which is never what was meant.
    if (ex.empty())
      throw InputError({check.file, 0, 0}, "expectations", "nothing to check (no [expectations] table)");
    dir = make_temp_dir();
    RunRequest request;  // as `satsim run --out dir` runs it: the outputs checked are the ones users get
    request.threads = options.threads;
    request.out_dir = dir;
    request.origin = run_origin(file);
    (void)run_scenario(loaded.spec, request);
    const std::string summary = read_file(dir / "summary.json", kMaxStateBytes);
    check.rows = evaluate_bands(ex.bands, summary);
    std::map<std::string, std::string> changed;
    for (const auto& [name, hex] : ex.hashes) {
      CheckRow row = evaluate_hash(name, hex, read_if_present(dir / name));
      if (row.status == CheckStatus::Fail && options.update) {
        row.status = CheckStatus::Updated;
        row.note = "expected hash rewritten";
        changed[name] = row.measured;
      }
      check.rows.push_back(std::move(row));
    }
    if (!changed.empty()) {
      write_file_atomic(file, rewrite_hashes(read_file(file), check.file, changed));
      check.rewritten = true;
    }
  } catch (const InputError& e) {
    check.error = e.what();
  } catch (const std::exception& e) {
    check.error = check.file + ": " + e.what();
  }
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  check.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return check;
}

std::string format_check_table(const std::vector<ScenarioCheck>& checks) {
  struct Line {
    std::string cells[5];
    std::string note;
  };
  std::vector<Line> lines{{{"scenario", "metric", "expected", "measured", "result"}, ""}};
  for (const auto& c : checks) {
    const std::string scenario = std::filesystem::path(c.file).filename().string();
    if (!c.error.empty()) lines.push_back({{scenario, "(load/run)", "", "", "BAD INPUT"}, c.error});
    for (const auto& r : c.rows)
      lines.push_back({{scenario, r.what, r.expected, r.measured, status_text(r.status)}, r.note});
  }
  std::size_t width[5] = {};
  for (const auto& l : lines)
    for (int i = 0; i < 5; ++i) width[i] = std::max(width[i], l.cells[i].size());
  std::string out;
  for (const auto& l : lines) {
    std::string row;
    for (int i = 0; i < 5; ++i) {
      row += l.cells[i];
      if (i < 4) row += std::string(width[i] - l.cells[i].size() + 2, ' ');
    }
    if (!l.note.empty()) row += "  " + l.note;
    while (!row.empty() && row.back() == ' ') row.pop_back();
    out += row + "\n";
  }
  int failed = 0, total = 0;
  for (const auto& c : checks) {
    total += 1;
    failed += c.passed() ? 0 : 1;
  }
  out += std::to_string(total - failed) + " of " + std::to_string(total) + " scenarios passed\n";
  return out;
}

std::string check_junit_xml(const std::vector<ScenarioCheck>& checks) {
  std::size_t tests = 0, failures = 0, errors = 0;
  std::string suites;
  for (const auto& c : checks) {
    std::size_t t = 0, f = 0, e = 0;
    std::string cases;
    const std::string cls = xml_escape(c.file);
    if (!c.error.empty()) {
      ++t;
      ++e;
      cases += "    <testcase classname=\"" + cls + "\" name=\"load and run\"><error message=\"" + xml_escape(c.error) +
               "\"/></testcase>\n";
    }
    for (const auto& r : c.rows) {
      ++t;
      cases += "    <testcase classname=\"" + cls + "\" name=\"" + xml_escape(r.what) + "\"";
      const std::string message = "expected " + r.expected + ", measured " +
                                  (r.measured.empty() ? std::string("nothing") : r.measured) +
                                  (r.note.empty() ? "" : ": " + r.note);
      if (r.status == CheckStatus::Fail) {
        ++f;
        cases += "><failure message=\"" + xml_escape(message) + "\"/></testcase>\n";
      } else if (r.status == CheckStatus::BadInput) {
        ++e;
        cases += "><error message=\"" + xml_escape(message) + "\"/></testcase>\n";
      } else {
        cases += "/>\n";
      }
    }
    tests += t;
    failures += f;
    errors += e;
    suites += "  <testsuite name=\"" + cls + "\" tests=\"" + std::to_string(t) + "\" failures=\"" + std::to_string(f) +
              "\" errors=\"" + std::to_string(e) + "\" time=\"" + significant_number(c.wall_seconds, 10) + "\">\n" +
              cases +
              "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"satsim check\" tests=\"" +
         std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
         std::to_string(errors) + "\">\n" + suites + "</testsuites>\n";
}

int check_exit_code(const std::vector<ScenarioCheck>& checks) {
  bool bad = false, failed = false;
  for (const auto& c : checks) {
    bad = bad || !c.error.empty();
    for (const auto& r : c.rows) {
      bad = bad || r.status == CheckStatus::BadInput;
      failed = failed || r.status == CheckStatus::Fail;
    }
  }
  return bad ? 2 : failed ? 1 : 0;
}

}  // namespace satsim::runner
