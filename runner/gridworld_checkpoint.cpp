#include "runner/gridworld_checkpoint.h"

#include "runner/checkpoint_file.h"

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

learner::Tables get_tables(ByteReader& r) {
  const std::uint64_t states = r.u64();
  if (states == 0) return {};
  const std::uint64_t actions = r.u64();
  const bool q = r.u8() == 1;
  if (states > (1u << 30) || actions == 0 || actions > learner::kMaxActions) r.fail("tables of an impossible size");
  learner::Tables t(static_cast<std::uint32_t>(states), static_cast<std::uint32_t>(actions),
                    q ? learner::TableKind::Q : learner::TableKind::GainLoss, 0.0);
  auto fill = [&](std::span<double> into) {
    const std::vector<double> v = r.f64s();
    if (v.size() != into.size()) r.fail("tables of the wrong size");
    std::copy(v.begin(), v.end(), into.begin());
  };
  if (q) {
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

LearnerTrace get_trace(ByteReader& r) {
  LearnerTrace t;
  t.path_length = r.f64s();
  t.collisions = r.f64s();
  t.reached = r.f64s();
  t.exploration_set = r.f64s();
  t.env_steps = r.u64();
  t.capped_epochs = r.u64();
  const std::size_t n = t.path_length.size();
  if (t.collisions.size() != n || t.reached.size() != n || t.exploration_set.size() != n)
    r.fail("a learner trace of uneven length");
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

GridCheckpoint decode_grid_checkpoint(const std::string& payload, const std::string& file, std::size_t algorithms,
                                      std::size_t learners) {
  ByteReader r(payload, file);
  GridCheckpoint c;
  const std::uint64_t n = r.u64();
  if (n > algorithms) r.fail("has more algorithms than the scenario");
  c.algorithms.resize(static_cast<std::size_t>(n));
  for (auto& a : c.algorithms) {
    a.wall_seconds = r.f64();
    if (r.u64() != learners) r.fail("has another number of learners than the scenario");
    a.learners.resize(learners);
    for (LearnerSlot& slot : a.learners) {
      const std::uint8_t status = r.u8();
      if (status > 2) r.fail("has a learner of unknown status");
      slot.status = static_cast<LearnerSlot::Status>(status);
      if (slot.status == LearnerSlot::Status::NotStarted) continue;
      LearnerProgress& p = slot.progress;
      p.epochs_done = static_cast<int>(r.i64());
      p.learn_rng = r.rng();
      p.test_rng = r.rng();
      p.set_sum = r.u64();
      p.set_steps = r.u64();
      p.trace = get_trace(r);
      p.tables = get_tables(r);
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
    }
  return n;
}

}  // namespace satsim::runner
