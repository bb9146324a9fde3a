#include "config/gridworld_scenario.h"

#include "config/resource_estimate.h"
#include "core/atomic_file.h"
#include "sim/gridworld/corridor_world.h"
#include "sim/gridworld/grid_map.h"

namespace satsim::config {
namespace {

std::vector<std::string> algorithm_names() {
  return {"satisficing", "softmax", "boltzmann", "epsilon_greedy", "greedy", "normalized_softmax",
          "normalized_boltzmann"};
}

// A member of the corridor-world family (sim/gridworld/corridor_world.h), generated here
// once; everything after the scenario sees only its map text.
void read_corridor(Section c, GridScenario& s) {
  grid::CorridorWorldSpec spec;
  spec.size_cells = static_cast<int>(c.integer("size_cells", spec.size_cells, 4, 1024));
  spec.horizontal = c.choice("wall", "vertical", {"vertical", "horizontal"}) == "horizontal";
  spec.corridor_length_cells =
      static_cast<int>(c.integer("corridor_length_cells", spec.corridor_length_cells, 1, 1024));
  spec.corridor_width_cells = static_cast<int>(c.integer("corridor_width_cells", spec.corridor_width_cells, 1, 1024));
  const std::vector<double> fallback(spec.corridor_positions.begin(), spec.corridor_positions.end());
  spec.corridor_positions.clear();
  for (double p : c.number_list("corridor_positions", fallback, closed(1.0, 1024.0))) {
    if (p != static_cast<double>(static_cast<int>(p))) c.fail("corridor_positions", "must be whole cells");
    spec.corridor_positions.push_back(static_cast<int>(p));
  }
  spec.jag_cells = static_cast<int>(c.integer("jag_cells", spec.jag_cells, 0, 512));
  spec.jag_seed = c.seed("jag_seed", spec.jag_seed);
  c.finish();
  try {
    s.map_text = grid::format_map(grid::generate_corridor_world(spec));
  } catch (const std::invalid_argument& e) {
    c.fail_here(e.what());
  }
  s.map_file.clear();
}

void read_world(Section& world, GridScenario& s, const std::filesystem::path& base_dir) {
  const bool has_map = world.has("map"), has_text = world.has("map_text"), has_random = world.has("random"),
             has_corridor = world.has("corridor");
  if (int(has_map) + int(has_text) + int(has_random) + int(has_corridor) != 1)
    world.fail_here("needs exactly one of map (a file), map_text (inline), [world.random] or [world.corridor]");
  s.rc = world.number("rc", s.rc, open_closed(0.0, 1.0));
  if (has_map) {
    const std::filesystem::path p = base_dir / world.text("map", "");
    s.map_file = p.lexically_normal().string();
    try {
      s.map_text = read_file(p);
      (void)grid::parse_map(s.map_text, s.map_file);  // errors name the map file and its line
    } catch (const ReadError& e) {
      world.fail("map", "cannot read map file " + s.map_file + ": " + e.reason());
    } catch (const InputError& e) {
      if (e.where().line > 0) throw;
      world.fail("map", "cannot read map file " + s.map_file);
    }
  } else if (has_text) {
    s.map_text = world.text("map_text", "");
    try {
      (void)grid::parse_map(s.map_text, "map_text");
    } catch (const InputError& e) {
      world.fail_in_text("map_text", e.where().line, e.where().column, e.detail());
    }
  } else if (has_corridor) {
    read_corridor(*world.section("corridor"), s);
  } else {
    Section r = *world.section("random");
    s.random_world = true;
    s.random.width = static_cast<int>(r.integer("width", s.random.width, 2, 1024));
    s.random.height = static_cast<int>(r.integer("height", s.random.height, 2, 1024));
    s.random.obstacles = static_cast<int>(r.integer("obstacles", s.random.obstacles, 0, 1 << 20));
    if (s.random.obstacles > s.random.width * s.random.height - 2)
      r.fail("obstacles", "must leave the start and goal free: at most " +
                              std::to_string(s.random.width * s.random.height - 2));
    s.worlds = static_cast<int>(r.integer("worlds", s.worlds, 1, 100000));
    r.finish();
  }
  world.finish();
}

void read_learner(Section& l, GridScenario& s) {
  learner::LearnerParams& p = s.learner;
  std::vector<std::string> names;
  if (l.has("algorithm") && l.has("algorithms")) l.fail("algorithms", "give algorithm or algorithms, not both");
  names = l.has("algorithm") ? std::vector<std::string>{l.choice("algorithm", "satisficing", algorithm_names())}
                             : l.text_list("algorithms", {"satisficing"});
  s.algorithms.clear();
  for (const auto& n : names) {
    const auto a = learner::parse_algorithm(n);
    if (!a) {
      std::string known;
      for (const auto& k : algorithm_names()) known += (known.empty() ? "" : ", ") + k;
      l.fail("algorithms", "unknown algorithm '" + n + "' (one of " + known + ")");
    }
    for (auto b : s.algorithms)
      if (b == *a) l.fail("algorithms", "algorithm '" + n + "' is listed twice");
    s.algorithms.push_back(*a);
  }
  p.gamma = l.number("gamma", p.gamma, closed(0.0, 1.0));
  // alpha = "paper" (Section 4.1's decay) or a constant in (0, 1] (Section 5 uses 0.1).
  if (l.is_string("alpha")) {
    (void)l.choice("alpha", "paper", {"paper"});
    p.alpha.kind = learner::AlphaSchedule::Kind::PaperDecay;
  } else if (l.has("alpha")) {
    p.alpha.kind = learner::AlphaSchedule::Kind::Constant;
    p.alpha.constant_alpha = l.number("alpha", p.alpha.constant_alpha, open_closed(0.0, 1.0));
  }
  p.tremble_H = l.number("tremble_H", p.tremble_H, at_least(0.0));
  p.tremble_decay = l.number("tremble_decay", p.tremble_decay, closed(0.0, 1.0));
  p.caution_q = l.number("caution_q", p.caution_q, above(0.0));
  p.greedy_probability = l.number("greedy_probability", p.greedy_probability, open_closed(0.0, 1.0));
  p.temperature = l.number("temperature", p.temperature, above(0.0));
  p.epsilon = l.number("epsilon", p.epsilon, unit_interval());
  p.initial_value = l.number("initial_value", p.initial_value, at_least(0.0));
  p.q_initial_value = l.number("q_initial_value", p.q_initial_value);
  if (const auto problem = learner::check_params(p)) l.fail(problem->key, problem->message);
  l.finish();
}

}  // namespace

double paper_convergence_tolerance(double rc) {
  if (rc >= 0.99) return 0.2;
  if (rc >= 0.9) return 0.3;
  return 0.4;
}

GridScenario read_grid_scenario(const Document& doc, const std::filesystem::path& base_dir) {
  GridScenario s;
  Section root = root_section(doc);
  (void)root.choice("mode", "gridworld", {"gridworld"});
  s.name = root.text("name", "");
  s.seed = root.seed("seed", s.seed);

  auto world = root.section("world");
  if (!world) root.fail("world", "is required (a [world] table with map, map_text, [world.random] or [world.corridor])");
  read_world(*world, s, base_dir);

  if (auto rw = root.section("rewards")) {
    s.rewards.goal = rw->number("goal", s.rewards.goal, at_least(0.0));
    s.rewards.collision = rw->number("collision", s.rewards.collision, closed(-1e9, 0.0));
    s.rewards.step = rw->number("step", s.rewards.step, closed(-1e9, 1e9));
    s.rewards.hazard = rw->number("hazard", s.rewards.hazard, closed(-1e9, 0.0));
    rw->finish();
  }
  if (auto l = root.section("learner")) read_learner(*l, s);

  if (auto e = root.section("experiment")) {
    GridExperimentParams& x = s.experiment;
    x.learners = static_cast<int>(e->integer("learners", x.learners, 1, 1000000));
    x.epochs = static_cast<int>(e->integer("epochs", x.epochs, 1, 100000000));
    x.test_every = static_cast<int>(e->integer("test_every", x.test_every, 1, 100000000));
    x.learning_step_cap = static_cast<int>(e->integer("learning_step_cap", x.learning_step_cap, 1, 1000000000));
    x.test_step_cap = static_cast<int>(e->integer("test_step_cap", x.test_step_cap, 1, 1000000000));
    x.steady_points = static_cast<int>(e->integer("steady_points", x.steady_points, 1, 1000000));
    x.running_mean_points = static_cast<int>(e->integer("running_mean_points", x.running_mean_points, 1, 1000000));
    x.convergence_tolerance = e->number("convergence_tolerance", x.convergence_tolerance, at_least(0.0));
    if (x.test_every > x.epochs) e->fail("test_every", "must not exceed experiment.epochs");
    e->finish();
  }
  if (auto o = root.section("output")) {
    const std::string t = o->choice("tables", "first", {"none", "first", "all"});
    s.tables = t == "none" ? TableOutput::None : t == "all" ? TableOutput::All : TableOutput::First;
    s.pictures = o->boolean("pictures", s.pictures);
    s.figures = o->boolean("figures", s.figures);
    s.checkpoint_every_s = o->number("checkpoint_every_s", s.checkpoint_every_s, closed(0.0, 1e9));
    o->finish();
  }
  s.expectations = read_expectations(doc, root);
  root.finish();
  check_grid_resources(s, root);  // what validates must also fit when it runs
  return s;
}

}  // namespace satsim::config

