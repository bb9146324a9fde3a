// _PedalEnvCore: the C++ half of satsim.PedalEnv (python/satsim/pedal.py adds the spaces and
// Gymnasium's attributes). The environment is sim/car/pedal_env.h's PedalEnv itself, its
// model and seeds those of runner/following/env.h, exactly as `satsim run` builds them for
// the training segment (train_pedal) or a subject's test segment (run_subject).
//
// Segments and episodes: a PedalEnv segment holds episodes; an EndEpisode collision ends one
// (`terminated`), the segment's clock ends the segment (`truncated`). reset() continues the
// segment (PedalEnv::reset()) after a terminated step with time left; any other reset, or
// options={"new_segment": True}, starts a segment (PedalEnv::reset(PedalSeeds)) with:
//   - seed=s: PedalSeeds{derive_named_seed(s, "pedal_sim"), derive_named_seed(s, "pedal_lead")};
//   - else the first segment: the scenario's own seeds (training_seeds / test_seeds);
//   - else a later one: PedalSeeds{derive_named_seed(previous.sim, "next_segment"),
//     derive_named_seed(previous.lead, "next_segment")}.
// A seed given after a terminated step also starts a new segment.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config/scenario.h"
#include "core/input_error.h"
#include "core/rng.h"
#include "python/src/bindings.h"
#include "render/car_scene.h"
#include "render/renderer.h"
#include "runner/following/env.h"
#include "runner/following/experiment.h"
#include "runner/following/training.h"
#include "sim/car/pedal_env.h"
#include "sim/car/sensors.h"

namespace py = pybind11;

namespace satsim::python {
namespace {

constexpr std::size_t kObsSize = 7;

class PedalEnvCore {
 public:
  // segment: "training", or "subject" with `subject` in [1, subjects] and `condition` "haptic" | "passive".
  PedalEnvCore(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides,
               const std::string& segment, std::int64_t subject, const std::string& condition, bool render) {
    std::vector<config::Override> ov;
    for (const auto& [k, v] : overrides) ov.push_back({k, v});
    const config::LoadedScenario loaded = config::load_scenario(path, ov);
    const auto* following = std::get_if<config::FollowingScenario>(&loaded.spec);
    if (following == nullptr)
      throw InputError({path, 0, 0}, "mode", "PedalEnv needs a car-following scenario (mode = \"car_following\")");
    s_ = *following;
    const std::vector<car::DriverProfile> population = runner::following_population(s_);
    if (segment == "training") {
      model_ = runner::training_env_model(s_, population[0]);
      scenario_seeds_ = runner::training_seeds(s_, population[0]);
    } else if (segment == "subject") {
      const auto n = static_cast<std::int64_t>(population.size()) - 1;
      if (subject < 1 || subject > n)
        throw py::value_error("PedalEnv: segment=('subject', i, ...): i must be in [1, " + std::to_string(n) +
                              "] (phases.test.subjects = " + std::to_string(n) + "), got " + std::to_string(subject));
      if (condition != "haptic" && condition != "passive")
        throw py::value_error("PedalEnv: segment=('subject', i, condition): condition must be 'haptic' or 'passive', got '" +
                              condition + "'");
      const car::DriverProfile& who = population[static_cast<std::size_t>(subject)];
      const bool haptic = condition == "haptic";
      const int position = haptic == runner::haptic_first(s_, who) ? 0 : 1;
      model_ = runner::test_env_model(s_, who, "subject " + std::to_string(who.index) + ", " + condition + " segment");
      scenario_seeds_ = runner::test_seeds(s_, who, position);
      position_ = position;
    } else {
      throw py::value_error("PedalEnv: segment must be 'training' or ('subject', i, 'haptic' | 'passive'), got '" +
                            segment + "'");
    }
    env_ = std::make_unique<car::PedalEnv>(model_);
    render_ = render;
  }

