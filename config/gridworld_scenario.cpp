#include "config/gridworld_scenario.h"

#include <iterator>

#include "config/gridworld_fields.h"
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
  read_fields(c, spec, kCorridorWorldFields);
  spec.horizontal = c.choice("wall", "vertical", {"vertical", "horizontal"}) == "horizontal";
  const std::vector<double> fallback(spec.corridor_positions.begin(), spec.corridor_positions.end());
  spec.corridor_positions.clear();
  for (double p : c.number_list("corridor_positions", fallback, closed(1.0, 1024.0))) {
    if (p != static_cast<double>(static_cast<int>(p))) c.fail("corridor_positions", "must be whole cells");
    spec.corridor_positions.push_back(static_cast<int>(p));
  }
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
  read_fields(world, s, kGridWorldFields);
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
    read_fields(r, s.random, kRandomWorldFields);
    if (s.random.obstacles > s.random.width * s.random.height - 2)
      r.fail("obstacles", "must leave the start and goal free: at most " +
                              std::to_string(s.random.width * s.random.height - 2));
    read_fields(r, s, kRandomWorldCountFields);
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
  read_fields(l, p, kGridLearnerFields);
  // alpha = "paper" (Section 4.1's decay) or a constant in (0, 1] (Section 5 uses 0.1).
  if (l.is_string("alpha")) {
    (void)l.choice("alpha", "paper", {"paper"});
    p.alpha.kind = learner::AlphaSchedule::Kind::PaperDecay;
  } else if (l.has("alpha")) {
    p.alpha.kind = learner::AlphaSchedule::Kind::Constant;
    p.alpha.constant_alpha = l.number("alpha", p.alpha.constant_alpha, open_closed(0.0, 1.0));
  }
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
    read_fields(*rw, s.rewards, kGridRewardFields);
    rw->finish();
  }
  if (auto l = root.section("learner")) read_learner(*l, s);

  if (auto e = root.section("experiment")) {
    GridExperimentParams& x = s.experiment;
    read_fields(*e, x, kGridExperimentFields);
    if (x.test_every > x.epochs) e->fail("test_every", "must not exceed experiment.epochs");
    const std::vector<std::string> rules(std::begin(learner::kSatisficingTestRuleNames),
                                         std::end(learner::kSatisficingTestRuleNames));
    x.satisficing_test_rule = *learner::parse_test_rule(e->choice("satisficing_test_rule", rules.front(), rules));
    e->finish();
  }
  if (auto o = root.section("output")) {
    const std::string t = o->choice("tables", "first", {"none", "first", "all"});
    s.tables = t == "none" ? TableOutput::None : t == "all" ? TableOutput::All : TableOutput::First;
    read_fields(*o, s, kGridOutputFields);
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
  toml::table world = fields_toml(s, kGridWorldFields);
  if (s.random_world) {
    toml::table random = fields_toml(s.random, kRandomWorldFields);
    write_fields(random, s, kRandomWorldCountFields);
    world.insert("random", std::move(random));
  } else {
    world.insert("map_text", s.map_text);  // inline, so the effective scenario stands alone
  }
  toml::array algorithms;
  for (auto a : s.algorithms) algorithms.push_back(std::string(learner::algorithm_name(a)));
  toml::table learner = fields_toml(s.learner, kGridLearnerFields);
  learner.insert("algorithms", algorithms);
  if (s.learner.alpha.kind == learner::AlphaSchedule::Kind::PaperDecay)
    learner.insert("alpha", "paper");
  else
    learner.insert("alpha", s.learner.alpha.constant_alpha);
  toml::table experiment = fields_toml(s.experiment, kGridExperimentFields);
  experiment.insert("satisficing_test_rule", std::string(learner::test_rule_name(s.experiment.satisficing_test_rule)));
  toml::table output = fields_toml(s, kGridOutputFields);
  output.insert("tables", s.tables == TableOutput::None ? "none" : s.tables == TableOutput::All ? "all" : "first");
  toml::table out{{"mode", "gridworld"},
                     {"name", s.name},
                     {"seed", static_cast<std::int64_t>(s.seed)},
                     {"world", world},
                     {"rewards", fields_toml(s.rewards, kGridRewardFields)},
                     {"learner", learner},
                     {"experiment", experiment},
                     {"output", output}};
  if (!s.expectations.empty()) out.insert("expectations", expectations_to_toml(s.expectations));
  return out;
}

}  // namespace satsim::config
