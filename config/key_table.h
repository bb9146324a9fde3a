#pragma once
// A scenario mode's key table as scenarios/README.md shows it, generated from the field lists
// (config/fields.h) and the rows of the keys read beside them, so the README cannot say
// another default, unit or range than the reader checks. tests/config/key_table_test.cpp
// fails when the README's copy differs and, with SATSIM_UPDATE_KEY_TABLES=1, rewrites it.

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "config/fields.h"
#include "config/toml_reader.h"
#include "core/number_text.h"

namespace satsim::config {

// One row: the full key, its unit or type, its default and what it admits and means.
struct KeyRow {
  std::string key;
  std::string unit;
  std::string default_value;
  std::string meaning;
};

// What a field admits as the README says it: "(0, 1]" for a number, "1 .. 10^6" for an integer
// (powers of ten from 10^4 written as such), nothing for a flag.
template <class S>
std::string admitted_text(const Field<S>& f);

// A member's default as the README writes it: shortest round-trip number, integer, true/false.
template <class S>
std::string default_text(const S& defaults, const Field<S>& f);

// Appends a row per field of `fields`, keyed `section.key`, with the defaults of `defaults`.
template <class S, std::size_t N>
void append_rows(std::vector<KeyRow>& rows, const std::string& section, const S& defaults,
                 const std::array<Field<S>, N>& fields) {
  for (const Field<S>& f : fields) {
    std::string meaning = admitted_text(f);
    if (!f.doc.empty()) meaning += (meaning.empty() ? "" : "; ") + std::string(f.doc);
    rows.push_back({section + "." + std::string(f.key), f.unit.empty() ? "—" : std::string(f.unit),
                    default_text(defaults, f), meaning});
  }
}

// The rows as a Markdown table with the README's header.
std::string key_table_markdown(const std::vector<KeyRow>& rows);

// Every key of a gridworld scenario, in the README's order (config/gridworld_keys.cpp).
std::vector<KeyRow> gridworld_key_rows();

// Every key of a car-following scenario, in the README's order (config/following_keys.cpp).
std::vector<KeyRow> following_key_rows();

// --- implementation of the templates above

std::string integer_text(long long v);          // 10^k for k >= 4, else the digits
std::string range_with_powers(const Range& r);  // range_text with integer_text's powers of ten

template <class S>
std::string admitted_text(const Field<S>& f) {
  if (std::holds_alternative<double S::*>(f.member)) return range_with_powers(f.range);
  if (std::holds_alternative<int S::*>(f.member))
    return integer_text(static_cast<long long>(f.range.min)) + " .. " + integer_text(static_cast<long long>(f.range.max));
  return "";
}

template <class S>
std::string default_text(const S& defaults, const Field<S>& f) {
  if (const auto* m = std::get_if<double S::*>(&f.member)) return shortest_number(defaults.*(*m));
  if (const auto* i = std::get_if<int S::*>(&f.member)) return std::to_string(defaults.*(*i));
  return defaults.*std::get<bool S::*>(f.member) ? "true" : "false";
}

}  // namespace satsim::config
