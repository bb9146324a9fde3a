#pragma once
// What made a run, as its summary.json says: {"version": ..., "commit": ... or null}
// (summary.json is never hashed, so this may differ between builds).

#include <nlohmann/json.hpp>

#include "satsim/version.h"

namespace satsim::runner {

inline nlohmann::ordered_json made_by() {
  nlohmann::ordered_json j;
  j["version"] = kVersion;
  if (*kGitCommit != '\0') j["commit"] = kGitCommit;
  else j["commit"] = nullptr;
  return j;
}

}  // namespace satsim::runner
