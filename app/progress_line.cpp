#include "app/progress_line.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace satsim::app {

ProgressMode progress_mode(const std::string& text, bool quiet) {
  if (quiet || text == "never") return ProgressMode::Never;
  return text == "always" ? ProgressMode::Always : ProgressMode::Auto;
}

std::string format_duration(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1fmin", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fh", s / 3600);
  return buf;
}

ProgressLine::ProgressLine(ProgressMode mode, bool terminal, Clock clock, std::function<void(const std::string&)> sink)
    : enabled_(mode == ProgressMode::Always || (mode == ProgressMode::Auto && terminal)),
      terminal_(terminal),
      clock_(std::move(clock)),
      sink_(std::move(sink)) {}

ProgressLine ProgressLine::on_stderr(ProgressMode mode) {
  const auto origin = std::chrono::steady_clock::now();
  return ProgressLine(
      mode, ::isatty(STDERR_FILENO) != 0,
      [origin] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count(); },
      [](const std::string& text) {
        std::fputs(text.c_str(), stderr);
        std::fflush(stderr);
      });
}

void ProgressLine::show(std::size_t done, std::size_t total, const std::string& unit, std::optional<double> eta_s,
                        const std::string& note, std::size_t carried) {
  if (!enabled_ || finished_) return;
  const double now = clock_();
  const std::size_t made = done - std::min(done, carried);  // by this process
  if (!started_) {
    started_ = true;
    start_ = last_line_ = now;
    first_gained_ = made;
  }
  const bool last = done >= total;
  if (!terminal_ && !last && now - last_line_ < kLogIntervalS) return;
  last_line_ = now;
  finished_ = last;
  const double elapsed = now - start_;
  const std::size_t gained = made - std::min(made, first_gained_);
  const double rate = elapsed > 0 ? static_cast<double>(gained) / elapsed : 0;  // per second
  if (!eta_s && gained > 0) eta_s = static_cast<double>(total - done) / rate;
  char buf[256];
  const std::string counted = note.empty() ? unit : unit + " " + note;
  std::snprintf(buf, sizeof buf, "%s  %zu/%zu %s  %5.1f%%  %.3g %s/min  elapsed %s  eta %s", terminal_ ? "\r" : "",
                done, total, counted.c_str(), total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0,
                rate * 60, unit.c_str(), format_duration(elapsed).c_str(),
                last ? "0s" : eta_s ? format_duration(*eta_s).c_str() : "?");
  sink_(std::string(buf) + (terminal_ && !last ? "   " : "\n"));
}

}  // namespace satsim::app
