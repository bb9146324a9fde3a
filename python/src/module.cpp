// The compiled half of the `satsim` package. python/satsim/__init__.py imports it and adds
// the pure-Python parts (spaces, GridWorldEnv's Gymnasium surface, the gymnasium wrapper).
#include <pybind11/pybind11.h>

#include "python/src/bindings.h"
#include "satsim/version.h"

PYBIND11_MODULE(_satsim, m) {
  m.doc() = "satsim: satisficing Q-learning testbed (compiled part; import satsim instead)";
  m.attr("__version__") = satsim::kVersion;
  satsim::python::register_errors(m);
  satsim::python::register_rng(m);
  satsim::python::register_gridworld(m);
  satsim::python::register_learners(m);
  satsim::python::register_pedal(m);
  satsim::python::register_run(m);
  satsim::python::register_images(m);
}
