#pragma once
// What `satsim sweep` and `satsim bench paper` share (defined in sweep_command.cpp).

#include <functional>
#include <string>

#include "app/progress_line.h"
#include "runner/sweep/runs.h"

namespace satsim::app {

// The progress of a sweep's runs on stderr (app/progress_line.h); empty when off.
std::function<void(const runner::SweepProgress&)> sweep_progress_line(ProgressMode mode);

// This executable's absolute path, as cluster scripts should call it; "satsim" (found on
// the PATH) where /proc/self/exe cannot be read.
std::string self_executable();

}  // namespace satsim::app
