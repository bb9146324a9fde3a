#pragma once
// One learner chosen by Algorithm at run time, for runners: dispatch once per run with
// std::visit and call a template over TabularLearner inside, so the step itself stays a
// direct call.
//
//   AnyLearner learner = make_learner(Algorithm::Softmax, 256, 4, params);
//   std::visit([&](auto& l) { train(l, world, rng); }, learner);

#include <cstdint>
#include <variant>

#include "learner/algorithm.h"
#include "learner/learner_params.h"
#include "learner/normalized_softmax_learner.h"
#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"

namespace satsim::learner {

using AnyLearner = std::variant<SatisficingLearner, QLearner, NormalizedSoftmaxLearner>;

// Throws std::invalid_argument as the learners' constructors do.
AnyLearner make_learner(Algorithm algorithm, std::uint32_t num_states, std::uint32_t num_actions,
                        const LearnerParams& params);

}  // namespace satsim::learner
