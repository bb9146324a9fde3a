// satsim.SatisficingLearner, satsim.QLearner, satsim.NormalizedSoftmaxLearner: the learner/
// classes with their own streams, range checks at the Python boundary and table files; and
// satsim.TryEveryActionFirst, the behaviour policy of the runner's pedal training
// (learner/policy.h), which draws from the learner's `rng`.
//
// Streams, as the runner's learner of seed s (runner/gridworld/experiment.cpp):
// act/update draw from Rng(derive_named_seed(s, "learn")) (the `rng` attribute; pass
// rng= to share a stream with an environment instead) and test_action from
// Rng(derive_named_seed(s, "test")), so test trials never perturb learning.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config/gridworld_fields.h"
#include "core/did_you_mean.h"
#include "core/rng.h"
#include "learner/algorithm.h"
#include "learner/finite_guard.h"
#include "learner/learner_params.h"
#include "learner/normalized_softmax_learner.h"
#include "learner/policy.h"
#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"
#include "learner/table_io.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace satsim::python {
namespace {

using learner::Algorithm;
using learner::LearnerParams;

// The learner.* keys of a scenario file (config/gridworld_fields.h) are the keyword
// arguments, with their names and meanings; alpha, read beside the list there, is "paper"
// or a number.
const std::vector<std::string>& param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"alpha"};
    for (const auto& f : config::kGridLearnerFields) n.emplace_back(f.key);
    return n;
  }();
  return names;
}

