#pragma once
// A request to stop a long run, from SIGINT or SIGTERM (or a test).
//
// The handler only stores the signal number in a lock-free std::atomic (async-signal-safe);
// the loops of a run poll stop_requested() at cheap boundaries (a learning epoch, a
// decision, between runs), save what they have and throw StopRequested. The flag is
// process-wide by nature: a signal is delivered to the process, not to one object.
//
// StopRequested deliberately does not derive from std::exception: a stop is not an
// error, so it passes every `catch (const std::exception&)` of the failure paths up to
// the command, which reports it and exits with 128 + the signal (130 SIGINT, 143 SIGTERM).

#include <atomic>
#include <string>

namespace satsim {

namespace detail {
inline std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
}  // namespace detail

// The signal that asked to stop (0: none).
inline int stop_signal() { return detail::stop_signal.load(std::memory_order_relaxed); }
inline bool stop_requested() { return stop_signal() != 0; }

// What the handler does; tests call it directly. `signal` != 0.
void request_stop(int signal);
// Forgets a request (tests, and a process that runs again after a stop).
void clear_stop_request();

// Installs the handler for SIGINT and SIGTERM. Each handler resets itself on delivery
// (SA_RESETHAND), so a second Ctrl-C ends the process at once.
void install_stop_handlers();

// The process exit code of a stop by `signal`: 128 + signal.
inline int stop_exit_code(int signal) { return 128 + signal; }

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

struct StopRequested {
  int signal = 0;
};

// Throws StopRequested when a stop was requested.
inline void throw_if_stop_requested() {
  if (const int s = stop_signal(); s != 0) throw StopRequested{s};
}

}  // namespace satsim
