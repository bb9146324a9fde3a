// C++ errors as Python exceptions:
//   satsim::InputError      -> satsim.InputError (a ValueError) with .file .line .column .key
//                              .detail; str() is the CLI's one line "file:line:col: key: message"
//   satsim::NumericalError  -> satsim.NumericalError (an ArithmeticError) with .where .problem
//   std::invalid_argument   -> ValueError (pybind11's own translation)
// and satsim.ResetNeeded (a RuntimeError): an environment stepped before reset() or after its
// episode ended.
#include <pybind11/pybind11.h>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace satsim::python {
namespace {

PyObject* g_input_error = nullptr;
PyObject* g_numerical_error = nullptr;
PyObject* g_reset_needed = nullptr;

PyObject* new_exception_type(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("satsim.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module holds the reference
  return type;
}

// Raises `type(message)` with the given attributes set on the instance.
void raise_with(PyObject* type, const std::string& message, const py::dict& attributes) {
  py::object instance = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", message.c_str()));
  if (!instance) throw py::error_already_set();
  for (auto item : attributes) py::setattr(instance, item.first, item.second);
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace

py::handle reset_needed_type() { return g_reset_needed; }

std::uint64_t seed_from_python(py::handle value, const char* what) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(std::string(what) + " must be an int in [0, 2**64), got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  py::int_ v = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!v) throw py::error_already_set();
  const unsigned long long u = PyLong_AsUnsignedLongLong(v.ptr());
  if (u == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + " must be an int in [0, 2**64), got " + std::string(py::repr(v)));
  }
  return u;
}

void register_errors(py::module_& m) {
  g_input_error = new_exception_type(
      m, "InputError", PyExc_ValueError,
      "Bad user input (a scenario file, an override, a table file): str() is the one-line located "
      "message of the satsim tool, \"file:line:col: key: message\"; attributes file, line, column "
      "(0 = unknown), key and detail.");
  g_numerical_error = new_exception_type(
      m, "NumericalError", PyExc_ArithmeticError,
      "A learned value or simulated quantity became NaN or infinite; attributes where and problem.");
  g_reset_needed = new_exception_type(
      m, "ResetNeeded", PyExc_RuntimeError,
      "An environment was stepped before reset() or after its episode ended (terminated or truncated).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::dict a;
      a["file"] = e.where().file;
      a["line"] = e.where().line;
      a["column"] = e.where().column;
      a["key"] = e.key();
      a["detail"] = e.detail();
      raise_with(g_input_error, e.what(), a);
    } catch (const NumericalError& e) {
      py::dict a;
      a["where"] = e.where();
      a["problem"] = e.problem();
      raise_with(g_numerical_error, e.what(), a);
    }
  });
}

}  // namespace satsim::python
