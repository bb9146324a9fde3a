#pragma once
// What `satsim validate FILE` checks, for the tool and the Python package alike: a scenario
// file loads with the overrides and its worlds (or its car-following population) can be
// built; a file without `mode` that reads as a sweep file (it has a `base`) is checked as
// `satsim sweep` would: its base, axes and every run's scenario.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "config/toml_reader.h"

namespace satsim::runner {

// nullopt for a scenario file, the number of runs for a sweep file. Throws InputError at the
// first problem (std::invalid_argument and friends for what the model constructors refuse).
std::optional<std::size_t> validate_file(const std::string& file, const std::vector<config::Override>& overrides);

}  // namespace satsim::runner
