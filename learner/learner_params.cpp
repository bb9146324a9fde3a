#include "learner/learner_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "learner/types.h"

namespace satsim::learner {

double AlphaSchedule::at(std::uint64_t epoch) const {
  if (kind == Kind::Constant) return constant_alpha;
  const double i = static_cast<double>(epoch);
  // For large i the exponential overflows to +inf and the sigmoid term becomes 0,
  // which is its limit: no special case needed.
  const double sigmoid = 0.25 / (1.0 + std::exp((i - 10000.0) / 2000.0));
  return std::max(1.0 / (i + 2.0), sigmoid);
}

std::optional<ParamProblem> check_params(const LearnerParams& p) {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(p.gamma, 0.0, 1.0)) return ParamProblem{"gamma", "must be in [0, 1]"};
  if (p.alpha.kind == AlphaSchedule::Kind::Constant &&
      !(in(p.alpha.constant_alpha, 0.0, 1.0) && p.alpha.constant_alpha > 0.0))
    return ParamProblem{"alpha_constant", "must be in (0, 1]"};
  if (!in(p.tremble_H, 0.0, 1e300)) return ParamProblem{"tremble_H", "must be finite and >= 0"};
  if (!(in(p.tremble_decay, 0.0, 1.0) && p.tremble_decay > 0.0))
    return ParamProblem{"tremble_decay", "must be in (0, 1]"};
  if (!in(p.caution_q, 0.0, 1e300)) return ParamProblem{"caution_q", "must be finite and >= 0"};
  if (!(in(p.greedy_probability, 0.0, 1.0) && p.greedy_probability > 0.0))
    return ParamProblem{"greedy_probability", "must be in (0, 1]"};
  if (!(in(p.temperature, 0.0, 1e300) && p.temperature > 0.0))
    return ParamProblem{"temperature", "must be finite and > 0"};
  if (!in(p.epsilon, 0.0, 1.0)) return ParamProblem{"epsilon", "must be in [0, 1]"};
  if (!in(p.initial_value, 0.0, 1e300)) return ParamProblem{"initial_value", "must be finite and >= 0"};
  if (!std::isfinite(p.q_initial_value)) return ParamProblem{"q_initial_value", "must be finite"};
  return std::nullopt;
}

void require_valid(const LearnerParams& params) {
  if (auto problem = check_params(params))
    throw std::invalid_argument("learner params: " + problem->key + ": " + problem->message);
}

double tremble_scale(const LearnerParams& params, std::uint64_t epoch) {
  const double h = params.tremble_H * std::pow(params.tremble_decay, static_cast<double>(epoch));
  return flush_tiny(h);
}

}  // namespace satsim::learner
