#include "runner/gridworld/pictures.h"

#include <unistd.h>

#include <algorithm>
#include <thread>

#include <gtest/gtest.h>

#include "config/resource_estimate.h"
#include "config/scenario.h"
#include "core/atomic_file.h"
#include "render/png_io.h"
#include "runner/gridworld/outputs.h"
#include "runner/gridworld/replay.h"
#include "sim/gridworld/grid_map.h"
#include "tests/runner/gridworld/figure1_tables.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kSource(SATSIM_SOURCE_DIR);

config::GridScenario figure1(const std::vector<config::Override>& extra = {}) {
  std::vector<config::Override> ov = {{"experiment.learners", "2"}, {"experiment.epochs", "2000"},
                                      {"world.rc", "1.0"}};
  ov.insert(ov.end(), extra.begin(), extra.end());
  return std::get<config::GridScenario>(
      config::load_scenario(kSource / "scenarios/gridworld/figure1.toml", ov).spec);
}

// PNG bytes -> pixels, through a file because render::read_png reads files.
render::PngFile decode(const std::string& png) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("satsim-picture-test-" + std::to_string(::getpid()) + ".png");
  write_file_atomic(p, png);
  render::PngFile f = render::read_png(p);
  std::filesystem::remove(p);
  return f;
}

TEST(GridworldPictures, WorldPictureHasNorthAtTheTop) {
  const render::GridPicture p = world_picture(figure1_map());
  ASSERT_EQ(p.width, 6);
  ASSERT_EQ(p.height, 4);
  EXPECT_EQ(p.cells[3 * 6 + 0], render::CellKind::start);     // map (0, 0), the SW corner: bottom row
  EXPECT_EQ(p.cells[2 * 6 + 5], render::CellKind::goal);      // map (5, 1)
  EXPECT_EQ(p.cells[3 * 6 + 4], render::CellKind::obstacle);  // map (4, 0)
  EXPECT_EQ(p.cells[1 * 6 + 3], render::CellKind::obstacle);  // map (3, 2)
}

TEST(GridworldPictures, GreedyArrowsAndTrajectoryFromQ) {
  const grid::GridMap m = figure1_map();
  const grid::GridWorld world(m, 1.0);
  const learner::Tables q = shortest_path_q(m);
  const auto mask = chosen_actions(learner::Algorithm::Greedy, q, {}, m);
  EXPECT_EQ(mask[3 * 6 + 3], render::kActNorth);  // map (3, 0)
  EXPECT_EQ(mask[3 * 6 + 0], render::kActEast);   // the start
  EXPECT_EQ(mask[2 * 6 + 5], 0);                  // the goal: no arrow
  EXPECT_EQ(mask[3 * 6 + 4], 0);                  // an obstacle: no arrow
  learner::Tables tie = q;
  tie.q(m.index(0, 0), grid::North) = 1.0;
  EXPECT_EQ(chosen_actions(learner::Algorithm::Greedy, tie, {}, m)[3 * 6 + 0], render::kActNorth | render::kActEast);

  const TrialReplay t = replay_test_trial(learner::Algorithm::Greedy, q, {}, world, 100, 1, learner::SatisficingTestRule::Uniform);
  const render::GridPicture p = policy_picture(learner::Algorithm::Greedy, q, {}, m, t);
  ASSERT_EQ(p.trajectory.size(), 7u);
  EXPECT_EQ(p.trajectory.front().x, 0);
  EXPECT_EQ(p.trajectory.front().y, 3);  // the start, bottom row of the picture
  EXPECT_EQ(p.trajectory.back().x, 5);
  EXPECT_EQ(p.trajectory.back().y, 2);   // the goal, second row from the bottom
  EXPECT_NE(p.title.find("6 steps, 0 collisions"), std::string::npos);
}

