#pragma once
// The parts of the `_satsim` extension module, one per wrapped concept; module.cpp calls
// them in this order (later parts use the exception types and Rng of earlier ones).
// A new environment is one more register_* and one more file.

#include <cstdint>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace satsim::learner {
struct LearnerParams;
}
namespace satsim::render {
struct Image;
}

namespace satsim::python {

void register_errors(pybind11::module_& m);     // InputError, NumericalError, ResetNeeded
void register_rng(pybind11::module_& m);        // Rng, learner_seed, derive_named_seed
void register_gridworld(pybind11::module_& m);  // _GridWorldCore (GridWorldEnv's C++ half)
void register_learners(pybind11::module_& m);   // SatisficingLearner, QLearner, NormalizedSoftmaxLearner,
                                                // TryEveryActionFirst
void register_pedal(pybind11::module_& m);      // _PedalEnvCore (PedalEnv's C++ half)
void register_run(pybind11::module_& m);        // run, validate
void register_images(pybind11::module_& m);     // write_png

// Python exception classes made by register_errors.
pybind11::handle reset_needed_type();

// A seed from Python: an int in [0, 2**64) (numpy integers too). TypeError for other types,
// ValueError out of range; `what` names the argument in the message.
std::uint64_t seed_from_python(pybind11::handle value, const char* what);

// An env's action from Python: an int in [0, num_actions), numpy integers too, never a bool
// (action_argument.cpp). TypeError for other types, ValueError out of range; the messages
// start with `where` ("GridWorldEnv.step") and explain the actions by `meaning`.
long action_from_python(pybind11::handle action, long num_actions, const std::string& where,
                        const std::string& meaning);

// A rendered picture as the (height, width, 3) uint8 RGB array of an env's render()
// (image_array.cpp, with write_png, its way back to a file): the alpha channel dropped.
pybind11::array_t<std::uint8_t> rgb_array(const render::Image& image);

// The learner.* keys of a scenario as a dict of learner keyword arguments (learner_binding.cpp).
pybind11::dict learner_params_dict(const learner::LearnerParams& p);

}  // namespace satsim::python