  py::tuple reset(py::object seed, py::object options) {
    bool new_segment = false;
    if (!options.is_none()) {
      if (!py::isinstance<py::dict>(options)) throw py::type_error("PedalEnv.reset(options=...) must be a dict or None");
      for (auto item : py::reinterpret_borrow<py::dict>(options)) {
        const std::string key = py::str(item.first);
        if (key != "new_segment")
          throw py::value_error("PedalEnv.reset(options=...): unknown option '" + key + "' (PedalEnv knows 'new_segment')");
        if (!PyBool_Check(item.second.ptr()))
          throw py::type_error("PedalEnv.reset(options={'new_segment': ...}) takes True or False");
        new_segment = item.second.cast<bool>();
      }
    }
    car::PedalObservation o;
    bool started = false;
    if (!seed.is_none()) {
      const std::uint64_t s = seed_from_python(seed, "reset(seed=...)");
      seeds_ = {derive_named_seed(s, "pedal_sim"), derive_named_seed(s, "pedal_lead")};
      started = true;
    } else if (!new_segment && phase_ == Phase::Terminated) {
      o = env_->reset();  // the segment goes on: the next episode
      ++episode_;
    } else {
      seeds_ = segments_ == 0 ? scenario_seeds_
                              : car::PedalSeeds{derive_named_seed(seeds_.sim, "next_segment"),
                                                derive_named_seed(seeds_.lead, "next_segment")};
      started = true;
    }
    if (started) {
      o = env_->reset(seeds_);
      ++segments_;
      episode_ = 0;
      decisions_ = 0;
    }
    phase_ = Phase::Running;
    episode_steps_ = 0;
    state_bin_ = o.state_bin;
    py::dict info;
    info["state_bin"] = o.state_bin;
    info["new_segment"] = started;
    info["episode"] = episode_;
    info["segment_time_s"] = env_->time_s();
    return py::make_tuple(observation(o), info);
  }

  py::tuple step(py::handle action) {
    const std::int32_t a = checked_action(action);
    const car::PedalStep d = env_->step(a);
    ++decisions_;
    episode_steps_ += d.steps;
    state_bin_ = d.next.state_bin;
    if (d.truncated) phase_ = Phase::Truncated;
    else if (d.terminated) phase_ = Phase::Terminated;
    py::dict info;
    info[k_state_bin_] = d.next.state_bin;
    info[k_state_] = d.state;
    info[k_reward_] = d.reward;
    info[k_penalty_] = d.penalty;
    info[k_complete_] = d.complete;
    info[k_collision_] = d.collision;
    info[k_steps_] = d.steps;
    info[k_end_time_] = d.end_time_s;
    info[k_effort_] = d.comfort.effort_N;
    info[k_reversal_] = d.comfort.reversal_rate_per_s;
    info[k_impedance_] = d.comfort.impedance_N;
    info[k_comfortable_] = d.comfort.comfortable();
    info[k_force_off_gas_] = d.force_off_gas;
    info[k_danger_share_] = d.danger_share;
    return py::make_tuple(observation(d.next), d.reinforcer, d.terminated, d.truncated, info);
  }

  // The current scene (render/car_scene.h, the runner's snapshot options) as (H, W, 3) uint8.
  py::array_t<std::uint8_t> render_rgb() {
    if (phase_ == Phase::NotStarted) throw_reset_needed("PedalEnv.render");
    render::SceneOptions opt;
    opt.width_px = s_.render.width;
    opt.height_px = s_.render.height;
    opt.camera = render::camera_kind(s_.render.camera).value();  // the loader checked the name
    opt.danger_headway_s = s_.phases.danger_headway_s;
    car::StepRecord rec = env_->sim().last_record();
    if (episode_steps_ == 0) {  // the episode's scene before its first step
      const car::WorldParams& w = model_.scene.world;
      rec = car::StepRecord{};
      rec.ego_speed_mps = rec.lead_speed_mps = w.initial_speed_mps;
      rec.gap_m = w.initial_gap_m;
      rec.lead_position_m = w.initial_gap_m + opt.lead_length_m;
      const car::SensorReading at_rest = car::sense(model_.scene.sensors, w.initial_gap_m, w.initial_speed_mps,
                                                    w.initial_speed_mps);
      rec.headway_s = at_rest.headway_s;
      rec.inverse_ttc_per_s = at_rest.inverse_ttc_per_s;
      rec.state_bin = at_rest.state_bin;
      rec.pedal_position = env_->sim().pedal_state().position;
      rec.eyes_on_road = 1;
    }
    if (!renderer_) renderer_ = std::make_unique<render::Renderer>(opt.width_px, opt.height_px);
    const render::Image img = render::render_snapshot(*renderer_, rec, opt);
    return rgb_array(img);
  }