TEST(GridworldPictures, NormalizedPolicyIsGreedyOnTheMargin) {
  const grid::GridMap m = figure1_map();
  learner::Tables t(m.num_cells(), 4, learner::TableKind::GainLoss, 1.0);
  const std::uint32_t s = m.index(1, 1);
  // mu_A = (0.4, 0.2, 0.2, 0.2), mu_R = (0.1, 0.3, 0.3, 0.3): North has the largest margin.
  t.g(s, grid::North) = 2.0;
  t.l(s, grid::North) = 1.0 / 3.0;
  const auto mask = chosen_actions(learner::Algorithm::NormalizedSoftmax, t, {}, m);
  EXPECT_EQ(mask[2 * 6 + 1], render::kActNorth);
  EXPECT_EQ(mask[2 * 6 + 2], render::kActNorth | render::kActSouth | render::kActEast | render::kActWest);
}

// The paper's worked case (Section 3.5): a satisficing learner trained without slip keeps
// only Up in the lower-right cell, and the picture draws just that arrow there.
TEST(GridworldPictures, Figure1LowerRightCellArrowPointsNorth) {
  const config::GridScenario s = figure1();
  const auto results = run_grid_experiment(s, {});
  const OutputSet out = gridworld_outputs(s, results);
  ASSERT_TRUE(out.contains("pictures/satisficing_policy.png"));
  ASSERT_TRUE(out.contains("pictures/satisficing_values.png"));

  const grid::GridMap m = figure1_map();
  EXPECT_EQ(chosen_actions(learner::Algorithm::Satisficing, results[0].tables[0], s.learner, m)[3 * 6 + 5],
            render::kActNorth);

  const render::PngFile png = decode(out.files().at("pictures/satisficing_policy.png"));
  const render::GridPictureOptions opt = picture_options(m);
  const render::GridLayout l = render::grid_layout(world_picture(m), opt);
  ASSERT_EQ(opt.cell_px, 80);
  EXPECT_EQ(png.width_px, l.width_px);
  EXPECT_EQ(png.height_px, l.height_px);
  // Lower-right cell: picture column 5, row 3. The arrow's shaft runs from the centre up
  // 0.26 cells (21 px) and its head to 0.40 cells (32 px).
  const int cx = l.grid_x_px + 5 * l.cell_px + l.cell_px / 2, cy = l.grid_y_px + 3 * l.cell_px + l.cell_px / 2;
  EXPECT_EQ(png.image.at(cx, cy - 10), render::kGridArrow);
  EXPECT_EQ(png.image.at(cx, cy - 28), render::kGridArrow);
  EXPECT_EQ(png.image.at(cx, cy + 20), render::kGridOpen);
  EXPECT_EQ(png.image.at(cx + 20, cy), render::kGridOpen);
  EXPECT_EQ(png.image.at(cx - 20, cy), render::kGridOpen);
}

TEST(GridworldPictures, SameBytesOnOneAndTwoThreadsAndTwice) {
  const config::GridScenario s =
      figure1({{"world.rc", "0.9"}, {"learner.algorithms", "[\"satisficing\", \"softmax\", \"normalized_softmax\"]"}});
  ExperimentOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = gridworld_pictures(s, run_grid_experiment(s, one));
  const auto b = gridworld_pictures(s, run_grid_experiment(s, two));
  ASSERT_EQ(a.size(), 6u);
  EXPECT_TRUE(a == b);
  const auto results = run_grid_experiment(s, one);
  EXPECT_TRUE(gridworld_pictures(s, results) == gridworld_pictures(s, results));
}

TEST(GridworldPictures, SameBytesWhenDrawnOnTwoThreadsAtOnce) {
  // Sweeps write the outputs of several runs at once: each drawing has its own context.
  const config::GridScenario s = figure1({{"learner.algorithms", "[\"satisficing\", \"softmax\"]"}});
  const auto results = run_grid_experiment(s, {});
  const auto serial = gridworld_pictures(s, results);
  std::map<std::string, std::string> a, b;
  std::thread ta([&] { a = gridworld_pictures(s, results); });
  std::thread tb([&] { b = gridworld_pictures(s, results); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a == serial);
  EXPECT_TRUE(b == serial);
}

TEST(GridworldPictures, ValuesHaveTwoPanelsForGainLossAndOneForQ) {
  const config::GridScenario s = figure1({{"learner.algorithms", "[\"satisficing\", \"greedy\"]"},
                                          {"experiment.epochs", "200"}});
  const auto files = gridworld_pictures(s, run_grid_experiment(s, {}));
  const grid::GridMap m = figure1_map();
  render::GridPicture heat = world_picture(m);
  heat.heat.assign(4 * heat.cells.size(), 0.0);
  const int panel_w = render::grid_layout(heat, picture_options(m)).width_px;
  EXPECT_EQ(decode(files.at("pictures/satisficing_values.png")).width_px, 2 * panel_w);
  EXPECT_EQ(decode(files.at("pictures/greedy_values.png")).width_px, panel_w);
  const auto panels = value_pictures(learner::Algorithm::Satisficing,
                                     run_grid_experiment(s, {})[0].tables[0], m);
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].heat_title, "μA");
  EXPECT_EQ(panels[1].heat_title, "μR");
}

