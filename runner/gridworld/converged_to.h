#pragma once
// What a gridworld algorithm converged to. A learning curve can settle (the convergence
// epoch) in a steady state that fails: softmax at a small scale "converges" while it
// reaches the goal in 5 % of its test trials. So a convergence epoch is only ever reported
// with the steady reached fraction, and with what the steady state is.

#include <cstdio>
#include <optional>
#include <string>

#include "runner/gridworld/experiment.h"

namespace satsim::runner {

// A steady state "reaches the goal" when at least half of its test trials do: a majority,
// our choice (README.md, "Outputs").
inline constexpr double kGoalReachedThreshold = 0.5;

// "goal" or "no goal" by the steady reached fraction; nullopt when no world converged.
inline std::optional<std::string> converged_to(const AlgorithmResult& r) {
  if (r.worlds_converged == 0) return std::nullopt;
  return r.steady_reached_fraction >= kGoalReachedThreshold ? "goal" : "no goal";
}

// "converged at epoch 500 to no goal (reached 0.05)" or "never converged (reached 0.05)".
inline std::string convergence_text(const AlgorithmResult& r) {
  char buf[96];
  if (const auto to = converged_to(r))
    std::snprintf(buf, sizeof buf, "converged at epoch %ld to %s (reached %.2f)",
                  static_cast<long>(r.convergence_epoch_mean), to->c_str(), r.steady_reached_fraction);
  else
    std::snprintf(buf, sizeof buf, "never converged (reached %.2f)", r.steady_reached_fraction);
  return buf;
}

}  // namespace satsim::runner
