#pragma once
// The plain keys of the gridworld scenario's tables (config/fields.h), one list per struct:
// the one list the reader, the effective scenario and the scenarios/README.md key table
// (config/key_table.h) use.
// Defaults are the structs' own. The map (map, map_text), the algorithms, alpha ("paper" or
// a number) and output.tables are read beside the lists.

#include <array>

#include "config/fields.h"
#include "config/gridworld_scenario.h"
#include "sim/gridworld/corridor_world.h"

namespace satsim::config {

// [world].
inline constexpr std::array kGridWorldFields{
    number("rc", &GridScenario::rc, open_closed(0.0, 1.0), "probability",
           "the intended move happens, else a slip"),
};

// [world.random]: the world's size, then how many such worlds (the scenario's own).
inline constexpr std::array kRandomWorldFields{
    integer("width", &grid::RandomWorldSpec::width, 2, 1024, "cells", "the world's width"),
    integer("height", &grid::RandomWorldSpec::height, 2, 1024, "cells", "the world's height"),
    integer("obstacles", &grid::RandomWorldSpec::obstacles, 0, 1 << 20, "cells", "and at most width x height - 2"),
};
inline constexpr std::array kRandomWorldCountFields{
    integer("worlds", &GridScenario::worlds, 1, 100000, "count",
            "random worlds, each with `experiment.learners` learners"),
};

// [world.corridor]: read only; the effective scenario holds the generated map.
inline constexpr std::array kCorridorWorldFields{
    integer("size_cells", &grid::CorridorWorldSpec::size_cells, 4, 1024, "cells", "the world is size x size"),
    integer("corridor_length_cells", &grid::CorridorWorldSpec::corridor_length_cells, 1, 1024, "cells",
            "the wall's thickness; the wall must leave the first and last columns open"),
    integer("corridor_width_cells", &grid::CorridorWorldSpec::corridor_width_cells, 1, 1024, "cells",
            "each corridor's width"),
    integer("jag_cells", &grid::CorridorWorldSpec::jag_cells, 0, 512, "cells",
            "the wall moves at most this far from the centre in any row, drawn from `jag_seed`; 0 = a straight wall"),
};

inline constexpr std::array kGridRewardFields{
    number("goal", &grid::GridRewards::goal, at_least(0.0), "reinforcer", "entering the goal, which ends the epoch"),
    number("collision", &grid::GridRewards::collision, closed(-1e9, 0.0), "reinforcer", "a wall or border bump"),
    number("step", &grid::GridRewards::step, closed(-1e9, 1e9), "reinforcer", "added to every step"),
    number("hazard", &grid::GridRewards::hazard, closed(-1e9, 0.0), "reinforcer", "entering a hazard cell"),
};

inline constexpr std::array kGridLearnerFields{
    number("gamma", &learner::LearnerParams::gamma, closed(0.0, 1.0), "", "the discount"),
    number("tremble_H", &learner::LearnerParams::tremble_H, at_least(0.0), "", "H, the tremble's scale at epoch 0; 0 = no tremble"),
    number("tremble_decay", &learner::LearnerParams::tremble_decay, open_closed(0.0, 1.0), "",
           "H_t = H decay^t, t = epoch"),
    number("caution_q", &learner::LearnerParams::caution_q, at_least(0.0), "", "satisficing means mu_A >= q mu_R"),
    number("greedy_probability", &learner::LearnerParams::greedy_probability, open_closed(0.0, 1.0), "probability",
           "softmax, normalized_softmax"),
    number("temperature", &learner::LearnerParams::temperature, above(0.0), "", "boltzmann, normalized_boltzmann"),
    number("epsilon", &learner::LearnerParams::epsilon, unit_interval(), "probability", "epsilon_greedy"),
    number("initial_value", &learner::LearnerParams::initial_value, at_least(0.0), "", "G = L at start"),
    number("q_initial_value", &learner::LearnerParams::q_initial_value, Range{}, "", "the Q-learners' Q at start"),
};

inline constexpr std::array kGridExperimentFields{
    integer("learners", &GridExperimentParams::learners, 1, 1000000, "count", "independent learners per world"),
    integer("epochs", &GridExperimentParams::epochs, 1, 100000000, "count", "learning epochs per learner"),
    integer("test_every", &GridExperimentParams::test_every, 1, 100000000, "epochs",
            "a test trial every this many epochs; at most `experiment.epochs`"),
    integer("learning_step_cap", &GridExperimentParams::learning_step_cap, 1, 1000000000, "steps",
            "a learning epoch stops here and is counted (`capped_learning_epochs`). The paper runs epochs until "
            "the goal; the default is only a safety net, far above its longest mean path (2100 steps). Smaller "
            "caps are the capped protocol (a departure; 2000 before 2026-12-17)"),
    integer("test_step_cap", &GridExperimentParams::test_step_cap, 1, 1000000000, "steps",
            "a test trial stops here, counts as not reaching the goal and is counted (`capped_test_trials`); "
            "a safety net as `learning_step_cap` (1000 before 2026-12-17)"),
    integer("steady_points", &GridExperimentParams::steady_points, 1, 1000000, "test points",
            "the steady state is the mean of the last this many"),
    integer("running_mean_points", &GridExperimentParams::running_mean_points, 1, 1000000, "test points",
            "convergence: a running mean of this many test points"),
    number("convergence_tolerance", &GridExperimentParams::convergence_tolerance, at_least(0.0), "fraction",
           "the running mean within this fraction of the steady state; 0 = the paper's 0.2/0.3/0.4 by rc"),
};

// [output]; tables is a choice, read beside it.
inline constexpr std::array kGridOutputFields{
    flag("pictures", &GridScenario::pictures, "policy and value pictures"),
    flag("figures", &GridScenario::figures, "`pictures/learning_curves.png`, linked from `report.md`"),
    number("checkpoint_every_s", &GridScenario::checkpoint_every_s, closed(0.0, 1e9), "s (wall)",
           "`satsim run` saves a checkpoint at most this often, at a learning-epoch boundary; 0 = only when "
           "stopped. Changes no result ([checkpoints](#checkpoints-and---resume))"),
};

}  // namespace satsim::config
