// The gridworld mode's key table (config/key_table.h): the field lists of
// config/gridworld_fields.h, and between them the rows of the keys read beside the lists
// (tables, paths, choices, lists), which are written here and nowhere else.

#include "config/gridworld_fields.h"
#include "config/key_table.h"

#include <string>
#include <vector>

namespace satsim::config {

std::vector<KeyRow> gridworld_key_rows() {
  const GridScenario s;
  const grid::CorridorWorldSpec corridor;
  std::vector<KeyRow> rows{
      {"[world]", "table", "required", "exactly one of `map`, `map_text`, `[world.random]`, `[world.corridor]`"},
      {"world.map", "path", "—", "map file, relative to the scenario file"},
      {"world.map_text", "text", "—", "the map inline (format in `maps/README.md`)"},
  };
  append_rows(rows, "world", s, kGridWorldFields);
  append_rows(rows, "world.random", s.random, kRandomWorldFields);
  append_rows(rows, "world.random", s, kRandomWorldCountFields);
  rows.push_back({"[world.corridor]", "table", "—",
                  "a member of the corridor-world family (`sim/gridworld/corridor_world.h`): start in the SW "
                  "corner, goal in the NE corner, one irregular wall across the centre with narrow corridors "
                  "through it. An empty table is the default member, chosen by the criteria in "
                  "`docs/results/corridor-family.md` (our choice, made before any run)"});
  append_rows(rows, "world.corridor", corridor, kCorridorWorldFields);
  rows.push_back({"world.corridor.wall", "choice", "`\"vertical\"`",
                  "vertical (runs south-north, splits west from east) or horizontal (the same world transposed)"});
  std::string positions;
  for (int p : corridor.corridor_positions) positions += (positions.empty() ? "[" : ", ") + std::to_string(p);
  rows.push_back({"world.corridor.corridor_positions", "cells (1-based)", positions + "]",
                  "each corridor's first row from the south (column from the west for a horizontal wall); "
                  "corridors may not overlap or touch"});
  rows.push_back({"world.corridor.jag_seed", "seed", std::to_string(corridor.jag_seed),
                  "any seed: draws the wall's row-to-row moves"});
  append_rows(rows, "rewards", s.rewards, kGridRewardFields);
  rows.push_back({"learner.algorithm` / `learner.algorithms", "name / list", "`[\"satisficing\"]`",
                  "satisficing, softmax, boltzmann, epsilon_greedy, greedy, normalized_softmax, "
                  "normalized_boltzmann; not both keys. `normalized_boltzmann` is an alternative to the paper's "
                  "Section 4.4 ablation `normalized_softmax`: Boltzmann at `learner.temperature` on mu_A - mu_R "
                  "instead of the `greedy_probability` softmax"});
  rows.push_back({"learner.alpha", "`\"paper\"` or number", "`\"paper\"`",
                  "Section 4.1's decay, or a constant in (0, 1]"});
  append_rows(rows, "learner", s.learner, kGridLearnerFields);
  append_rows(rows, "experiment", s.experiment, kGridExperimentFields);
  rows.push_back({"experiment.satisficing_test_rule", "choice", "`\"uniform\"`",
                  "how satisficing learners act in test trials (and the pictures' replayed trial): `uniform` over "
                  "the strongly satisficing set (Section 4: \"chose an action randomly from S\"), or "
                  "`largest_margin`, uniform over the set's actions of largest mu_A - mu_R (a departure, "
                  "`learner/test_rule.h`; `docs/results/satisficing-test-rule.md`). Other algorithms take their "
                  "greedy action under either"});
  rows.push_back({"output.tables", "choice", "`\"first\"`", "none, first, all"});
  append_rows(rows, "output", s, kGridOutputFields);
  return rows;
}

}  // namespace satsim::config
