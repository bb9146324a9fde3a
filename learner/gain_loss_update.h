#pragma once
// The G/L learning step shared by SatisficingLearner and NormalizedSoftmaxLearner
// (Sections 3.4, 3.6, 3.7):
//   v' = future_action(mu_A(s'), mu_R(s'), q)                        (6), skipped if s' terminal
//   G(a, s) <- (1 - alpha) G(a, s) + alpha (max(0, r)  + gamma G(v', s'))   (2)
//   L(a, s) <- (1 - alpha) L(a, s) + alpha (max(0, -r) + gamma L(v', s'))   (3)
//   L(a', s) += eta_a' for every action a' of s, eta_a' = tremble * U[0, 1) independently
// with the future terms 0 when s' is terminal. Draws num_actions uniforms from rng when
// tremble > 0 and none when it is 0. Results below kFlushToZeroBelow are stored as 0.
// Returns the strongly satisficing set of s' as it was before the update (0 when s' is
// terminal), which the satisficing learner reuses for its next explore at s'.

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "learner/learner_params.h"
#include "learner/satisficing_sets.h"
#include "learner/tables.h"
#include "learner/types.h"

namespace satsim::learner {

struct GainLossStep {
  double alpha = 0.0;    // alpha_t
  double gamma = 0.0;
  double tremble = 0.0;  // H_t
  double caution_q = 1.0;
};

// The step of epoch t: alpha_t = params.alpha.at(t), H_t = tremble_scale(params, t). The
// only state of a G/L learner besides its tables is this position in the schedules, so
// saving the tables and the epoch saves the learner (runner/gridworld/checkpoint.h).
inline GainLossStep gain_loss_step(const LearnerParams& params, std::uint64_t epoch) {
  return {params.alpha.at(epoch), params.gamma, tremble_scale(params, epoch), params.caution_q};
}

// G = L = params.initial_value, the start of both G/L learners (Figure 3).
inline Tables gain_loss_tables(std::uint32_t num_states, std::uint32_t num_actions, const LearnerParams& params) {
  return Tables(num_states, num_actions, TableKind::GainLoss, params.initial_value);
}

// max(0, r) and max(0, -r) of (2) and (3), except that a NaN reward stays NaN: std::max
// alone returns the 0, the NaN is learned as "no reward", and the finite guard that names
// the bad entry never fires.
inline double reward_part(double reward) { return std::isnan(reward) ? reward : std::max(0.0, reward); }
inline double penalty_part(double reward) { return std::isnan(reward) ? reward : std::max(0.0, -reward); }

inline ActionMask update_gain_loss(Tables& tables, const GainLossStep& step, StateId s, ActionId a, double reward,
                             StateId next, bool next_is_terminal, Rng& rng) {
  double future_g = 0.0, future_l = 0.0;
  ActionMask next_set = 0;
  if (!next_is_terminal) {
    const std::size_t n = tables.num_actions();
    const ActionValues muA = normalise(tables.g_row(next)), muR = normalise(tables.l_row(next));
    next_set = strongly_satisficing_set({muA.data(), n}, {muR.data(), n}, step.caution_q);
    const ActionId v = best_margin_member({muA.data(), n}, {muR.data(), n}, next_set);
    future_g = tables.g(next, v);
    future_l = tables.l(next, v);
  }
  double& g = tables.g(s, a);
  double& l = tables.l(s, a);
  g = flush_tiny((1.0 - step.alpha) * g + step.alpha * (reward_part(reward) + step.gamma * future_g));
  l = flush_tiny((1.0 - step.alpha) * l + step.alpha * (penalty_part(reward) + step.gamma * future_l));
  if (step.tremble > 0.0)
    for (double& l_value : tables.l_row(s)) l_value += step.tremble * rng.uniform01();
  return next_set;
}

}  // namespace satsim::learner
