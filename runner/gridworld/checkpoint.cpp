#include "runner/gridworld/checkpoint.h"

#include <cmath>
#include <string>

#include "runner/checkpoint/file.h"
#include "sim/gridworld/grid_map.h"

namespace satsim::runner {
namespace {

void put_tables(ByteWriter& w, const learner::Tables& t) {
  w.u64(t.num_states());
  if (t.num_states() == 0) return;
  w.u64(t.num_actions());
  w.u8(t.kind() == learner::TableKind::Q ? 1 : 0);
  if (t.kind() == learner::TableKind::Q) {
    w.f64s(t.q_values());
  } else {
    w.f64s(t.g_values());
    w.f64s(t.l_values());
  }
}

// Tables of `states` states and 4 actions of `kind`, or none (states == 0 in the file).
learner::Tables get_tables(ByteReader& r, const GridCheckpointShape& shape, learner::TableKind kind) {
  const std::uint64_t states = r.u64();
  if (states == 0) return {};
  const std::uint64_t actions = r.u64();
  const std::uint8_t q = r.u8();
  if (states != shape.states || actions != grid::kNumActions || q > 1)
    r.fail("has tables of " + std::to_string(states) + " states and " + std::to_string(actions) +
           " actions; the scenario's worlds have " + std::to_string(shape.states) + " and " +
           std::to_string(grid::kNumActions));
  if ((q == 1) != (kind == learner::TableKind::Q)) r.fail("has tables of another kind than the algorithm's");
  learner::Tables t(static_cast<std::uint32_t>(states), static_cast<std::uint32_t>(actions), kind, 0.0);
  auto fill = [&](std::span<double> into) {
    const std::vector<double> v = r.f64s();
    if (v.size() != into.size()) r.fail("has tables of the wrong size");
    for (double x : v)
      if (!std::isfinite(x)) r.fail("has a table value that is not finite");
    std::copy(v.begin(), v.end(), into.begin());
  };
  if (q == 1) {
    fill(t.q_values());
  } else {
    fill(t.g_values());
    fill(t.l_values());
  }
  return t;
}

void put_trace(ByteWriter& w, const LearnerTrace& t) {
  w.f64s(t.path_length);
  w.f64s(t.collisions);
  w.f64s(t.reached);
  w.f64s(t.exploration_set);
  w.u64(t.env_steps);
  w.u64(t.capped_epochs);
}

// A trace of `points` test points whose values a test trial of the scenario can give.
LearnerTrace get_trace(ByteReader& r, const GridCheckpointShape& shape, std::size_t points) {
  LearnerTrace t;
  t.path_length = r.f64s();
  t.collisions = r.f64s();
  t.reached = r.f64s();
  t.exploration_set = r.f64s();
  t.env_steps = r.u64();
  t.capped_epochs = r.u64();
  const std::size_t n = t.path_length.size();
  if (t.collisions.size() != n || t.reached.size() != n || t.exploration_set.size() != n)
    r.fail("has a learner trace of uneven length");
  if (n != points)
    r.fail("has a learner trace of " + std::to_string(n) + " test points where its epochs give " +
           std::to_string(points));
  const double cap = shape.test_step_cap;
  for (std::size_t i = 0; i < n; ++i) {
    const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
    if (!in(t.path_length[i], 0, cap) || !in(t.collisions[i], 0, cap) ||
        (t.reached[i] != 0.0 && t.reached[i] != 1.0) || !in(t.exploration_set[i], 0, grid::kNumActions))
      r.fail("has a test point (" + std::to_string(i) + ") outside what a test trial can give");
  }
  if (t.capped_epochs > static_cast<std::uint64_t>(shape.epochs)) r.fail("has more capped epochs than epochs");
  return t;
}

}  // namespace

std::string encode_grid_checkpoint(const GridCheckpoint& c) {
  ByteWriter w;
  w.u64(c.algorithms.size());
  for (const auto& a : c.algorithms) {
    w.f64(a.wall_seconds);
    w.u64(a.learners.size());
    for (const LearnerSlot& slot : a.learners) {
      w.u8(static_cast<std::uint8_t>(slot.status));
      if (slot.status == LearnerSlot::Status::NotStarted) continue;
      const LearnerProgress& p = slot.progress;
      w.i64(p.epochs_done);
      w.rng(p.learn_rng);
      w.rng(p.test_rng);
      w.u64(p.set_sum);
      w.u64(p.set_steps);
      put_trace(w, p.trace);
      put_tables(w, p.tables);
    }
  }
  return w.bytes();
}

GridCheckpointShape grid_checkpoint_shape(const config::GridScenario& s) {
  GridCheckpointShape shape;
  for (auto a : s.algorithms) shape.kinds.push_back(learner::table_kind(a));
  const int worlds = s.random_world ? s.worlds : 1;
  shape.learners = static_cast<std::size_t>(worlds) * static_cast<std::size_t>(s.experiment.learners);
  if (s.random_world) {
    shape.states = static_cast<std::uint32_t>(s.random.width * s.random.height);
  } else {
    shape.states = grid::parse_map(s.map_text, s.map_file.empty() ? "map_text" : s.map_file).num_cells();
  }
  shape.epochs = s.experiment.epochs;
  shape.test_every = s.experiment.test_every;
  shape.test_step_cap = s.experiment.test_step_cap;
  return shape;
}

GridCheckpoint decode_grid_checkpoint(const std::string& payload, const std::string& file,
                                      const GridCheckpointShape& shape) {
  ByteReader r(payload, file);
  GridCheckpoint c;
  const std::uint64_t n = r.u64();
  if (n > shape.kinds.size()) r.fail("has more algorithms than the scenario");
  c.algorithms.resize(static_cast<std::size_t>(n));
  const auto finished_points = static_cast<std::size_t>(shape.epochs / shape.test_every);
  for (std::size_t ai = 0; ai < c.algorithms.size(); ++ai) {
    auto& a = c.algorithms[ai];
    a.wall_seconds = r.f64();
    if (!(a.wall_seconds >= 0 && a.wall_seconds <= 1e12)) r.fail("has an impossible wall time");
    if (r.u64() != shape.learners) r.fail("has another number of learners than the scenario");
    a.learners.resize(shape.learners);
    for (LearnerSlot& slot : a.learners) {
      const std::uint8_t status = r.u8();
      if (status > 2) r.fail("has a learner of unknown status");
      slot.status = static_cast<LearnerSlot::Status>(status);
      if (slot.status == LearnerSlot::Status::NotStarted) continue;
      LearnerProgress& p = slot.progress;
      const std::int64_t epochs_done = r.i64();
      const bool finished = slot.status == LearnerSlot::Status::Finished;
      if (epochs_done < 0 || epochs_done > shape.epochs || (finished && epochs_done != shape.epochs))
        r.fail("has a learner at epoch " + std::to_string(epochs_done) + "; the scenario's learners run " +
               std::to_string(shape.epochs));
      p.epochs_done = static_cast<int>(epochs_done);
      p.learn_rng = r.rng();
      p.test_rng = r.rng();
      p.set_sum = r.u64();
      p.set_steps = r.u64();
      if (p.set_sum > p.set_steps * grid::kNumActions) r.fail("has impossible exploration-set sums");
      p.trace = get_trace(r, shape, finished ? finished_points : static_cast<std::size_t>(p.epochs_done / shape.test_every));
      p.tables = get_tables(r, shape, shape.kinds[ai]);
      if (slot.status == LearnerSlot::Status::InProgress && p.tables.num_states() == 0)
        r.fail("has a learner in progress without tables");
    }
  }
  if (!r.at_end()) r.fail("has trailing bytes");
  return c;
}

GridCheckpointCounts count_learners(const GridCheckpoint& c) {
  GridCheckpointCounts n;
  for (const auto& a : c.algorithms)
    for (const auto& slot : a.learners) {
      n.finished += slot.status == LearnerSlot::Status::Finished ? 1 : 0;
      n.in_progress += slot.status == LearnerSlot::Status::InProgress ? 1 : 0;
      if (slot.status != LearnerSlot::Status::NotStarted) n.env_steps += slot.progress.trace.env_steps;
    }
  return n;
}

}  // namespace satsim::runner
