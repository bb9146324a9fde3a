// _GridWorldCore: the C++ half of satsim.GridWorldEnv (python/satsim/gridworld.py adds the
// spaces and Gymnasium's attributes). The world is the one `satsim run` builds from the
// scenario (runner::build_worlds), stepped by grid::GridWorld::step with the env's Rng.
//
// Seeding, as the runner's learner of seed s: reset(seed=s) restarts the stream as
// Rng(derive_named_seed(s, "learn")); a start drawn from the open cells takes one
// rng.below(#open) draw, every step one uniform draw. Without a seed the stream goes on.
// Before any reset(seed=...) the stream is that of learner 0 of the chosen world of the
// scenario (satsim.learner_seed(scenario seed, world, 0)).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config/scenario.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "python/src/bindings.h"
#include "render/gridworld_picture.h"
#include "render/renderer.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/pictures.h"
#include "sim/gridworld/grid_world.h"

namespace py = pybind11;

namespace satsim::python {
namespace {

enum class StartMode { Open, Start };

StartMode parse_start(const std::string& s) {
  if (s == "open") return StartMode::Open;
  if (s == "start") return StartMode::Start;
  throw py::value_error("start must be 'open' (a uniformly drawn open cell, as the runner's learning epochs) or "
                        "'start' (the map's S cell, as its test trials), got '" + s + "'");
}

std::vector<config::Override> to_overrides(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<config::Override> out;
  for (const auto& [k, v] : pairs) out.push_back({k, v});
  return out;
}

constexpr std::size_t kPathKeep = 100000;  // render(): the episode's most recent cells

class GridWorldCore {
 public:
  // `source` is a scenario file path (is_file) or scenario text named `text_name`.
  GridWorldCore(const std::string& source, bool is_file, const std::string& text_name,
                const std::vector<std::pair<std::string, std::string>>& overrides, int world_index,
                std::int64_t max_episode_steps, const std::string& start, bool render,
                std::shared_ptr<Rng> rng)
      : start_mode_(parse_start(start)), render_(render) {
    const auto ov = to_overrides(overrides);
    const config::LoadedScenario loaded =
        is_file ? config::load_scenario(source, ov) : config::load_scenario_text(source, text_name, ".", ov);
    const auto* grid = std::get_if<config::GridScenario>(&loaded.spec);
    if (grid == nullptr)
      throw py::value_error(source + ": GridWorldEnv needs a gridworld scenario (mode = \"gridworld\")");
    scenario_ = *grid;
    std::vector<grid::GridWorld> worlds = runner::build_worlds(scenario_);
    if (world_index < 0 || static_cast<std::size_t>(world_index) >= worlds.size())
      throw py::value_error("world must be in [0, " + std::to_string(worlds.size()) + ") for this scenario, got " +
                            std::to_string(world_index));
    world_.emplace(std::move(worlds[static_cast<std::size_t>(world_index)]));
    // -1: no cap; -2: the scenario's learning_step_cap; else the cap itself (>= 1).
    if (max_episode_steps == -2) max_steps_ = scenario_.experiment.learning_step_cap;
    else if (max_episode_steps == -1) max_steps_ = 0;
    else if (max_episode_steps >= 1) max_steps_ = static_cast<std::uint64_t>(max_episode_steps);
    else throw py::value_error("max_episode_steps must be None or >= 1, got " + std::to_string(max_episode_steps));
    rng_ = rng ? std::move(rng)
               : std::make_shared<Rng>(derive_named_seed(runner::learner_seed(scenario_.seed, world_index, 0), "learn"));
  }

  py::tuple reset(py::object seed, py::object options) {
    StartMode mode = start_mode_;
    std::optional<std::uint32_t> cell;
    if (!options.is_none()) {
      if (!py::isinstance<py::dict>(options)) throw py::type_error("reset(options=...) must be a dict or None");
      for (auto item : py::reinterpret_borrow<py::dict>(options)) {
        const std::string key = py::str(item.first);
        if (key != "start")
          throw py::value_error("reset(options=...): unknown option '" + key + "' (GridWorldEnv knows 'start')");
        py::handle v = item.second;
        if (py::isinstance<py::str>(v)) mode = parse_start(v.cast<std::string>());
        else if (PyIndex_Check(v.ptr()) && !PyBool_Check(v.ptr())) cell = checked_start_cell(v.cast<std::int64_t>());
        else throw py::type_error("reset(options={'start': ...}) takes 'open', 'start' or a cell index");
      }
    }
    if (!seed.is_none()) rng_->reseed(derive_named_seed(seed_from_python(seed, "reset(seed=...)"), "learn"));
    const auto open = world_->open_cells();
    if (cell) state_ = *cell;
    else if (mode == StartMode::Start) state_ = world_->start_state();
    else state_ = open[rng_->below(static_cast<std::uint32_t>(open.size()))];
    steps_ = 0;
    episode_ = Episode::Running;
    path_.clear();
    if (render_) path_.push_back(state_);
    return py::make_tuple(state_, py::dict());
  }

