// The action argument of both envs' step(): one parse, so that GridWorldEnv and PedalEnv take
// the same Python values (int, numpy integers; never bool) with the same messages.

#include <string>

#include "python/src/bindings.h"

namespace py = pybind11;

namespace satsim::python {

long action_from_python(py::handle action, long num_actions, const std::string& where, const std::string& meaning) {
  PyObject* o = action.ptr();
  const std::string range = "[0, " + std::to_string(num_actions) + ") (" + meaning + ")";
  long v;
  if (PyLong_CheckExact(o)) {
    v = PyLong_AsLong(o);
    if (v == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      v = -2;  // too large for a long: out of range below
    }
  } else if (PyIndex_Check(o) && !PyBool_Check(o)) {  // numpy integers
    v = py::reinterpret_steal<py::int_>(PyNumber_Index(o)).cast<long>();
  } else {
    throw py::type_error(where + ": action must be an int in " + range + ", got " +
                         std::string(py::str(py::type::handle_of(action).attr("__name__"))) + " " +
                         std::string(py::repr(action)));
  }
  if (v < 0 || v >= num_actions)
    throw py::value_error(where + ": action must be in " + range + ", got " + std::string(py::repr(action)));
  return v;
}

}  // namespace satsim::python
