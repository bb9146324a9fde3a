#pragma once
// What the tests of a mode's field lists (config/gridworld_fields.h, config/following_fields.h)
// ask of each list, each answer naming the keys at fault so a failure says where to look.

#include <array>
#include <initializer_list>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "config/fields.h"
#include "core/number_text.h"
#include "tests/support/input_error_of.h"

namespace satsim::test {

// The list's keys, in order.
template <class S, std::size_t N>
std::vector<std::string_view> keys_of(const std::array<config::Field<S>, N>& fields) {
  std::vector<std::string_view> keys;
  for (const auto& f : fields) keys.push_back(f.key);
  return keys;
}

// The keys met more than once in `parts`, the keys one table reads (its lists and those read
// beside them): a repeated key would fill two members from one value, and the effective
// scenario could write back only one of them.
inline std::vector<std::string> repeated_keys(std::initializer_list<std::vector<std::string_view>> parts) {
  std::map<std::string_view, int> seen;
  std::vector<std::string> repeated;
  for (const auto& keys : parts)
    for (std::string_view k : keys)
      if (++seen[k] == 2) repeated.emplace_back(k);
  return repeated;
}

// "key: ..." for each field that fills a member an earlier field of the list fills (the
// later key would overwrite the earlier one's value), or has no doc (its README row would
// say nothing).
template <class S, std::size_t N>
std::vector<std::string> member_and_doc_problems(const std::array<config::Field<S>, N>& fields) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (fields[i].member == fields[j].member)
        problems.push_back(std::string(fields[i].key) + ": fills " + std::string(fields[j].key) + "'s member");
    if (fields[i].doc.empty()) problems.push_back(std::string(fields[i].key) + ": no doc");
  }
  return problems;
}

// The reader's error on a table holding each field's value in `s` (kNoError when every value
// is inside its key's range): the reader takes an absent key's default unchecked, so a
// default outside its range is only found here.
template <class S, std::size_t N>
std::string defaults_read_back(const S& s, const std::array<config::Field<S>, N>& fields) {
  std::ostringstream text;
  text << config::fields_toml(s, fields);
  const config::Document doc = config::parse_document(text.str(), "defaults.toml");
  config::Section root = config::root_section(doc);
  S copy = s;
  return input_error_of([&] { config::read_fields(root, copy, fields); });
}

// The field of `fields` keyed `key`; throws when there is none, which fails the test.
template <class S, std::size_t N>
const config::Field<S>& field(const std::array<config::Field<S>, N>& fields, std::string_view key) {
  for (const auto& f : fields)
    if (f.key == key) return f;
  throw std::invalid_argument("no field " + std::string(key));
}

// "unit | default in `s` | range", as a key's README row states them (a flag has no range).
template <class S>
std::string field_summary(const S& s, const config::Field<S>& f) {
  struct Text {
    const S& s;
    std::string operator()(double S::*m) const { return shortest_number(s.*m); }
    std::string operator()(int S::*m) const { return std::to_string(s.*m); }
    std::string operator()(bool S::*m) const { return s.*m ? "true" : "false"; }
  };
  const std::string head = std::string(f.unit) + " | " + std::visit(Text{s}, f.member);
  return std::holds_alternative<bool S::*>(f.member) ? head : head + " | " + config::range_text(f.range);
}

}  // namespace satsim::test