  // The hot call: the 5-tuple is built with the C API (no pybind11 casts on the way out).
  py::object step(py::handle action) {
    const std::uint32_t a = checked_action(action);
    const grid::GridStep r = advance(a);
    PyObject* info = PyDict_New();
    if (info == nullptr) throw py::error_already_set();
    if (PyDict_SetItem(info, key_collided_.ptr(), r.collided ? Py_True : Py_False) != 0 ||
        PyDict_SetItem(info, key_hazard_.ptr(), r.hazard ? Py_True : Py_False) != 0) {
      Py_DECREF(info);
      throw py::error_already_set();
    }
    PyObject* t = PyTuple_New(5);
    if (t == nullptr) {
      Py_DECREF(info);
      throw py::error_already_set();
    }
    PyTuple_SET_ITEM(t, 0, PyLong_FromUnsignedLong(r.next));
    PyTuple_SET_ITEM(t, 1, PyFloat_FromDouble(r.reward));
    PyObject* term = r.terminal ? Py_True : Py_False;
    PyObject* trunc = episode_ == Episode::Truncated ? Py_True : Py_False;
    Py_INCREF(term);
    Py_INCREF(trunc);
    PyTuple_SET_ITEM(t, 2, term);
    PyTuple_SET_ITEM(t, 3, trunc);
    PyTuple_SET_ITEM(t, 4, info);
    return py::reinterpret_steal<py::object>(t);
  }

  // Steps through `actions` in order until they run out or the episode ends; returns
  // (observations, rewards, terminated, truncated) arrays of the steps taken.
  py::tuple step_many(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions) {
    if (actions.ndim() != 1) throw py::value_error("step_many(actions): actions must be a 1-D array of ints");
    const auto n = static_cast<std::size_t>(actions.shape(0));
    const std::int64_t* in = actions.data();
    for (std::size_t i = 0; i < n; ++i)
      if (in[i] < 0 || in[i] >= grid::kNumActions)
        throw py::value_error("step_many(actions): actions[" + std::to_string(i) + "] = " + std::to_string(in[i]) +
                              " is not an action in [0, 4)");
    if (episode_ != Episode::Running) throw_reset_needed();
    std::vector<std::int64_t> obs;
    std::vector<double> rew;
    obs.reserve(n);
    rew.reserve(n);
    std::size_t k = 0;
    bool terminated = false;
    for (; k < n && episode_ == Episode::Running; ++k) {
      const grid::GridStep r = advance(static_cast<std::uint32_t>(in[k]));
      obs.push_back(r.next);
      rew.push_back(r.reward);
      terminated = r.terminal;
    }
    py::array_t<std::int64_t> o(static_cast<py::ssize_t>(k));
    py::array_t<double> w(static_cast<py::ssize_t>(k));
    py::array_t<bool> te(static_cast<py::ssize_t>(k)), tr(static_cast<py::ssize_t>(k));
    std::copy(obs.begin(), obs.end(), o.mutable_data());
    std::copy(rew.begin(), rew.end(), w.mutable_data());
    std::fill(te.mutable_data(), te.mutable_data() + k, false);
    std::fill(tr.mutable_data(), tr.mutable_data() + k, false);
    if (k > 0 && terminated) te.mutable_data()[k - 1] = true;
    if (k > 0 && episode_ == Episode::Truncated) tr.mutable_data()[k - 1] = true;
    return py::make_tuple(o, w, te, tr);
  }

  // The world, the agent and the episode's path as an RGB array (H, W, 3) uint8, drawn by
  // render::render_gridworld as runner/gridworld/pictures.cpp draws a policy picture.
  py::array_t<std::uint8_t> render_rgb() {
    if (!renderer_) renderer_ = std::make_unique<render::Renderer>(64, 64);
    const grid::GridMap& map = world_->map();
    render::GridPicture pic = runner::world_picture(map);
    for (std::uint32_t c : path_) pic.trajectory.push_back({map.x_of(c), map.height - 1 - map.y_of(c)});
    if (episode_ == Episode::NotStarted) pic.trajectory.clear();
    render::GridPictureOptions opt = runner::picture_options(map);
    opt.title_px = 0;
    const render::Image img = render::render_gridworld(*renderer_, pic, opt);
    return rgb_array(img);
  }

  void close() { renderer_.reset(); }

  const grid::GridWorld& world() const { return *world_; }
  const config::GridScenario& scenario() const { return scenario_; }
  std::shared_ptr<Rng> rng() const { return rng_; }
  std::uint32_t state() const { return state_; }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t max_steps() const { return max_steps_; }
  bool render_enabled() const { return render_; }

 private:
  enum class Episode { NotStarted, Running, Terminated, Truncated };

  [[noreturn]] void throw_reset_needed() const {
    std::string why = episode_ == Episode::NotStarted ? "no episode has started"
                      : episode_ == Episode::Terminated
                          ? "the episode terminated (goal reached) at step " + std::to_string(steps_)
                          : "the episode was truncated at max_episode_steps = " + std::to_string(max_steps_);
    PyErr_SetString(reset_needed_type().ptr(), ("GridWorldEnv.step: " + why + "; call reset() first").c_str());
    throw py::error_already_set();
  }

