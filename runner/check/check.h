#pragma once
// `satsim check`: runs scenarios and compares their outputs with the [expectations]
// of each file (config/expectations.h documents bands, metric paths and hashes).
//
// A run goes into a fresh temporary folder, exactly as `satsim run` writes it; the
// bands read its summary.json and the hashes its files' bytes, then the folder is
// removed. Outcomes: every row passed (exit 0), a band or hash failed (exit 1), or the
// input was bad — a scenario that does not load or has no [expectations], a metric
// path that summary.json lacks, a hash of a file the run did not write (exit 2).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/expectations.h"

namespace satsim::runner {

enum class CheckStatus { Pass, Fail, Updated, BadInput };

// One expectation of one scenario.
struct CheckRow {
  std::string what;       // the metric path, or "hash <file>"
  std::string expected;   // band ("[0, 2]") or hash
  std::string measured;   // the value or hash found ("" when there was none)
  CheckStatus status = CheckStatus::Pass;
  std::string note;       // why it failed; empty when it passed
};

struct ScenarioCheck {
  std::string file;
  std::string name;               // the scenario's `name`
  std::vector<CheckRow> rows;
  std::string error;              // non-empty: the scenario could not be loaded or run
  double wall_seconds = 0;
  bool rewritten = false;         // --update wrote new hashes into the file

  bool passed() const;
};

struct CheckOptions {
  int threads = 1;        // worker threads of each run; results do not depend on it
  bool update = false;    // rewrite the file's expected hashes with the measured ones
};

// Bands checked against the text of a summary.json. A path that does not exist in it
// gives a BadInput row; a value that is not a finite number fails.
std::vector<CheckRow> evaluate_bands(const std::vector<config::MetricBand>& bands, std::string_view summary_json);

// A hash checked against a file's bytes (nullopt: the run did not write the file).
CheckRow evaluate_hash(const std::string& file, const std::string& expected_hex,
                       const std::optional<std::string>& bytes);

// The scenario text with the values in its expectations.hashes table replaced by
// `hashes` (file -> hex), byte for byte elsewhere: comments and layout stay. Every
// file named must already have a hash entry. Throws InputError naming `file_name`
// when the text does not parse or an entry is missing.
std::string rewrite_hashes(std::string_view toml_text, const std::string& file_name,
                           const std::map<std::string, std::string>& hashes);

// Loads, runs and checks one scenario file (with --update, rewrites its hashes
// atomically when any differ). Never throws for bad input: it lands in `error`.
ScenarioCheck check_scenario(const std::filesystem::path& file, const CheckOptions& options);

// The result table: scenario, metric, expected, measured, result; one line a row.
std::string format_check_table(const std::vector<ScenarioCheck>& checks);

// JUnit XML: a testsuite per scenario file, a testcase per expectation.
std::string check_junit_xml(const std::vector<ScenarioCheck>& checks);

// 0 when everything passed, 2 when any input was bad, else 1.
int check_exit_code(const std::vector<ScenarioCheck>& checks);

}  // namespace satsim::runner
