#pragma once
// Progress on stderr (README.md, "Usage"): never in an output file, so outputs are the
// same bytes whatever the mode.
//   auto    a line rewritten in place when stderr is a terminal, nothing otherwise
//   always  also on a log (Slurm, CI): a line at most every kLogIntervalS, and the last one
//   never   nothing (--quiet)
// Each line has done/total, the rate and an ETA; the 100 % line is printed once.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace satsim::app {

enum class ProgressMode { Auto, Always, Never };
// "auto", "always" or "never" (checked by the command line); quiet means never.
ProgressMode progress_mode(const std::string& text, bool quiet);

// At most one line per 10 s on a log: a Slurm log of a day-long run stays readable.
inline constexpr double kLogIntervalS = 10.0;

using Clock = std::function<double()>;  // monotonic seconds

class ProgressLine {
 public:
  // `sink` receives the text to write (stderr in the tool, a string in tests).
  ProgressLine(ProgressMode mode, bool terminal, Clock clock, std::function<void(const std::string&)> sink);
  // A ProgressLine on stderr with the steady clock; `terminal`: whether stderr is one.
  static ProgressLine on_stderr(ProgressMode mode);

  bool enabled() const { return enabled_; }
  // Shows `done` of `total` `unit`s ("learners"), then `note` ("(1/4 runs)") beside the
  // count but not in the rate; without `eta_s`, the ETA is from the mean rate since the first call.
  // `carried` of `done` were finished before this process (a resumed checkpoint's): counted,
  // but not in the rate, whenever they appear.
  void show(std::size_t done, std::size_t total, const std::string& unit, std::optional<double> eta_s = std::nullopt,
            const std::string& note = "", std::size_t carried = 0);

 private:
  bool enabled_, terminal_;
  Clock clock_;
  std::function<void(const std::string&)> sink_;
  bool started_ = false, finished_ = false;
  double start_ = 0, last_line_ = 0;
  std::size_t first_gained_ = 0;  // done - carried at the first call
};

// "12s", "3.5min", "1.2h".
std::string format_duration(double seconds);

}  // namespace satsim::app
