#include "config/resource_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <utility>

#include "sim/gridworld/grid_map.h"

#include "core/number_text.h"

namespace satsim::config {
namespace {

std::string count_text(double v) {
  char buf[64];
  if (v < 1e9)  // exact below a billion, three digits above
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The section at a dotted path under `root` ("world.random"), or nullopt.
std::optional<Section> section_at(Section& root, const std::string& path) {
  std::optional<Section> at;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, dot - start);
    at = at ? at->section(part) : root.section(part);
    if (!at) return std::nullopt;
    start = dot + 1;
  }
  return at;
}

// Fails at the first of `keys` ({section path, key}) the scenario sets, so the message
// points at a value the user wrote; when it sets none, at the first key's table.
[[noreturn]] void fail_at_first(Section& root, std::initializer_list<std::pair<std::string, std::string>> keys,
                                const std::string& message) {
  for (const auto& [path, key] : keys)
    if (auto sec = section_at(root, path); sec && sec->has(key)) sec->fail(key, message);
  const auto& [path, key] = *keys.begin();
  if (auto sec = section_at(root, path)) sec->fail(key, message);
  root.fail(path.substr(0, path.find('.')), message);
}

// Cells across and down of the scenario's worlds (its map was checked when it was read).
std::pair<int, int> world_size(const GridScenario& s) {
  if (s.random_world) return {s.random.width, s.random.height};
  const grid::GridMap map = grid::parse_map(s.map_text, s.map_file.empty() ? "map_text" : s.map_file);
  return {map.width, map.height};
}

std::string budget_text() { return "satsim runs at most " + bytes_text(kMemoryBudgetBytes) + " (our choice)"; }

}  // namespace

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buf[64];
  if (bytes >= 1e4)
    std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  else
    std::snprintf(buf, sizeof buf, "%.*f %s", u == 0 || bytes >= 100 ? 0 : 1, bytes, units[u]);
  return buf;
}

GridMemoryEstimate estimate_grid_memory(const GridScenario& s) {
  GridMemoryEstimate m;
  const double worlds = s.random_world ? s.worlds : 1;
  const double algorithms = static_cast<double>(s.algorithms.size());
  const auto [width, height] = world_size(s);
  const double cells = static_cast<double>(width) * height;
  m.test_points = std::floor(static_cast<double>(s.experiment.epochs) / s.experiment.test_every);
  m.learners = worlds * s.experiment.learners;
  m.traces = (algorithms + 2) * m.learners * (32 * m.test_points + 256);
  m.curves = algorithms * (worlds + 1) * m.test_points * 256;
  const double kept = s.tables == TableOutput::All ? algorithms * m.learners
                      : s.tables == TableOutput::First ? algorithms
                                                       : 0;
  m.tables = (kept + 1) * cells * 64;
  m.worlds = worlds * cells * 40;
  m.learning_epochs = algorithms * m.learners * s.experiment.epochs;
  return m;
}

FollowingEstimate estimate_following(const FollowingScenario& s) {
  FollowingEstimate e;
  const double dt = s.world.dt_s;
  const bool trains = s.phases.run != PhaseSpec::Run::Test && s.phases.policy_file.empty();
  const bool tests = s.phases.run != PhaseSpec::Run::Train;
  // Steps as the runner counts them: llround(duration / dt_s) (sim/car/pedal_env.cpp).
  if (trains) e.train_steps = std::round(s.simulation.train_duration_s / dt);
  if (tests) e.test_steps = 2.0 * s.phases.subjects * std::round(s.simulation.test_duration_s / dt);
  // Rows every log_every_steps steps (runner/following/recorder.h), the header and one spare.
  const double every = s.output.log_rate_hz <= 0 ? 1 : std::max(1.0, std::round(1.0 / (s.output.log_rate_hz * dt)));
  if (trains) e.log_rows += std::floor(e.train_steps / every) + 2;
  if (tests && s.output.segment_logs)
    e.log_rows += 2.0 * s.phases.subjects * (std::floor(std::round(s.simulation.test_duration_s / dt) / every) + 2);
  e.memory = e.log_rows * 200 * 2;
  if (s.lead.kind == LeadSpec::Kind::RandomBraking) {
    const car::RandomBrakingParams& p = s.lead.random_braking;
    e.lead_knots = 1 + 4 * std::ceil(p.horizon_s / p.interval_min_s);
  } else if (s.lead.kind == LeadSpec::Kind::StopAndGo) {
    const car::StopAndGoParams& p = s.lead.stop_and_go;
    const double ramps = (p.high_speed_mps - p.low_speed_mps) * (1 / p.decel_mps2 + 1 / p.accel_mps2);
    e.lead_knots = 1 + 4 * std::ceil(p.horizon_s / (p.cruise_s + p.stop_s + ramps));
  }
  return e;
}

