#pragma once
// What `satsim merge` makes of a sweep's finished runs, in either mode
// (runner/sweep/gridworld_merge.h, runner/sweep/following_merge.h).

#include <map>
#include <string>

namespace satsim::runner {

struct SweepTables {
  std::string results_csv;
  std::string report_md;
  std::map<std::string, std::string> figures;  // pictures/by_<axis>.png -> PNG (runner/sweep/figures.h)
};

}  // namespace satsim::runner
