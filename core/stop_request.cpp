#include "core/stop_request.h"

#include <csignal>

namespace satsim {
namespace {

extern "C" void on_stop_signal(int signal) { detail::stop_signal.store(signal, std::memory_order_relaxed); }

}  // namespace

void request_stop(int signal) { detail::stop_signal.store(signal, std::memory_order_relaxed); }

void clear_stop_request() { detail::stop_signal.store(0, std::memory_order_relaxed); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // second signal: the default action (end now)
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace satsim
