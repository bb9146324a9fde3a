#pragma once
// Where the tool finds the scenario files it ships (scenarios/: sweeps/, paper/, maps/), never
// through a source folder compiled into the binary. The first of these that holds a
// `scenarios/` folder:
//   1. the --data-dir flag (a folder holding scenarios/, e.g. a source checkout or <prefix>/share/satsim)
//   2. $SATSIM_DATA_DIR (the same), then $SATSIM_SCENARIO_DIR (the scenarios/ folder itself; older name);
//      a variable that is set must name such a folder, or it is refused by its name
//   3. <folder of the executable>/../share/satsim: an install (<prefix>/bin/satsim); the build tree
//      has the same layout, as CMake links build/share/satsim/scenarios to the source's scenarios/
//   4. the current folder (running from a source checkout)

#include <filesystem>
#include <string>

namespace satsim::app {

// The scenarios/ folder; throws InputError at "<command line>" naming --data-dir when none is found.
std::filesystem::path scenario_data_dir(const std::string& data_dir_flag);

}  // namespace satsim::app
