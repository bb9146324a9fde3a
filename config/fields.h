#pragma once
// A scenario table's plain keys, each written once: its key, the struct member it fills,
// its range, its unit and its doc. The reader checks a value against the range, the
// effective scenario writes the member back under the key, and scenarios/README.md's key
// tables are generated from the lists (config/key_table.h), so the three cannot drift apart.
// Keys whose value is not one member (choices, lists, files, keys that exclude each other)
// stay written out beside their table's list, and their README rows in config/*_keys.cpp.

#include <array>
#include <string_view>
#include <variant>

#include <toml++/toml.h>

#include "config/toml_reader.h"

namespace satsim::config {

template <class S>
struct Field {
  std::string_view key;
  std::variant<double S::*, int S::*, bool S::*> member;
  Range range;            // of a number or an integer (an integer's is closed)
  std::string_view unit;  // as scenarios/README.md's unit column says it
  std::string_view doc;   // what the key means, after its range in the README's key table
                          // (config/key_table.h)
};

template <class S>
constexpr Field<S> number(std::string_view key, double S::*member, Range range, std::string_view unit = "",
                          std::string_view doc = "") {
  return {key, member, range, unit, doc};
}
template <class S>
constexpr Field<S> integer(std::string_view key, int S::*member, int min, int max, std::string_view unit = "",
                           std::string_view doc = "") {
  return {key, member, closed(min, max), unit, doc};
}
template <class S>
constexpr Field<S> flag(std::string_view key, bool S::*member, std::string_view doc = "") {
  return {key, member, {}, "bool", doc};
}

// Reads every field present in `sec` into `s` (absent keys keep s's value), in order, so
// errors come in the order the fields are listed.
template <class S, std::size_t N>
void read_fields(Section& sec, S& s, const std::array<Field<S>, N>& fields) {
  for (const Field<S>& f : fields) {
    if (const auto* m = std::get_if<double S::*>(&f.member)) {
      s.*(*m) = sec.number(f.key, s.*(*m), f.range);
    } else if (const auto* i = std::get_if<int S::*>(&f.member)) {
      s.*(*i) = static_cast<int>(sec.integer(f.key, s.*(*i), static_cast<std::int64_t>(f.range.min),
                                             static_cast<std::int64_t>(f.range.max)));
    } else {
      const auto b = std::get<bool S::*>(f.member);
      s.*b = sec.boolean(f.key, s.*b);
    }
  }
}

// Writes every field of `s` into `t` under its key, as the type it is read as.
template <class S, std::size_t N>
void write_fields(toml::table& t, const S& s, const std::array<Field<S>, N>& fields) {
  for (const Field<S>& f : fields) std::visit([&](auto m) { t.insert(f.key, s.*m); }, f.member);
}

// A table of every field of `s`.
template <class S, std::size_t N>
toml::table fields_toml(const S& s, const std::array<Field<S>, N>& fields) {
  toml::table t;
  write_fields(t, s, fields);
  return t;
}

}  // namespace satsim::config