  std::uint32_t checked_action(py::handle action) const {
    const long v = action_from_python(action, static_cast<long>(grid::kNumActions), "GridWorldEnv.step",
                                      "0 N, 1 S, 2 E, 3 W");
    if (episode_ != Episode::Running) throw_reset_needed();
    return static_cast<std::uint32_t>(v);
  }

  grid::GridStep advance(std::uint32_t a) {
    const grid::GridStep r = world_->step(state_, a, *rng_);
    ++steps_;
    state_ = r.next;
    if (r.terminal) episode_ = Episode::Terminated;
    else if (max_steps_ > 0 && steps_ >= max_steps_) episode_ = Episode::Truncated;
    if (render_) {
      if (path_.size() >= 2 * kPathKeep) path_.erase(path_.begin(), path_.begin() + kPathKeep);
      path_.push_back(state_);
    }
    return r;
  }

  std::uint32_t checked_start_cell(std::int64_t c) const {
    const auto open = world_->open_cells();
    if (c < 0 || std::find(open.begin(), open.end(), static_cast<std::uint32_t>(c)) == open.end())
      throw py::value_error("reset(options={'start': " + std::to_string(c) +
                            "}): the start must be an open cell (not an obstacle, hazard or the goal) of this map");
    return static_cast<std::uint32_t>(c);
  }

  config::GridScenario scenario_;
  std::optional<grid::GridWorld> world_;
  std::shared_ptr<Rng> rng_;
  StartMode start_mode_;
  bool render_;
  std::uint64_t max_steps_ = 0;  // 0: no cap
  std::uint32_t state_ = 0;
  std::uint64_t steps_ = 0;
  Episode episode_ = Episode::NotStarted;
  std::vector<std::uint32_t> path_;
  std::unique_ptr<render::Renderer> renderer_;
  py::str key_collided_{"collided"}, key_hazard_{"hazard"};
};

}  // namespace

void register_gridworld(py::module_& m) {
  py::class_<GridWorldCore>(m, "_GridWorldCore", py::dynamic_attr())
      .def(py::init<const std::string&, bool, const std::string&,
                    const std::vector<std::pair<std::string, std::string>>&, int, std::int64_t, const std::string&,
                    bool, std::shared_ptr<Rng>>(),
           py::arg("source"), py::arg("is_file"), py::arg("text_name"), py::arg("overrides"), py::arg("world"),
           py::arg("max_episode_steps"), py::arg("start"), py::arg("render"), py::arg("rng").none(true))
      .def("reset", &GridWorldCore::reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &GridWorldCore::step, py::arg("action"))
      .def("step_many", &GridWorldCore::step_many, py::arg("actions"))
      .def("_render_rgb", &GridWorldCore::render_rgb)
      .def("_close", &GridWorldCore::close)
      .def_property_readonly("rng", &GridWorldCore::rng)
      .def_property_readonly("state", &GridWorldCore::state)
      .def_property_readonly("elapsed_steps", &GridWorldCore::steps)
      .def_property_readonly("_max_steps", &GridWorldCore::max_steps)
      .def_property_readonly("num_states", [](const GridWorldCore& e) { return e.world().num_states(); })
      .def_property_readonly("start_state", [](const GridWorldCore& e) { return e.world().start_state(); })
      .def_property_readonly("goal_state", [](const GridWorldCore& e) { return e.world().goal_state(); })
      .def_property_readonly("open_cells",
                             [](const GridWorldCore& e) {
                               const auto o = e.world().open_cells();
                               return std::vector<std::uint32_t>(o.begin(), o.end());
                             })
      .def_property_readonly("width", [](const GridWorldCore& e) { return e.world().map().width; })
      .def_property_readonly("height", [](const GridWorldCore& e) { return e.world().map().height; })
      .def_property_readonly("rc", [](const GridWorldCore& e) { return e.world().rc(); })
      .def_property_readonly("rewards",
                             [](const GridWorldCore& e) {
                               const auto& r = e.world().rewards();
                               py::dict d;
                               d["goal"] = r.goal;
                               d["collision"] = r.collision;
                               d["step"] = r.step;
                               d["hazard"] = r.hazard;
                               return d;
                             })
      .def_property_readonly("map_text", [](const GridWorldCore& e) { return e.scenario().map_text; })
      .def_property_readonly("scenario_seed", [](const GridWorldCore& e) { return e.scenario().seed; })
      .def_property_readonly("scenario_toml",
                             [](const GridWorldCore& e) {
                               return config::effective_scenario_toml(config::ScenarioSpec{e.scenario()});
                             })
      .def(
          "cell_xy",
          [](const GridWorldCore& e, std::int64_t c) {
            if (c < 0 || c >= e.world().num_states()) throw py::value_error("cell_xy: no cell " + std::to_string(c));
            const auto i = static_cast<std::uint32_t>(c);
            return py::make_tuple(e.world().map().x_of(i), e.world().map().y_of(i));
          },
          py::arg("cell"), "(x, y) of a cell index: x east from 0, y north from 0 (the SOUTH row is y = 0).");
}

}  // namespace satsim::python
