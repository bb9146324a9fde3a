#include "runner/gridworld/pictures.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <stdexcept>
#include <variant>

#include "core/rng.h"
#include "learner/any_learner.h"
#include "learner/satisficing_sets.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace satsim::runner {
namespace {

render::CellKind picture_kind(grid::Cell c) {
  switch (c) {
    case grid::Cell::Obstacle: return render::CellKind::obstacle;
    case grid::Cell::Start: return render::CellKind::start;
    case grid::Cell::Goal: return render::CellKind::goal;
    case grid::Cell::Hazard: return render::CellKind::hazard;
    case grid::Cell::Open:
    default: return render::CellKind::open;
  }
}

// Picture index of map cell i: the map counts rows from the south, pictures from the north.
std::size_t picture_index(const grid::GridMap& map, std::uint32_t i) {
  return static_cast<std::size_t>((map.height - 1 - map.y_of(i)) * map.width + map.x_of(i));
}

// Actions of `values` (first n) at their maximum; exact ties all included.
learner::ActionMask max_mask(const learner::ActionValues& values, std::uint32_t n) {
  const double best = *std::max_element(values.begin(), values.begin() + n);
  learner::ActionMask m = 0;
  for (std::uint32_t a = 0; a < n; ++a)
    if (values[a] == best) m |= learner::ActionMask{1} << a;
  return m;
}

std::string panel_title(learner::Algorithm a, const char* what) {
  return std::string(learner::algorithm_name(a)) + ": " + what;
}

// Heat of one table kind in picture order. The colour range is that of the cells the agent
// acts in: obstacles, hazards and the goal keep their initial values (never updated), so
// obstacles take the smallest value and hazards and the goal are clamped into the range.
render::GridPicture heat_picture(const grid::GridMap& map, const std::string& title, const std::string& heat_title,
                                 const std::function<learner::ActionValues(std::uint32_t)>& row) {
  render::GridPicture pic = world_picture(map);
  pic.title = title;
  pic.heat_title = heat_title;
  pic.heat.assign(4 * pic.cells.size(), 0.0);
  auto acts_in = [&](std::uint32_t i) {
    const grid::Cell c = map.cell(i);
    return c != grid::Cell::Obstacle && c != grid::Cell::Hazard && c != grid::Cell::Goal;
  };
  std::optional<double> lo, hi;
  for (std::uint32_t i = 0; i < map.num_cells(); ++i) {
    if (!acts_in(i)) continue;
    const learner::ActionValues v = row(i);
    for (std::size_t a = 0; a < 4; ++a) {
      lo = lo ? std::min(*lo, v[a]) : v[a];
      hi = hi ? std::max(*hi, v[a]) : v[a];
    }
  }
  for (std::uint32_t i = 0; i < map.num_cells(); ++i) {
    const learner::ActionValues v = row(i);
    for (std::size_t a = 0; a < 4; ++a) {
      double& h = pic.heat[4 * picture_index(map, i) + a];
      if (acts_in(i) || !lo) h = v[a];
      else h = map.cell(i) == grid::Cell::Obstacle ? *lo : std::clamp(v[a], *lo, *hi);
    }
  }
  return pic;
}

void check_tables(const learner::Tables& t, learner::Algorithm a, const grid::GridMap& map) {
  if (t.num_states() != map.num_cells() || t.num_actions() != grid::kNumActions || t.kind() != learner::table_kind(a))
    throw std::invalid_argument("gridworld pictures: tables do not match the world or the algorithm");
}

// Left-to-right composition of equally sized panels (CPU copy: no GL, exact bytes).
render::Image side_by_side(const std::vector<render::Image>& panels) {
  int w = 0, h = 0;
  for (const auto& p : panels) {
    w += p.width_px;
    h = std::max(h, p.height_px);
  }
  render::Image out(w, h, render::Rgba8{255, 255, 255});
  int x0 = 0;
  for (const auto& p : panels) {
    for (int y = 0; y < p.height_px; ++y)
      std::memcpy(&out.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x0)) * 4],
                  &p.rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(p.width_px) * 4],
                  static_cast<std::size_t>(p.width_px) * 4);
    x0 += p.width_px;
  }
  return out;
}

constexpr const char* kPicturesOff =
    "; set [output] pictures = false and figures = false (--set output.pictures=false --set output.figures=false) "
    "to run without pictures";

// Creates the renderer in `into`; failing, says how to run without pictures.
void make_renderer(std::optional<render::Renderer>& into, int width_px, int height_px) {
  try {
    into.emplace(width_px, height_px);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("gridworld pictures need off-screen OpenGL 3.3 (OSMesa, llvmpipe): ") +
                             e.what() + kPicturesOff);
  }
}

}  // namespace

void check_picture_renderer() {
  std::optional<render::Renderer> probe;
  make_renderer(probe, 16, 16);
}

std::uint64_t picture_trial_seed(std::uint64_t root_seed) { return derive_named_seed(root_seed, "picture-trial"); }

render::GridPicture world_picture(const grid::GridMap& map) {
  render::GridPicture pic;
  pic.width = map.width;
  pic.height = map.height;
  pic.cells.resize(map.num_cells());
  for (std::uint32_t i = 0; i < map.num_cells(); ++i) pic.cells[picture_index(map, i)] = picture_kind(map.cell(i));
  return pic;
}

