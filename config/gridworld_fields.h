#pragma once
// The plain keys of the gridworld scenario's tables (config/fields.h), one list per struct:
// the one list the reader, the effective scenario and the scenarios/README.md check use.
// Defaults are the structs' own. The map (map, map_text), the algorithms, alpha ("paper" or
// a number) and output.tables are read beside the lists.

#include <array>

#include "config/fields.h"
#include "config/gridworld_scenario.h"
#include "sim/gridworld/corridor_world.h"

namespace satsim::config {

// [world].
inline constexpr std::array kGridWorldFields{
    number("rc", &GridScenario::rc, open_closed(0.0, 1.0), "probability"),
};

// [world.random]: the world's size, then how many such worlds (the scenario's own).
inline constexpr std::array kRandomWorldFields{
    integer("width", &grid::RandomWorldSpec::width, 2, 1024, "cells"),
    integer("height", &grid::RandomWorldSpec::height, 2, 1024, "cells"),
    integer("obstacles", &grid::RandomWorldSpec::obstacles, 0, 1 << 20, "cells"),
};
inline constexpr std::array kRandomWorldCountFields{
    integer("worlds", &GridScenario::worlds, 1, 100000, "count"),
};

// [world.corridor]: read only; the effective scenario holds the generated map.
inline constexpr std::array kCorridorWorldFields{
    integer("size_cells", &grid::CorridorWorldSpec::size_cells, 4, 1024, "cells"),
    integer("corridor_length_cells", &grid::CorridorWorldSpec::corridor_length_cells, 1, 1024, "cells"),
    integer("corridor_width_cells", &grid::CorridorWorldSpec::corridor_width_cells, 1, 1024, "cells"),
    integer("jag_cells", &grid::CorridorWorldSpec::jag_cells, 0, 512, "cells"),
};

inline constexpr std::array kGridRewardFields{
    number("goal", &grid::GridRewards::goal, at_least(0.0), "reinforcer"),
    number("collision", &grid::GridRewards::collision, closed(-1e9, 0.0), "reinforcer"),
    number("step", &grid::GridRewards::step, closed(-1e9, 1e9), "reinforcer"),
    number("hazard", &grid::GridRewards::hazard, closed(-1e9, 0.0), "reinforcer"),
};

inline constexpr std::array kGridLearnerFields{
    number("gamma", &learner::LearnerParams::gamma, closed(0.0, 1.0)),
    number("tremble_H", &learner::LearnerParams::tremble_H, at_least(0.0)),
    number("tremble_decay", &learner::LearnerParams::tremble_decay, open_closed(0.0, 1.0)),
    number("caution_q", &learner::LearnerParams::caution_q, above(0.0)),
    number("greedy_probability", &learner::LearnerParams::greedy_probability, open_closed(0.0, 1.0), "probability"),
    number("temperature", &learner::LearnerParams::temperature, above(0.0)),
    number("epsilon", &learner::LearnerParams::epsilon, unit_interval(), "probability"),
    number("initial_value", &learner::LearnerParams::initial_value, at_least(0.0)),
    number("q_initial_value", &learner::LearnerParams::q_initial_value, Range{}),
};

inline constexpr std::array kGridExperimentFields{
    integer("learners", &GridExperimentParams::learners, 1, 1000000, "count"),
    integer("epochs", &GridExperimentParams::epochs, 1, 100000000, "count"),
    integer("test_every", &GridExperimentParams::test_every, 1, 100000000, "epochs"),
    integer("learning_step_cap", &GridExperimentParams::learning_step_cap, 1, 1000000000, "steps"),
    integer("test_step_cap", &GridExperimentParams::test_step_cap, 1, 1000000000, "steps"),
    integer("steady_points", &GridExperimentParams::steady_points, 1, 1000000, "test points"),
    integer("running_mean_points", &GridExperimentParams::running_mean_points, 1, 1000000, "test points"),
    number("convergence_tolerance", &GridExperimentParams::convergence_tolerance, at_least(0.0), "fraction"),
};

// [output]; tables is a choice, read beside it.
inline constexpr std::array kGridOutputFields{
    flag("pictures", &GridScenario::pictures),
    flag("figures", &GridScenario::figures),
    number("checkpoint_every_s", &GridScenario::checkpoint_every_s, closed(0.0, 1e9), "s (wall)"),
};

}  // namespace satsim::config