double number(py::handle v, const std::string& cls, const std::string& key) {
  if (PyBool_Check(v.ptr()) || !(PyFloat_Check(v.ptr()) || PyIndex_Check(v.ptr())))
    throw py::type_error(cls + ": " + key + " must be a number, got " +
                         std::string(py::str(py::type::handle_of(v).attr("__name__"))));
  return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

// Each kGridLearnerFields member is a double of LearnerParams.
double LearnerParams::*member_of(const config::Field<LearnerParams>& f) {
  return std::get<double LearnerParams::*>(f.member);
}

LearnerParams params_from(const py::kwargs& kw, const std::string& cls) {
  LearnerParams p;
  for (auto item : kw) {
    const std::string key = py::str(item.first);
    py::handle v = item.second;
    if (key == "alpha") {
      if (py::isinstance<py::str>(v)) {
        if (v.cast<std::string>() != "paper")
          throw py::value_error(cls + ": alpha must be \"paper\" (Section 4.1's decay) or a number in (0, 1]");
        p.alpha.kind = learner::AlphaSchedule::Kind::PaperDecay;
      } else {
        p.alpha.kind = learner::AlphaSchedule::Kind::Constant;
        p.alpha.constant_alpha = number(v, cls, key);
      }
      continue;
    }
    const auto& fields = config::kGridLearnerFields;
    const auto* f = std::find_if(fields.begin(), fields.end(), [&](const auto& field) { return field.key == key; });
    if (f == fields.end()) {
      std::string all;
      for (const auto& name : param_names()) all += (all.empty() ? "" : ", ") + name;
      throw py::type_error(cls + "(): unknown keyword argument '" + key + "'" + did_you_mean(key, param_names()) +
                           " (learner parameters: " + all + ")");
    }
    p.*member_of(*f) = number(v, cls, key);
  }
  if (const auto problem = learner::check_params(p))
    throw py::value_error(cls + ": " + problem->key + ": " + problem->message);
  return p;
}

py::dict params_dict(const LearnerParams& p) {
  py::dict d;
  if (p.alpha.kind == learner::AlphaSchedule::Kind::PaperDecay) d["alpha"] = "paper";
  else d["alpha"] = p.alpha.constant_alpha;
  for (const auto& f : config::kGridLearnerFields) d[py::str(std::string(f.key))] = p.*member_of(f);
  return d;
}

std::uint32_t count(std::int64_t n, const std::string& cls, const char* what, std::int64_t max) {
  if (n < 1 || n > max)
    throw py::value_error(cls + ": " + what + " must be in [1, " + std::to_string(max) + "], got " + std::to_string(n));
  return static_cast<std::uint32_t>(n);
}

py::array_t<double> table_copy(std::span<const double> values, std::uint32_t states, std::uint32_t actions) {
  py::array_t<double> a({static_cast<py::ssize_t>(states), static_cast<py::ssize_t>(actions)});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

void copy_into(std::span<double> dst, const py::array_t<double, py::array::c_style | py::array::forcecast>& src,
               std::uint32_t states, std::uint32_t actions, const char* name) {
  if (src.ndim() != 2 || src.shape(0) != states || src.shape(1) != actions)
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(states) + ", " +
                          std::to_string(actions) + ")");
  std::copy(src.data(), src.data() + dst.size(), dst.begin());
}

template <class L>
class PyLearner {
 public:
  PyLearner(L l, std::string cls, std::uint64_t seed, std::shared_ptr<Rng> rng)
      : l_(std::move(l)), cls_(std::move(cls)), seed_(seed),
        rng_(rng ? std::move(rng) : std::make_shared<Rng>(derive_named_seed(seed, "learn"))),
        test_rng_(std::make_shared<Rng>(derive_named_seed(seed, "test"))) {}

  void begin_epoch(std::int64_t t) {
    if (t < 0) throw py::value_error(cls_ + ".begin_epoch: the epoch must be >= 0, got " + std::to_string(t));
    l_.begin_epoch(static_cast<std::uint64_t>(t));
    epochs_trained_ = std::max(epochs_trained_, static_cast<std::uint64_t>(t) + 1);
  }
  std::uint32_t act(std::int64_t s) { return l_.explore(state(s, "act"), *rng_); }
  std::uint32_t test_action(std::int64_t s) { return l_.test_action(state(s, "test_action"), *test_rng_); }
  void update(std::int64_t s, std::int64_t a, double reward, std::int64_t next, bool terminal) {
    const auto st = state(s, "update"), nx = state(next, "update");
    if (a < 0 || a >= l_.num_actions())
      throw py::value_error(cls_ + ".update: action must be in [0, " + std::to_string(l_.num_actions()) + "), got " +
                            std::to_string(a));
    if (!std::isfinite(reward))  // max(0, NaN) is 0 in (2)-(3): a NaN would be learned as no reward
      throw py::value_error(cls_ + ".update: reward must be finite, got " + std::string(py::repr(py::float_(reward))));
    const auto ac = static_cast<std::uint32_t>(a);
    l_.update(st, ac, reward, nx, terminal, *rng_);
    learner::check_finite_update(l_.tables(), st, ac, [&] { return cls_ + ".update"; });
  }
  std::uint32_t exploration_set_size(std::int64_t s) const { return l_.exploration_set_size(state(s, "exploration_set_size")); }
  py::array_t<double> behaviour_probabilities(std::int64_t s) const {
    const auto p = l_.behaviour_probabilities(state(s, "behaviour_probabilities"));
    py::array_t<double> a(static_cast<py::ssize_t>(l_.num_actions()));
    std::copy(p.begin(), p.begin() + l_.num_actions(), a.mutable_data());
    return a;
  }

  void save(const std::string& path, std::optional<std::uint64_t> epochs) const {
    learner::TableFileHeader h;
    h.algorithm = algorithm();
    h.params = l_.params();
    h.seed = seed_;
    h.epochs_trained = epochs ? *epochs : epochs_trained_;
    learner::save_tables(path, h, l_.tables());
  }

  Algorithm algorithm() const {
    if constexpr (std::is_same_v<L, learner::SatisficingLearner>) return Algorithm::Satisficing;
    else return l_.exploration();
  }
  learner::StateId state(std::int64_t s, const char* method) const {
    if (s < 0 || s >= l_.num_states())
      throw py::value_error(cls_ + "." + method + ": state must be in [0, " + std::to_string(l_.num_states()) +
                            "), got " + std::to_string(s));
    return static_cast<learner::StateId>(s);
  }

  L l_;
  std::string cls_;
  std::uint64_t seed_;
  std::shared_ptr<Rng> rng_, test_rng_;
  std::uint64_t epochs_trained_ = 0;
};

template <class L>
using PyClass = py::class_<PyLearner<L>>;

// The members every learner has.
template <class L>
void bind_common(PyClass<L>& c) {
  using P = PyLearner<L>;
  c.def("begin_epoch", &P::begin_epoch, py::arg("epoch"),
        "Starts learning epoch t (0-based): alpha_t = alpha.at(t) and, for G/L learners, the tremble scale "
        "H_t = H * decay**t. Without a call the learner stays at epoch 0's schedule.")
      .def("act", &P::act, py::arg("state"),
           "The behaviour (exploring) policy's action at `state`; draws from `rng` (explore() in C++).")
      .def("explore", &P::act, py::arg("state"), "Alias of act().")
      .def("test_action", &P::test_action, py::arg("state"),
           "The test-trial policy's action at `state`; draws from the learner's test stream, never from `rng`.")
      .def("update", &P::update, py::arg("state"), py::arg("action"), py::arg("reward"), py::arg("next_state"),
           py::arg("terminal"),
           "Learns from one transition (`terminal`: next_state ended the episode, no future value). Raises "
           "satsim.NumericalError if a written entry is NaN or infinite.")
      .def("exploration_set_size", &P::exploration_set_size, py::arg("state"))
      .def("behaviour_probabilities", &P::behaviour_probabilities, py::arg("state"),
           "Probability of each action under act() at `state` (a new float64 array).")
      .def("save", &P::save, py::arg("path"), py::arg("epochs_trained") = py::none(),
           "Writes the tables in satsim's table format (learner/README.md), as `satsim run` writes "
           "tables/*.tables: algorithm, params, seed and epochs_trained (default: the highest epoch begun + 1).")
      .def_property_readonly("params", [](const P& p) { return params_dict(p.l_.params()); },
                             "The learner parameters as a dict (the learner.* keys of a scenario file).")
      .def_property_readonly("algorithm", [](const P& p) { return std::string(learner::algorithm_name(p.algorithm())); })
      .def_property_readonly("num_states", [](const P& p) { return p.l_.num_states(); })
      .def_property_readonly("num_actions", [](const P& p) { return p.l_.num_actions(); })
      .def_property_readonly("seed", [](const P& p) { return p.seed_; },
                             "The seed the learner's streams derive from (recorded by save()).")
      .def_property_readonly("rng", [](const P& p) { return p.rng_; },
                             "The learning stream (a satsim.Rng shared by reference).")
      .def_property_readonly("epochs_trained", [](const P& p) { return p.epochs_trained_; })
      .def_property_readonly("alpha", [](const P& p) { return p.l_.alpha(); }, "alpha_t of the current epoch.");
}

// G and L (or Q) as numpy arrays: each read returns a new (num_states, num_actions) float64
// COPY, so editing it changes nothing; set_tables() writes values back.
template <class L>
void bind_gain_loss(PyClass<L>& c) {
  using P = PyLearner<L>;
  c.def_property_readonly("G", [](const P& p) {
        return table_copy(p.l_.tables().g_values(), p.l_.num_states(), p.l_.num_actions());
      }, "G (gains, rewards only): a new (num_states, num_actions) float64 copy.")
      .def_property_readonly("L", [](const P& p) {
        return table_copy(p.l_.tables().l_values(), p.l_.num_states(), p.l_.num_actions());
      }, "L (losses, penalties only): a new (num_states, num_actions) float64 copy.")
      .def("set_tables",
           [](P& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& G,
              const py::array_t<double, py::array::c_style | py::array::forcecast>& L_values) {
             learner::Tables& t = p.l_.tables();
             copy_into(t.g_values(), G, p.l_.num_states(), p.l_.num_actions(), "G");
             copy_into(t.l_values(), L_values, p.l_.num_states(), p.l_.num_actions(), "L");
           },
           py::arg("G"), py::arg("L"), "Replaces G and L (arrays of shape (num_states, num_actions)).")
      .def("mu_A", [](const P& p, std::int64_t s) {
        const auto v = p.l_.tables().g_row(p.state(s, "mu_A"));
        const auto m = learner::normalise(v);
        return std::vector<double>(m.begin(), m.begin() + p.l_.num_actions());
      }, py::arg("state"), "Acceptability (4): G of `state` normalised to sum 1.")
      .def("mu_R", [](const P& p, std::int64_t s) {
        const auto v = p.l_.tables().l_row(p.state(s, "mu_R"));
        const auto m = learner::normalise(v);
        return std::vector<double>(m.begin(), m.begin() + p.l_.num_actions());
      }, py::arg("state"), "Rejectability (5): L of `state` normalised to sum 1.")
      .def_property_readonly("tremble", [](const P& p) { return p.l_.tremble(); }, "H_t of the current epoch.");
}

std::vector<std::uint32_t> members(learner::ActionMask m, std::uint32_t n) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t a = 0; a < n; ++a)
    if (learner::contains(m, a)) out.push_back(a);
  return out;
}