std::vector<std::uint8_t> chosen_actions(learner::Algorithm algorithm, const learner::Tables& tables,
                                         const learner::LearnerParams& params, const grid::GridMap& map) {
  check_tables(tables, algorithm, map);
  learner::AnyLearner agent = learner::make_learner(algorithm, map.num_cells(), grid::kNumActions, params);
  std::visit([&](auto& l) { l.tables() = tables; }, agent);
  std::vector<std::uint8_t> mask(map.num_cells(), 0);
  for (std::uint32_t i = 0; i < map.num_cells(); ++i) {
    const grid::Cell c = map.cell(i);
    if (c == grid::Cell::Obstacle || c == grid::Cell::Hazard || c == grid::Cell::Goal) continue;
    learner::ActionMask m = 0;
    if (const auto* s = std::get_if<learner::SatisficingLearner>(&agent)) m = s->strongly_satisficing(i);
    else if (const auto* q = std::get_if<learner::QLearner>(&agent)) m = q->greedy_actions(i);
    else m = max_mask(std::get<learner::NormalizedSoftmaxLearner>(agent).margins(i), grid::kNumActions);
    // learner actions N, S, E, W are bits 0..3, as render::GridAction.
    mask[picture_index(map, i)] = static_cast<std::uint8_t>(m & 0xFu);
  }
  return mask;
}

render::GridPicture policy_picture(learner::Algorithm algorithm, const learner::Tables& tables,
                                   const learner::LearnerParams& params, const grid::GridMap& map,
                                   const TrialReplay& trial) {
  render::GridPicture pic = world_picture(map);
  pic.action_mask = chosen_actions(algorithm, tables, params, map);
  for (std::uint32_t c : trial.cells) pic.trajectory.push_back({map.x_of(c), map.height - 1 - map.y_of(c)});
  // grid::Action N, S, E, W are render::GridAction bit indices 0..3 (North is up in both).
  for (const auto& [c, direction] : trial.bumps)
    pic.collisions.push_back({map.x_of(c), map.height - 1 - map.y_of(c), static_cast<int>(direction)});
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %s; test trial %d steps, %d collisions (red edges)%s",
                std::string(learner::algorithm_name(algorithm)).c_str(),
                learner::table_kind(algorithm) == learner::TableKind::Q
                    ? "greedy on Q"
                    : (algorithm == learner::Algorithm::Satisficing ? "strongly satisficing" : "greedy on μA − μR"),
                trial.steps, trial.collisions, trial.reached ? "" : ", goal not reached");
  pic.title = buf;
  return pic;
}

std::vector<render::GridPicture> value_pictures(learner::Algorithm algorithm, const learner::Tables& tables,
                                                const grid::GridMap& map) {
  check_tables(tables, algorithm, map);
  if (tables.kind() == learner::TableKind::Q) {
    return {heat_picture(map, panel_title(algorithm, "Q"), "Q", [&](std::uint32_t s) {
      learner::ActionValues v{};
      std::copy(tables.q_row(s).begin(), tables.q_row(s).end(), v.begin());
      return v;
    })};
  }
  return {heat_picture(map, panel_title(algorithm, "μA (normalised G)"), "μA",
                       [&](std::uint32_t s) { return learner::normalise(tables.g_row(s)); }),
          heat_picture(map, panel_title(algorithm, "μR (normalised L)"), "μR",
                       [&](std::uint32_t s) { return learner::normalise(tables.l_row(s)); })};
}

render::GridPictureOptions picture_options(const grid::GridMap& map) {
  render::GridPictureOptions opt;
  opt.cell_px = std::clamp(640 / std::max(map.width, map.height), 8, 80);
  return opt;
}

bool pictures_fit(const grid::GridMap& map) {
  const render::GridPictureOptions opt = picture_options(map);
  const render::GridLayout size = render::grid_layout(world_picture(map), opt);
  return size.width_px + opt.colorbar_px <= 8192 && size.height_px <= 8192;
}

std::map<std::string, std::string> gridworld_pictures(const config::GridScenario& s,
                                                      const std::vector<AlgorithmResult>& results) {
  std::optional<render::Renderer> renderer;
  return gridworld_pictures(s, results, renderer);
}

std::map<std::string, std::string> gridworld_pictures(const config::GridScenario& s,
                                                      const std::vector<AlgorithmResult>& results,
                                                      std::optional<render::Renderer>& renderer) {
  std::map<std::string, std::string> files;
  if (std::none_of(results.begin(), results.end(), [](const AlgorithmResult& r) { return !r.tables.empty(); }))
    return files;
  const std::vector<grid::GridWorld> worlds = build_worlds(s);
  const grid::GridWorld& world = worlds.front();
  const render::GridPictureOptions opt = picture_options(world.map());
  const render::GridLayout size = render::grid_layout(world_picture(world.map()), opt);
  if (!pictures_fit(world.map()))
    throw std::runtime_error("gridworld pictures: the world is too large to draw (" + std::to_string(size.width_px) +
                             " x " + std::to_string(size.height_px) + " px)" + kPicturesOff);
  if (!renderer) make_renderer(renderer, size.width_px, size.height_px);
  const std::uint64_t seed = picture_trial_seed(s.seed);
  try {
    for (const AlgorithmResult& r : results) {
      if (r.tables.empty()) continue;
      const std::string name(learner::algorithm_name(r.algorithm));
      const learner::Tables& t = r.tables.front();
      const TrialReplay trial =
          replay_test_trial(r.algorithm, t, s.learner, world, s.experiment.test_step_cap, seed,
                            s.experiment.satisficing_test_rule);
      files["pictures/" + name + "_policy.png"] =
          render::encode_png(render::render_gridworld(*renderer, policy_picture(r.algorithm, t, s.learner,
                                                                               world.map(), trial), opt));
      std::vector<render::Image> panels;
      for (const render::GridPicture& p : value_pictures(r.algorithm, t, world.map()))
        panels.push_back(render::render_gridworld(*renderer, p, opt));
      files["pictures/" + name + "_values.png"] = render::encode_png(side_by_side(panels));
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("gridworld pictures: ") + e.what() + kPicturesOff);
  }
  return files;
}

}  // namespace satsim::runner
