#pragma once
// What `satsim sweep` and `satsim bench paper` share (defined in sweep_command.cpp).

#include <functional>
#include <string>

#include "runner/sweep_execution.h"

namespace satsim::app {

// A progress line with an ETA on stderr, only when stderr is a terminal (logs stay clean).
std::function<void(const runner::SweepProgress&)> sweep_progress_line(bool quiet);

// This executable's absolute path, as cluster scripts should call it.
std::string self_executable();

}  // namespace satsim::app
