// satsim check: runs scenario files and compares them with their [expectations]
// (runner/check/check.h). Exit 0 all passed, 1 an expectation failed, 2 bad input.

#include <cstdio>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "runner/check/check.h"

namespace satsim::app {

int check_command(const CheckOptions& options) {
  runner::CheckOptions co;
  co.threads = resolve_threads(options.threads);
  co.update = options.update;
  std::vector<runner::ScenarioCheck> checks;
  for (const auto& f : options.files) {
    checks.push_back(runner::check_scenario(f, co));
    const auto& c = checks.back();
    if (!options.quiet)
      std::fprintf(stderr, "%s: %s (%.1f s)%s\n", f.c_str(), c.passed() ? "passed" : "FAILED", c.wall_seconds,
                   c.rewritten ? ", hashes rewritten" : "");
  }
  std::fputs(runner::format_check_table(checks).c_str(), stdout);
  if (!options.junit.empty()) {
    try {
      write_file_atomic(options.junit, runner::check_junit_xml(checks));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "satsim check: %s\n", e.what());
      return kExitBadInput;
    }
  }
  return runner::check_exit_code(checks);
}

}  // namespace satsim::app