template <class L>
std::unique_ptr<PyLearner<L>> load_as(const std::string& path, py::object seed, const std::string& cls,
                                      bool (*accepts)(Algorithm)) {
  learner::TableFile f = learner::load_tables(path);
  if (!accepts(f.header.algorithm))
    throw py::value_error(cls + ".load: " + path + " holds " + std::string(learner::algorithm_name(f.header.algorithm)) +
                          " tables (load them with satsim.load_learner)");
  const std::uint64_t s = seed.is_none() ? f.header.seed : seed_from_python(seed, "seed");
  std::unique_ptr<PyLearner<L>> p;
  if constexpr (std::is_same_v<L, learner::SatisficingLearner>)
    p = std::make_unique<PyLearner<L>>(L(f.tables.num_states(), f.tables.num_actions(), f.header.params), cls, s, nullptr);
  else
    p = std::make_unique<PyLearner<L>>(L(f.tables.num_states(), f.tables.num_actions(), f.header.params,
                                         f.header.algorithm), cls, s, nullptr);
  p->l_.tables() = std::move(f.tables);
  p->epochs_trained_ = f.header.epochs_trained;
  return p;
}

Algorithm parse_exploration(const std::string& name, const std::string& cls, bool normalized) {
  const std::optional<Algorithm> a = learner::parse_algorithm(normalized && name.rfind("normalized_", 0) != 0
                                                                  ? "normalized_" + name : name);
  const bool ok = a && (normalized ? (*a == Algorithm::NormalizedSoftmax || *a == Algorithm::NormalizedBoltzmann)
                                   : learner::is_q_learning(*a));
  if (!ok)
    throw py::value_error(cls + ": exploration must be " +
                          (normalized ? std::string("'normalized_softmax' or 'normalized_boltzmann'")
                                      : std::string("'softmax', 'boltzmann', 'epsilon_greedy' or 'greedy'")) +
                          ", got '" + name + "'");
  return *a;
}