namespace satsim::config {

toml::table grid_scenario_to_toml(const GridScenario& s) {
  toml::table world;
  world.insert("rc", s.rc);
  if (s.random_world) {
    world.insert("random", toml::table{{"width", s.random.width},
                                       {"height", s.random.height},
                                       {"obstacles", s.random.obstacles},
                                       {"worlds", s.worlds}});
  } else {
    world.insert("map_text", s.map_text);  // inline, so the effective scenario stands alone
  }
  toml::array algorithms;
  for (auto a : s.algorithms) algorithms.push_back(std::string(learner::algorithm_name(a)));
  toml::table learner{{"algorithms", algorithms},
                      {"gamma", s.learner.gamma},
                      {"tremble_H", s.learner.tremble_H},
                      {"tremble_decay", s.learner.tremble_decay},
                      {"caution_q", s.learner.caution_q},
                      {"greedy_probability", s.learner.greedy_probability},
                      {"temperature", s.learner.temperature},
                      {"epsilon", s.learner.epsilon},
                      {"initial_value", s.learner.initial_value},
                      {"q_initial_value", s.learner.q_initial_value}};
  if (s.learner.alpha.kind == learner::AlphaSchedule::Kind::PaperDecay)
    learner.insert("alpha", "paper");
  else
    learner.insert("alpha", s.learner.alpha.constant_alpha);
  const GridExperimentParams& x = s.experiment;
  toml::table experiment{{"learners", x.learners},
                         {"epochs", x.epochs},
                         {"test_every", x.test_every},
                         {"learning_step_cap", x.learning_step_cap},
                         {"test_step_cap", x.test_step_cap},
                         {"steady_points", x.steady_points},
                         {"running_mean_points", x.running_mean_points},
                         {"convergence_tolerance", x.convergence_tolerance}};
  const char* tables = s.tables == TableOutput::None ? "none" : s.tables == TableOutput::All ? "all" : "first";
  toml::table out{{"mode", "gridworld"},
                     {"name", s.name},
                     {"seed", static_cast<std::int64_t>(s.seed)},
                     {"world", world},
                     {"rewards", toml::table{{"goal", s.rewards.goal},
                                             {"collision", s.rewards.collision},
                                             {"step", s.rewards.step},
                                             {"hazard", s.rewards.hazard}}},
                     {"learner", learner},
                     {"experiment", experiment},
                     {"output", toml::table{{"tables", tables},
                                            {"pictures", s.pictures},
                                            {"figures", s.figures},
                                            {"checkpoint_every_s", s.checkpoint_every_s}}}};
  if (!s.expectations.empty()) out.insert("expectations", expectations_to_toml(s.expectations));
  return out;
}

}  // namespace satsim::config
