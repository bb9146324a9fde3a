// satsim.Rng (core/rng.h: xoshiro256**, portable draws) and the seed derivations of the
// runner, so a Python loop can use exactly the streams `satsim run` uses.
#include <memory>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/rng.h"
#include "python/src/bindings.h"
#include "runner/gridworld/experiment.h"

namespace py = pybind11;

namespace satsim::python {

void register_rng(py::module_& m) {
  py::class_<Rng, std::shared_ptr<Rng>>(m, "Rng", R"doc(
A seeded random stream (xoshiro256**), the one every satsim learner and world draws from.

Rng(seed) expands seed (an int in [0, 2**64)) with splitmix64, as the C++ code does.
Environments and learners hold an Rng by reference: pass one object to both (``rng=``) to
make them draw from one stream in call order, as a `satsim run` learner and its world do.)doc")
      .def(py::init([](py::handle seed) { return std::make_shared<Rng>(seed_from_python(seed, "seed")); }),
           py::arg("seed"))
      .def("reseed", [](Rng& r, py::handle seed) { r.reseed(seed_from_python(seed, "seed")); }, py::arg("seed"),
           "Restarts the stream as Rng(seed) would.")
      .def("next_u64", &Rng::next_u64, "The next raw 64-bit output.")
      .def("uniform01", &Rng::uniform01, "Uniform on [0, 1), 53 random bits (one draw).")
      .def(
          "below",
          [](Rng& r, std::int64_t n) {
            if (n < 1 || n > 0xFFFFFFFFll) throw py::value_error("below(n): n must be in [1, 2**32), got " + std::to_string(n));
            return r.below(static_cast<std::uint32_t>(n));
          },
          py::arg("n"), "Uniform int in [0, n) (one draw).")
      .def_property(
          "state", [](const Rng& r) { return py::make_tuple(r.state()[0], r.state()[1], r.state()[2], r.state()[3]); },
          [](Rng& r, const std::array<std::uint64_t, 4>& s) { r.set_state(s); },
          "The generator state, a tuple of four 64-bit ints (assign to restore).")
      .def("__eq__", [](const Rng& a, const Rng& b) { return a == b; })
      .def("__repr__", [](const Rng& r) {
        return "satsim.Rng(state=(" + std::to_string(r.state()[0]) + ", " + std::to_string(r.state()[1]) + ", " +
               std::to_string(r.state()[2]) + ", " + std::to_string(r.state()[3]) + "))";
      });

  m.def(
      "learner_seed",
      [](py::handle root, int world, int learner) {
        if (world < 0 || learner < 0) throw py::value_error("learner_seed: world and learner must be >= 0");
        return runner::learner_seed(seed_from_python(root, "root_seed"), world, learner);
      },
      py::arg("root_seed"), py::arg("world") = 0, py::arg("learner") = 0,
      "The seed `satsim run` gives learner `learner` of world `world` for a scenario seed (recorded in its table "
      "files). Its learning stream is Rng(derive_named_seed(seed, 'learn')).");
  m.def(
      "derive_named_seed",
      [](py::handle root, const std::string& name, py::handle index) {
        return derive_named_seed(seed_from_python(root, "root"), name.c_str(), seed_from_python(index, "index"));
      },
      py::arg("root"), py::arg("name"), py::arg("index") = 0, "Seed of the named sub-stream of a root seed (core/rng.h).");
}

}  // namespace satsim::python