// The constructor of a learner that takes an exploration name, QLearner(num_states,
// num_actions=4, exploration=<default>, *, seed=0, rng=None, **params): one definition for
// both such classes, so their arguments, checks and messages cannot drift apart.
template <class L>
void bind_init_with_exploration(PyClass<L>& c, const std::string& cls, const char* default_exploration,
                                bool normalized, std::int64_t max_states, std::int64_t max_actions) {
  using P = PyLearner<L>;
  c.def(py::init([cls, normalized, max_states, max_actions](std::int64_t ns, std::int64_t na,
                                                            const std::string& exploration, py::handle seed,
                                                            std::shared_ptr<Rng> rng, const py::kwargs& kw) {
          const Algorithm a = parse_exploration(exploration, cls, normalized);
          const LearnerParams p = params_from(kw, cls);
          return std::make_unique<P>(
              L(count(ns, cls, "num_states", max_states), count(na, cls, "num_actions", max_actions), p, a), cls,
              seed_from_python(seed, "seed"), std::move(rng));
        }),
        py::arg("num_states"), py::arg("num_actions") = 4, py::arg("exploration") = default_exploration,
        py::kw_only(), py::arg("seed") = 0, py::arg("rng").none(true) = py::none());
}

const char* kTablesDoc = " Tables (G, L or Q) are read as numpy COPIES.";

