#pragma once
// What the tests of a mode's field lists (config/gridworld_fields.h, config/following_fields.h)
// ask of each list, each answer naming the keys at fault so a failure says where to look.

#include <array>
#include <cmath>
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
#include "learner/learner_params.h"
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

// "key: ..." for each end of a learner key's range where the scenario reader and the
// learner's own check (learner::check_params, which the Python package uses) disagree: the
// first value inside the reader's range must pass the check, the last one outside must fail
// it naming the key. Ends at +-1e300 mean unbounded and are not probed.
template <std::size_t N>
std::vector<std::string> learner_range_problems(
    const std::array<config::Field<learner::LearnerParams>, N>& fields) {
  std::vector<std::string> problems;
  for (const auto& f : fields) {
    const auto member = std::get<double learner::LearnerParams::*>(f.member);
    auto probe = [&](double inside, double outside, const char* end) {
      learner::LearnerParams p;
      p.*member = inside;
      if (learner::check_params(p))
        problems.push_back(std::string(f.key) + ": the learner refuses " + end + " " + shortest_number(inside));
      p.*member = outside;
      const auto problem = learner::check_params(p);
      if (!problem || problem->key != f.key)
        problems.push_back(std::string(f.key) + ": the learner takes " + shortest_number(outside) +
                           ", outside the reader's " + config::range_text(f.range));
    };
    if (f.range.min > -1e300) {
      const double inside = f.range.min_open ? std::nextafter(f.range.min, INFINITY) : f.range.min;
      probe(inside, f.range.min_open ? f.range.min : std::nextafter(f.range.min, -INFINITY), "the reader's lowest");
    }
    if (f.range.max < 1e300) {
      const double inside = f.range.max_open ? std::nextafter(f.range.max, -INFINITY) : f.range.max;
      probe(inside, f.range.max_open ? f.range.max : std::nextafter(f.range.max, INFINITY), "the reader's highest");
    }
  }
  return problems;
}

}  // namespace satsim::test
