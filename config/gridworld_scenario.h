#pragma once
// The gridworld scenario: everything a Section 4 experiment depends on, with the
// paper's values as defaults. Loaded from TOML (scenarios/README.md documents every
// key) and written back out as the "effective scenario" of a run, which reproduces
// the run exactly when run alone.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "config/expectations.h"
#include "config/toml_reader.h"
#include "learner/algorithm.h"
#include "learner/learner_params.h"
#include "learner/test_rule.h"
#include "sim/gridworld/grid_world.h"
#include "sim/gridworld/random_world.h"

namespace satsim::config {

// The paper runs learning epochs and test trials until the goal; the default caps are only a
// safety net, far above its longest mean path (2100 steps), so a learner that never reaches
// the goal still ends. Smaller caps (the capped protocol) are an option.
inline constexpr int kSafetyStepCap = 1000000;

struct GridExperimentParams {
  int learners = 100;                 // K independent learners per world (the paper: 1000)
  int epochs = 20000;                 // E learning epochs per learner
  int test_every = 100;               // a test trial every N epochs (the paper: 100)
  int learning_step_cap = kSafetyStepCap;  // a learning epoch stops here (counted and reported)
  int test_step_cap = kSafetyStepCap;      // a test trial stops here; it then counts as not reaching the goal
  int steady_points = 10;             // steady state = mean of the last N test points (Section 4.3)
  int running_mean_points = 5;        // convergence: running mean of N test points ...
  double convergence_tolerance = 0;   // ... within this fraction of the steady state; 0 = the paper's
                                      // 0.2 / 0.3 / 0.4 for rc >= 0.99 / >= 0.9 / below
  // How satisficing learners act in test trials: the paper's uniform draw, or a departure
  // (learner/test_rule.h).
  learner::SatisficingTestRule satisficing_test_rule = learner::SatisficingTestRule::Uniform;
};

enum class TableOutput { None, First, All };

struct GridScenario {
  std::string name;
  std::uint64_t seed = 1;

  // World: a map (file or inline text) or random worlds (Section 4.3).
  std::string map_file;               // resolved path, empty when inline or random
  std::string map_text;               // the map itself (read from map_file when given)
  bool random_world = false;
  grid::RandomWorldSpec random;
  int worlds = 1;                     // number of random worlds (each gets `learners` learners)
  double rc = 0.9;                    // probability the intended move happens
  grid::GridRewards rewards;

  std::vector<learner::Algorithm> algorithms{learner::Algorithm::Satisficing};
  learner::LearnerParams learner;
  GridExperimentParams experiment;
  TableOutput tables = TableOutput::First;
  bool pictures = true;               // pictures/*.png of learner 0 of world 0 (runner/gridworld/pictures.h)
  bool figures = true;                // pictures/learning_curves.png (runner/gridworld/figures.h)
  double checkpoint_every_s = 60.0;   // `satsim run`: a checkpoint at most this often (wall seconds); 0 = only
                                      // on a stop. Does not change any result (runner/gridworld/checkpoint.h)
  Expectations expectations;         // checked by `satsim check`, not by `satsim run`
};

// The paper's convergence tolerance for a slip level (Section 4.3).
double paper_convergence_tolerance(double rc);

// Reads and checks a gridworld scenario from a parsed document. `base_dir` resolves
// a relative map path. Throws InputError on any problem.
GridScenario read_grid_scenario(const Document& doc, const std::filesystem::path& base_dir);

// The effective scenario as TOML: every key with its value, the map inline.
toml::table grid_scenario_to_toml(const GridScenario& s);

}  // namespace satsim::config