template <class L>
learner::ActionId behaviour_action(learner::TryEveryActionFirst& b, std::uint32_t states, std::uint32_t actions,
                                   PyLearner<L>& p, std::int64_t s) {
  if (p.l_.num_states() != states || p.l_.num_actions() != actions)
    throw py::value_error("TryEveryActionFirst: made for " + std::to_string(states) + " states and " +
                          std::to_string(actions) + " actions, the learner has " +
                          std::to_string(p.l_.num_states()) + " and " + std::to_string(p.l_.num_actions()));
  return b(p.l_, p.state(s, "TryEveryActionFirst"), *p.rng_);
}

struct PyTryEveryActionFirst {
  learner::TryEveryActionFirst b;
  std::uint32_t states, actions;
  void check(std::int64_t s, std::int64_t a) const {
    if (s < 0 || s >= states) throw py::value_error("TryEveryActionFirst: state must be in [0, " + std::to_string(states) + ")");
    if (a < 0 || a >= actions) throw py::value_error("TryEveryActionFirst: action must be in [0, " + std::to_string(actions) + ")");
  }
};

}  // namespace

py::dict learner_params_dict(const LearnerParams& p) { return params_dict(p); }

void register_learners(py::module_& m) {
  const auto max_states = std::int64_t{1} << 31;
  const auto max_actions = static_cast<std::int64_t>(learner::kMaxActions);
  {
    using L = learner::SatisficingLearner;
    using P = PyLearner<L>;
    PyClass<L> c(m, "SatisficingLearner", (std::string(R"doc(
Satisficing Q-learning (Section 3 of the paper; learner/satisficing_learner.h).

SatisficingLearner(num_states, num_actions=4, *, seed=0, rng=None, **params): params are the
learner.* keys of a scenario file (gamma, alpha = "paper" or a number, tremble_H,
tremble_decay, caution_q, initial_value, ...), defaults the paper's. act() explores uniformly over
the strongly satisficing set; test_action() does the same on the test stream.)doc") + kTablesDoc).c_str());
    c.def(py::init([max_states, max_actions](std::int64_t ns, std::int64_t na, py::handle seed, std::shared_ptr<Rng> rng,
                                             const py::kwargs& kw) {
           const std::string cls = "SatisficingLearner";
           const LearnerParams p = params_from(kw, cls);
           return std::make_unique<P>(L(count(ns, cls, "num_states", max_states), count(na, cls, "num_actions", max_actions), p),
                                      cls, seed_from_python(seed, "seed"), std::move(rng));
         }),
         py::arg("num_states"), py::arg("num_actions") = 4, py::kw_only(), py::arg("seed") = 0,
         py::arg("rng").none(true) = py::none());
    bind_common(c);
    bind_gain_loss(c);
    c.def("strongly_satisficing", [](const P& p, std::int64_t s) {
       return members(p.l_.strongly_satisficing(p.state(s, "strongly_satisficing")), p.l_.num_actions());
     }, py::arg("state"), "The strongly satisficing set (1) of `state`, as a list of actions.")
        .def("largest_margin_action", [](const P& p, std::int64_t s) {
          return p.l_.largest_margin_action(p.state(s, "largest_margin_action"), *p.test_rng_);
        }, py::arg("state"),
        "The departure test rule (learner/test_rule.h, experiment.satisficing_test_rule = \"largest_margin\"): "
        "uniform over the strongly satisficing actions of largest mu_A - mu_R, drawn from the test stream as "
        "test_action() is.")
        .def("satisficing", [](const P& p, std::int64_t s) {
          return members(p.l_.satisficing(p.state(s, "satisficing")), p.l_.num_actions());
        }, py::arg("state"), "The satisficing set of `state` (mu_A >= caution_q * mu_R), as a list of actions.")
        .def("preferred_action", [](const P& p, std::int64_t s, std::int64_t preferred) {
          if (preferred < 0 || preferred >= p.l_.num_actions()) throw py::value_error("preferred_action: no action " + std::to_string(preferred));
          return p.l_.preferred_action(p.state(s, "preferred_action"), static_cast<learner::ActionId>(preferred));
        }, py::arg("state"), py::arg("preferred"), "The Section 5.2 deterministic rule at `state`.")
        .def("policy", [](const P& p, std::int64_t preferred) {
          if (preferred < 0 || preferred >= p.l_.num_actions()) throw py::value_error("policy: no action " + std::to_string(preferred));
          const learner::StatePolicy pol = learner::preferred_or_most_acceptable_policy(
              p.l_.tables(), p.l_.params().caution_q, static_cast<learner::ActionId>(preferred));
          return std::vector<learner::ActionId>(pol.actions().begin(), pol.actions().end());
        }, py::arg("preferred") = 0,
        "The Section 5.2 rule on every state (learner/policy.h, preferred_or_most_acceptable_policy), as the "
        "runner tests a pedal: `preferred` where it is strongly satisficing, else the satisficing action of "
        "maximal mu_A. A list of one action per state; no randomness.")
        .def_static("load", [](const std::string& path, py::object seed) {
          return load_as<L>(path, seed, "SatisficingLearner", [](Algorithm a) { return a == Algorithm::Satisficing; });
        }, py::arg("path"), py::arg("seed") = py::none(),
        "A learner with the tables, params and epochs_trained of a table file; its streams from `seed` "
        "(default: the seed the file records).");
  }
  {
    using L = learner::QLearner;
    using P = PyLearner<L>;
    PyClass<L> c(m, "QLearner", (std::string(R"doc(
Q-learning, the paper's baselines (learner/q_learner.h).

QLearner(num_states, num_actions=4, exploration="softmax", *, seed=0, rng=None, **params):
exploration is "softmax" (greedy_probability 0.925), "boltzmann" (temperature), "epsilon_greedy"
(epsilon) or "greedy"; test_action() and greedy_action() are greedy with a random tie-break.)doc") +
                                 kTablesDoc).c_str());
    bind_init_with_exploration(c, "QLearner", "softmax", false, max_states, max_actions);
    bind_common(c);
    c.def("greedy_action", &P::test_action, py::arg("state"), "Alias of test_action(): greedy on Q.")
        .def_property_readonly("Q", [](const P& p) {
          return table_copy(p.l_.tables().q_values(), p.l_.num_states(), p.l_.num_actions());
        }, "Q: a new (num_states, num_actions) float64 copy.")
        .def("set_tables", [](P& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& Q) {
          copy_into(p.l_.tables().q_values(), Q, p.l_.num_states(), p.l_.num_actions(), "Q");
        }, py::arg("Q"))
        .def_property_readonly("exploration", [](const P& p) { return std::string(learner::algorithm_name(p.l_.exploration())); })
        .def_static("load", [](const std::string& path, py::object seed) {
          return load_as<L>(path, seed, "QLearner", [](Algorithm a) { return learner::is_q_learning(a); });
        }, py::arg("path"), py::arg("seed") = py::none());
  }
  {
    using L = learner::NormalizedSoftmaxLearner;
    using P = PyLearner<L>;
    PyClass<L> c(m, "NormalizedSoftmaxLearner", (std::string(R"doc(
The Section 4.4 ablation (learner/normalized_softmax_learner.h): G and L as satisficing Q-learning,
exploration a softmax on mu_A - mu_R.

NormalizedSoftmaxLearner(num_states, num_actions=4, exploration="normalized_softmax", *, seed=0,
rng=None, **params); exploration "normalized_softmax" (the paper's) or "normalized_boltzmann".)doc") +
                                                 kTablesDoc).c_str());
    bind_init_with_exploration(c, "NormalizedSoftmaxLearner", "normalized_softmax", true, max_states, max_actions);
    bind_common(c);
    bind_gain_loss(c);
    c.def("greedy_action", &P::test_action, py::arg("state"), "Alias of test_action(): greedy on mu_A - mu_R.")
        .def("margins", [](const P& p, std::int64_t s) {
          const auto v = p.l_.margins(p.state(s, "margins"));
          return std::vector<double>(v.begin(), v.begin() + p.l_.num_actions());
        }, py::arg("state"))
        .def_property_readonly("exploration", [](const P& p) { return std::string(learner::algorithm_name(p.l_.exploration())); })
        .def_static("load", [](const std::string& path, py::object seed) {
          return load_as<L>(path, seed, "NormalizedSoftmaxLearner", [](Algorithm a) {
            return a == Algorithm::NormalizedSoftmax || a == Algorithm::NormalizedBoltzmann;
          });
        }, py::arg("path"), py::arg("seed") = py::none());
  }
  {
    using T = PyTryEveryActionFirst;
    py::class_<T>(m, "TryEveryActionFirst", R"doc(
The behaviour policy of the runner's pedal training (learner/policy.h): every action of a state is
tried `tries_per_action` times, in random order, before the learner's own act() takes over.

TryEveryActionFirst(num_states, num_actions, tries_per_action); behaviour(learner, state) -> action
draws from learner.rng (one below() draw while a state has an action short of its tries, else
act()'s own draws) and counts the try.)doc")
        .def(py::init([max_states, max_actions](std::int64_t ns, std::int64_t na, std::int64_t k) {
               const std::string cls = "TryEveryActionFirst";
               if (k < 0 || k > 0xffffffffLL)
                 throw py::value_error("TryEveryActionFirst: tries_per_action must be >= 0, got " + std::to_string(k));
               const auto s = count(ns, cls, "num_states", max_states), a = count(na, cls, "num_actions", max_actions);
               return T{learner::TryEveryActionFirst(s, a, static_cast<std::uint32_t>(k)), s, a};
             }),
             py::arg("num_states"), py::arg("num_actions"), py::arg("tries_per_action"))
        .def("__call__", [](T& t, PyLearner<learner::SatisficingLearner>& l, std::int64_t s) {
               return behaviour_action(t.b, t.states, t.actions, l, s);
             }, py::arg("learner"), py::arg("state"))
        .def("__call__", [](T& t, PyLearner<learner::QLearner>& l, std::int64_t s) {
               return behaviour_action(t.b, t.states, t.actions, l, s);
             }, py::arg("learner"), py::arg("state"))
        .def("__call__", [](T& t, PyLearner<learner::NormalizedSoftmaxLearner>& l, std::int64_t s) {
               return behaviour_action(t.b, t.states, t.actions, l, s);
             }, py::arg("learner"), py::arg("state"))
        .def("tries", [](const T& t, std::int64_t s, std::int64_t a) {
               t.check(s, a);
               return t.b.tries(static_cast<learner::StateId>(s), static_cast<learner::ActionId>(a));
             }, py::arg("state"), py::arg("action"))
        .def("visits", [](const T& t, std::int64_t s) {
               t.check(s, 0);
               return t.b.visits(static_cast<learner::StateId>(s));
             }, py::arg("state"), "Actions chosen in `state` so far.")
        .def("actions_tried", [](const T& t, std::int64_t s) {
               t.check(s, 0);
               return t.b.actions_tried(static_cast<learner::StateId>(s));
             }, py::arg("state"), "Distinct actions chosen in `state` at least once.");
  }
  m.def("_table_file_algorithm", [](const std::string& path) {
    return std::string(learner::algorithm_name(learner::load_tables(path).header.algorithm));
  });
}

}  // namespace satsim::python
