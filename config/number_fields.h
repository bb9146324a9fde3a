#pragma once
// A scenario table's numeric keys, each written once: its key, the struct member it fills,
// its range and its unit. The reader checks a value against the range, the effective
// scenario writes the member back under the key, and tests/config/number_fields_test.cpp
// holds scenarios/README.md's rows to the same default, unit and range, so the three
// cannot drift apart.

#include <array>
#include <string_view>

#include <toml++/toml.h>

#include "config/toml_reader.h"

namespace satsim::config {

template <class S>
struct NumberField {
  std::string_view key;
  double S::*member;
  Range range;
  std::string_view unit;  // as scenarios/README.md's unit column says it
};

// Reads every field present in `sec` into `s` (absent keys keep s's value), in order, so
// errors come in the order the fields are listed.
template <class S, std::size_t N>
void read_number_fields(Section& sec, S& s, const std::array<NumberField<S>, N>& fields) {
  for (const NumberField<S>& f : fields) s.*f.member = sec.number(f.key, s.*f.member, f.range);
}

// Writes every field of `s` into `t` under its key.
template <class S, std::size_t N>
void write_number_fields(toml::table& t, const S& s, const std::array<NumberField<S>, N>& fields) {
  for (const NumberField<S>& f : fields) t.insert(f.key, s.*f.member);
}

}  // namespace satsim::config