void check_grid_resources(const GridScenario& s, Section& root) {
  if (s.pictures && s.tables != TableOutput::None) {
    const auto [width, height] = world_size(s);
    if (width > kMaxPictureWidthCells || height > kMaxPictureHeightCells) {
      const std::string message = "a world of " + std::to_string(width) + " x " + std::to_string(height) +
                                  " cells is too large to draw (pictures fit worlds up to " +
                                  std::to_string(kMaxPictureWidthCells) + " x " +
                                  std::to_string(kMaxPictureHeightCells) +
                                  "); set [output] pictures = false or tables = \"none\"";
      fail_at_first(root, {{"output", "pictures"}, {"world.random", "width"}, {"world.random", "height"},
                           {"world", "map"}, {"world", "map_text"}}, message);
    }
  }
  const GridMemoryEstimate m = estimate_grid_memory(s);
  if (m.total() > kMemoryBudgetBytes) {
    const std::string head = "the run would need about " + bytes_text(m.total()) + " of memory";
    const double largest = std::max({m.traces, m.curves, m.tables, m.worlds});
    if (largest == m.traces || largest == m.curves) {
      fail_at_first(root, {{"experiment", "test_every"}, {"experiment", "epochs"}, {"experiment", "learners"},
                           {"world.random", "worlds"}},
                    head + " for its test traces (" + count_text(m.test_points) +
                        " test points (experiment.epochs / experiment.test_every) x " + count_text(m.learners) +
                        " learners (worlds x experiment.learners) x (" + std::to_string(s.algorithms.size()) +
                        " algorithm" + (s.algorithms.size() == 1 ? "" : "s") + " + 2 copies) x 32 bytes); " +
                        budget_text());
    }
    if (largest == m.tables)
      fail_at_first(root, {{"output", "tables"}, {"experiment", "learners"}},
                    head + " for the learners' tables kept by output.tables (" + bytes_text(m.tables) + "); " +
                        budget_text());
    fail_at_first(root, {{"world.random", "worlds"}, {"world.random", "width"}, {"world.random", "height"}},
                  head + " for its worlds (world.random.worlds x width x height x 40 bytes = " +
                      bytes_text(m.worlds) + "); " + budget_text());
  }
  if (m.learning_epochs > kMaxLearningEpochs)
    fail_at_first(root, {{"experiment", "epochs"}, {"experiment", "learners"}, {"world.random", "worlds"},
                         {"learner", "algorithms"}},
                  "the run would take " + count_text(m.learning_epochs) + " learning epochs (" +
                      std::to_string(s.algorithms.size()) + " algorithm" + (s.algorithms.size() == 1 ? "" : "s") +
                      " x " + count_text(m.learners) + " learners (worlds x experiment.learners) x " +
                      count_text(s.experiment.epochs) + " epochs), each at least one step; at most " +
                      count_text(kMaxLearningEpochs) + " (scenarios/README.md, \"Resource limits\")");
}

void check_following_resources(const FollowingScenario& s, Section& root) {
  const FollowingEstimate e = estimate_following(s);
  if (e.steps() > kMaxSimulatedSteps)
    fail_at_first(root, {{"simulation", e.train_steps >= e.test_steps ? "train_duration_s" : "test_duration_s"},
                         {"simulation", "dt_s"}, {"simulation", "physics_hz"}},
                  "the run would simulate about " + count_text(e.steps()) +
                      " steps (simulation.train_duration_s + 2 x phases.test.subjects x test_duration_s, over "
                      "dt_s); satsim simulates at most " + count_text(kMaxSimulatedSteps) + " (our choice)");
  if (s.render.enabled && s.render.subjects > 0 && s.phases.run != PhaseSpec::Run::Train) {
    const RenderSpec& r = s.render;
    if (r.height > 3 * r.width || r.width > 20 * r.height)
      fail_at_first(root, {{"render", "height"}, {"render", "width"}},
                    "a snapshot of " + std::to_string(r.width) + " x " + std::to_string(r.height) +
                        " px is out of proportion: the height must be within width / 20 .. 3 x width");
    const double snapshots =
        2.0 * std::min(r.subjects, s.phases.subjects) * (std::floor(s.simulation.test_duration_s / r.every_s) + 1);
    if (snapshots > kMaxRenderedSnapshots)
      fail_at_first(root, {{"render", "every_s"}, {"simulation", "test_duration_s"}, {"render", "subjects"}},
                    "a snapshot every " + significant_number(r.every_s, 6) + " s is about " + count_text(snapshots) +
                        " snapshots of the rendered segments; satsim draws at most " +
                        count_text(kMaxRenderedSnapshots) + " (our choice)");
  }
  if (e.lead_knots > kMaxLeadKnots) {
    const bool braking = s.lead.kind == LeadSpec::Kind::RandomBraking;
    fail_at_first(root, {{braking ? "lead.random_braking" : "lead.stop_and_go", braking ? "interval_min_s" : "cruise_s"},
                         {braking ? "lead.random_braking" : "lead.stop_and_go", "horizon_s"}},
                  "the lead profile would lay out about " + count_text(e.lead_knots) + " speed knots (" +
                      std::string(braking ? "4 x horizon_s / interval_min_s" : "4 x horizon_s / one cycle") +
                      "); satsim lays out at most " + count_text(kMaxLeadKnots) + " (our choice)");
  }
  if (e.memory > kMemoryBudgetBytes)
    fail_at_first(root, {{"output", "log_rate_hz"}, {"simulation", "train_duration_s"},
                         {"simulation", "test_duration_s"}, {"output", "segment_logs"}},
                  "the run would need about " + bytes_text(e.memory) + " of memory for its step logs (" +
                      count_text(e.log_rows) + " rows at output.log_rate_hz over simulation.train_duration_s and "
                      "the test segments, 400 bytes a row); " + budget_text());
}

}  // namespace satsim::config
