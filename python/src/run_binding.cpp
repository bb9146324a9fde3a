// satsim.run and satsim.validate: the runner code `satsim run` / `satsim validate` call
// (app/run_command.cpp), without the tool's progress lines, checkpoints and exit codes.
// The GIL is released while a run trains.
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config/scenario.h"
#include "core/input_error.h"
#include "python/src/bindings.h"
#include "runner/check/validate_file.h"
#include "runner/following/experiment.h"
#include "runner/following/outputs.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/pictures.h"
#include "runner/output/output_set.h"
#include "runner/output/run_folder.h"

namespace py = pybind11;

namespace satsim::python {
namespace {

using Pairs = std::vector<std::pair<std::string, std::string>>;

std::vector<config::Override> overrides_of(const Pairs& pairs) {
  std::vector<config::Override> out;
  for (const auto& [k, v] : pairs) out.push_back({k, v});
  return out;
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

// The outputs of one run of `file`; written into `out` (replaced whole, as `satsim run --out`
// does) unless it is empty. Returns summary.json's text.
std::string run_file(const std::string& file, const Pairs& set, int threads, const std::string& out, bool force) {
  namespace fs = std::filesystem;
  const config::LoadedScenario loaded = config::load_scenario(file, overrides_of(set));
  const std::string origin = runner::run_origin(file);
  if (!out.empty()) {
    runner::check_output_folder(out, "out");
    runner::check_run_folder(out, origin, {fs::path(file)}, force, "out");
  }
  py::gil_scoped_release release;
  runner::OutputSet files;
  if (const auto* grid = std::get_if<config::GridScenario>(&loaded.spec)) {
    if ((grid->pictures && grid->tables != config::TableOutput::None) || grid->figures)
      runner::check_picture_renderer();
    runner::ExperimentOptions eo;
    eo.threads = resolve_threads(threads);
    files = runner::gridworld_outputs(*grid, runner::run_grid_experiment(*grid, eo));
  } else {
    const auto& s = std::get<config::FollowingScenario>(loaded.spec);
    runner::FollowingOptions fo;
    fo.threads = resolve_threads(threads);
    files = runner::following_outputs(s, runner::run_following(s, fo));
  }
  if (!out.empty()) {
    files.add(runner::kOriginFile, origin + "\n");
    runner::replace_folder(out, files);
  }
  return files.files().at("summary.json");
}

}  // namespace

void register_run(py::module_& m) {
  m.def("_run", &run_file, py::arg("path"), py::arg("set"), py::arg("threads"), py::arg("out"), py::arg("force"));
  m.def(
      "_validate",
      [](const std::string& file, const Pairs& set) -> py::object {
        const auto runs = runner::validate_file(file, overrides_of(set));
        if (runs) return py::int_(*runs);
        return py::none();
      },
      py::arg("path"), py::arg("set"));
}

}  // namespace satsim::python
