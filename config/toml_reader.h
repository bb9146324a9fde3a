#pragma once
// Strict reading of TOML scenario files: every key is typed, range-checked and
// accounted for. Any problem becomes a one-line satsim::InputError
// "file:line:col: key.path: message", located at the offending value (or at the
// table that lacks a required key). Keys set with --set carry the location
// "<command line>" so the user sees which of the two sources is wrong.
//
// A Section remembers which keys it was asked for; finish() rejects the rest, so a
// misspelt key never passes silently (Drake's yaml reader refuses unknown keys too).

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/input_error.h"

namespace satsim::config {

// One "--set key.path=value" from the command line.
struct Override {
  std::string key_path;
  std::string value_text;
};

// `text` as a TOML basic string: quoted, with quotes, backslashes and control characters
// escaped. For writing values into TOML text (overrides, plan files).
std::string toml_basic_string(std::string_view text);

// What a value is, for messages: "a table", "an array", "a string", "an integer",
// "a float", "a boolean", "a date", "a time", "a date-time".
std::string type_name(const toml::node& n);

// Splits "a.b=value" (throws InputError for text without '=', an empty key, a value of
// more than one line or one nested deeper than kMaxTomlDepth).
Override parse_override(std::string_view text);

// The deepest nesting a TOML input may have. Every table-header part, dotted-key part and
// array is a level (an inline table's keys are levels as dotted keys are): toml++ recurses
// once per level while parsing and freeing, so a 100 KB file 50 000 levels deep would
// overflow the stack. Shipped scenarios and sweep files stay below 8.
inline constexpr int kMaxTomlDepth = 64;

// Throws InputError at the first key, header or bracket of `text` nested deeper than
// kMaxTomlDepth. A linear scan without recursion; text that is not TOML is left to the
// parser to report.
void check_toml_nesting(std::string_view text, const std::string& file);

// check_toml_nesting, then toml::parse; a syntax error becomes an InputError with the line
// and column of the parser.
toml::table parse_toml(std::string_view text, const std::string& file);

// The parsed document and what is needed to report errors in it.
struct Document {
  std::string file;                       // as the user named it
  toml::table root;
  std::set<std::string> overridden_keys;  // key paths whose values came from --set
};

// Parses TOML text (syntax errors -> InputError with line and column), then applies
// the overrides. An override may name a key absent from the file (it is then
// validated like any other key, and an unknown key is rejected when its section finishes).
Document parse_document(std::string_view text, const std::string& file,
                        const std::vector<Override>& overrides = {});

struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;  // (min, ...] or [..., max)
};
inline constexpr Range at_least(double v) { return {v, 1e300, false, false}; }
inline constexpr Range above(double v) { return {v, 1e300, true, false}; }
inline constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
inline constexpr Range unit_interval() { return {0.0, 1.0, false, false}; }

// "(0, 0.5]", "[0, 500]", "> 0", ">= 0", "any": a range as errors and scenarios/README.md
// write it.
std::string range_text(const Range& r);

class Section {
 public:
  Section(const Document& doc, const toml::table& table, std::string path);

  const std::string& path() const { return path_; }
  bool has(std::string_view key) const;
  bool is_string(std::string_view key) const;

  // Number (integers are accepted), finite, within range. Default when absent.
  double number(std::string_view key, double fallback, Range range = {});
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string fallback);
  // A string that must be one of `allowed`.
  std::string choice(std::string_view key, std::string fallback, const std::vector<std::string>& allowed);
  std::vector<std::string> text_list(std::string_view key, std::vector<std::string> fallback);
  std::vector<double> number_list(std::string_view key, std::vector<double> fallback, Range range = {});
  // A seed: a non-negative integer up to 2^63 - 1 (TOML integers are signed 64-bit).
  std::uint64_t seed(std::string_view key, std::uint64_t fallback);

  // Sub-table; nullopt when absent. The child must be finished too.
  std::optional<Section> section(std::string_view key);

  // Rejects keys that were never asked for. Call once all keys are read.
  void finish() const;

  // Errors located at a key's value (or at this table when the key is absent).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  // An error at line `text_line`, column `text_column` (1-based; 0: the whole line) of
  // the string value of `key` (an inline map): located at that place in the file when
  // the value is a multi-line string whose lines are the file's, else at the value,
  // with the place in the message.
  [[noreturn]] void fail_in_text(std::string_view key, int text_line, int text_column,
                                 const std::string& message) const;

  std::string key_path(std::string_view key) const;

 private:
  const toml::node* lookup(std::string_view key);
  InputLocation location_of(std::string_view key) const;
  double checked(std::string_view key, double value, Range range) const;

  const Document* doc_;
  const toml::table* table_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

// Root section of a document.
Section root_section(const Document& doc);

}  // namespace satsim::config