  void close() { renderer_.reset(); }

  const config::FollowingScenario& scenario() const { return s_; }
  const car::PedalEnvModel& model() const { return model_; }
  const car::PedalEnv& env() const { return *env_; }
  car::PedalSeeds scenario_seeds() const { return scenario_seeds_; }
  car::PedalSeeds seeds() const { return seeds_; }
  std::int32_t state_bin() const { return state_bin_; }
  std::uint64_t decisions() const { return decisions_; }
  std::uint64_t episode() const { return episode_; }
  int position() const { return position_; }
  bool render_enabled() const { return render_; }
  std::uint32_t num_actions() const { return static_cast<std::uint32_t>(s_.pedal.haptic_forces_N.size()); }

 private:
  enum class Phase { NotStarted, Running, Terminated, Truncated };

  [[noreturn]] void throw_reset_needed(const std::string& where) const {
    const std::string why = phase_ == Phase::NotStarted ? "no segment has started"
                            : phase_ == Phase::Terminated
                                ? "the episode terminated (a collision ended it) at " + std::to_string(env_->time_s()) +
                                      " s; reset() continues the segment"
                                : "the segment's time is over (truncated at " + std::to_string(model_.duration_s) +
                                      " s); reset() starts a new segment";
    PyErr_SetString(reset_needed_type().ptr(), (where + ": " + why + "; call reset() first").c_str());
    throw py::error_already_set();
  }

  std::int32_t checked_action(py::handle action) const {
    const long v = action_from_python(action, static_cast<long>(num_actions()), "PedalEnv.step",
                                      "0 no force, 1 small, 2 large");
    if (phase_ != Phase::Running) throw_reset_needed("PedalEnv.step");
    return static_cast<std::int32_t>(v);
  }

  static py::array_t<double> observation(const car::PedalObservation& o) {
    py::array_t<double> a(static_cast<py::ssize_t>(kObsSize));
    double* p = a.mutable_data();
    p[0] = o.headway_s;
    p[1] = o.inverse_ttc_per_s;
    p[2] = o.ego_speed_mps;
    p[3] = o.lead_speed_mps;
    p[4] = o.gap_m;
    p[5] = o.pedal_position;
    p[6] = o.foot_force_N;
    return a;
  }