TEST(GridworldPictures, HeatRangeIsThatOfTheCellsTheAgentActsIn) {
  const grid::GridMap m = figure1_map();
  learner::Tables q = shortest_path_q(m);  // values 0 and 1 where the agent acts
  for (std::uint32_t a = 0; a < 4; ++a) {
    q.q(m.goal, a) = 10.0;                 // never updated in a run; must not stretch the scale
    q.q(m.index(4, 0), a) = -5.0;          // an obstacle
  }
  q.q(m.goal, grid::South) = -3.0;
  const auto panels = value_pictures(learner::Algorithm::Greedy, q, m);
  ASSERT_EQ(panels.size(), 1u);
  const auto& h = panels[0].heat;
  EXPECT_EQ(*std::min_element(h.begin(), h.end()), 0.0);
  EXPECT_EQ(*std::max_element(h.begin(), h.end()), 1.0);
  EXPECT_EQ(h[4 * (2 * 6 + 5) + grid::North], 1.0);  // the goal, clamped
  EXPECT_EQ(h[4 * (2 * 6 + 5) + grid::South], 0.0);
  EXPECT_EQ(h[4 * (3 * 6 + 4) + grid::East], 0.0);   // the obstacle: the lowest value
  EXPECT_EQ(h[4 * (3 * 6 + 0) + grid::East], 1.0);   // the start: its own value
}

TEST(GridworldPictures, OffWhenTheScenarioSaysSoOrNoTablesAreKept) {
  const config::GridScenario off = figure1({{"output.pictures", "false"}, {"experiment.epochs", "100"}});
  EXPECT_FALSE(off.pictures);
  const OutputSet a = gridworld_outputs(off, run_grid_experiment(off, {}));
  EXPECT_FALSE(a.contains("pictures/satisficing_policy.png"));
  EXPECT_EQ(config::grid_scenario_to_toml(off)["output"]["pictures"].value<bool>(), std::optional<bool>(false));

  const config::GridScenario none = figure1({{"output.tables", "\"none\""}, {"experiment.epochs", "100"}});
  EXPECT_TRUE(none.pictures);
  EXPECT_TRUE(gridworld_pictures(none, run_grid_experiment(none, {})).empty());
}

}  // namespace
}  // namespace satsim::runner

namespace satsim::runner {
namespace {

grid::GridMap open_map(int width, int height) {
  grid::GridMap m;
  m.width = width;
  m.height = height;
  m.cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), grid::Cell::Open);
  m.start = 0;
  m.goal = m.num_cells() - 1;
  m.cells.front() = grid::Cell::Start;
  m.cells.back() = grid::Cell::Goal;
  return m;
}

// What validate refuses (config/resource_estimate.h) is exactly what cannot be drawn.
TEST(GridworldPictures, FitExactlyTheWorldsTheScenarioRuleAllows) {
  const int w = config::kMaxPictureWidthCells, h = config::kMaxPictureHeightCells;
  EXPECT_TRUE(pictures_fit(open_map(w, h)));
  EXPECT_FALSE(pictures_fit(open_map(w + 1, h)));
  EXPECT_FALSE(pictures_fit(open_map(w, h + 1)));
  EXPECT_TRUE(pictures_fit(open_map(2, 1016)));
  EXPECT_FALSE(pictures_fit(open_map(1024, 1024)));
}

}  // namespace
}  // namespace satsim::runner