  config::FollowingScenario s_;
  car::PedalEnvModel model_;  // before env_: the env holds a reference to it
  std::unique_ptr<car::PedalEnv> env_;
  car::PedalSeeds scenario_seeds_, seeds_;
  int position_ = 0;
  bool render_ = false;
  Phase phase_ = Phase::NotStarted;
  std::int32_t state_bin_ = 0;
  std::uint64_t segments_ = 0, episode_ = 0, decisions_ = 0, episode_steps_ = 0;
  std::unique_ptr<render::Renderer> renderer_;
  py::str k_state_bin_{"state_bin"}, k_state_{"state"}, k_reward_{"reward"}, k_penalty_{"penalty"},
      k_complete_{"complete"}, k_collision_{"collision"}, k_steps_{"steps"}, k_end_time_{"end_time_s"},
      k_effort_{"effort_N"}, k_reversal_{"reversal_rate_per_s"}, k_impedance_{"impedance_N"},
      k_comfortable_{"comfortable"}, k_force_off_gas_{"force_off_gas"}, k_danger_share_{"danger_share"};
};

py::tuple seeds_tuple(const car::PedalSeeds& s) { return py::make_tuple(s.sim, s.lead); }

}  // namespace

void register_pedal(py::module_& m) {
  py::class_<PedalEnvCore>(m, "_PedalEnvCore", py::dynamic_attr())
      .def(py::init<const std::string&, const std::vector<std::pair<std::string, std::string>>&, const std::string&,
                    std::int64_t, const std::string&, bool>(),
           py::arg("path"), py::arg("overrides"), py::arg("segment"), py::arg("subject"), py::arg("condition"),
           py::arg("render"))
      .def("reset", &PedalEnvCore::reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &PedalEnvCore::step, py::arg("action"))
      .def("_render_rgb", &PedalEnvCore::render_rgb)
      .def("_close", &PedalEnvCore::close)
      .def_property_readonly("state_bin", &PedalEnvCore::state_bin, "The state bin the next decision starts in.")
      .def_property_readonly("num_states", [](const PedalEnvCore&) { return car::kStateCount; })
      .def_property_readonly("num_actions", &PedalEnvCore::num_actions)
      .def_property_readonly("decisions", &PedalEnvCore::decisions, "Decisions (steps) of the current segment.")
      .def_property_readonly("episode", &PedalEnvCore::episode, "0-based episode of the current segment.")
      .def_property_readonly("segment_time_s", [](const PedalEnvCore& e) { return e.env().time_s(); })
      .def_property_readonly("physics_steps", [](const PedalEnvCore& e) { return e.env().physics_steps(); })
      .def_property_readonly("duration_s", [](const PedalEnvCore& e) { return e.model().duration_s; })
      .def_property_readonly("dt_s", [](const PedalEnvCore& e) { return e.model().scene.world.dt_s; })
      .def_property_readonly("hold_s", [](const PedalEnvCore& e) {
        return py::make_tuple(e.model().hold.min_s, e.model().hold.max_s);
      }, "(min, max) seconds a decision holds its action (max 0: no cap).")
      .def_property_readonly("label", [](const PedalEnvCore& e) { return e.model().label; })
      .def_property_readonly("haptic_forces_N", [](const PedalEnvCore& e) { return e.scenario().pedal.haptic_forces_N; })
      .def_property_readonly("scenario_seeds", [](const PedalEnvCore& e) { return seeds_tuple(e.scenario_seeds()); },
                             "(sim, lead): the PedalSeeds the runner gives this segment.")
      .def_property_readonly("seeds", [](const PedalEnvCore& e) { return seeds_tuple(e.seeds()); },
                             "(sim, lead): the PedalSeeds of the current segment.")
      .def_property_readonly("segment_position", &PedalEnvCore::position,
                             "A test segment's position in its subject's order (0 first, 1 second); 0 for training.")
      .def_property_readonly("learner_seed", [](const PedalEnvCore& e) { return runner::following_learner_seed(e.scenario()); },
                             "The seed of the runner's pedal learner stream: Rng(learner_seed) drives its behaviour "
                             "policy and updates.")
      .def_property_readonly("learner_params", [](const PedalEnvCore& e) { return learner_params_dict(e.scenario().learner.params); },
                             "The scenario's learner.* parameters as SatisficingLearner keyword arguments.")
      .def_property_readonly("min_tries_per_action", [](const PedalEnvCore& e) { return e.scenario().learner.min_tries_per_action; })
      .def_property_readonly("scenario_seed", [](const PedalEnvCore& e) { return e.scenario().seed; })
      .def_property_readonly("_render_size", [](const PedalEnvCore& e) {
        return py::make_tuple(e.scenario().render.height, e.scenario().render.width);
      });
}

}  // namespace satsim::python
