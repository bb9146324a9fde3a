#include "runner/gridworld/checkpoint.h"

#include <unistd.h>

#include <cmath>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/stop_request.h"
#include "runner/checkpoint/file.h"
#include "runner/gridworld/outputs.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("satsim_grid_checkpoint", name); }

config::GridScenario small() {
  const std::vector<config::Override> ov = {{"experiment.learners", "4"},
                                            {"experiment.epochs", "1500"},
                                            {"learner.algorithms", R"(["satisficing", "softmax"])"},
                                            {"output.tables", "\"all\""}};
  return std::get<config::GridScenario>(config::load_scenario(kScenarios / "gridworld/figure1.toml", ov).spec);
}

void expect_same_trace(const LearnerTrace& a, const LearnerTrace& b) {
  EXPECT_EQ(a.path_length, b.path_length);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.reached, b.reached);
  EXPECT_EQ(a.exploration_set, b.exploration_set);
  EXPECT_EQ(a.env_steps, b.env_steps);
  EXPECT_EQ(a.capped_epochs, b.capped_epochs);
}

void expect_same_results(const config::GridScenario& s, const std::vector<AlgorithmResult>& a,
                         const std::vector<AlgorithmResult>& b) {
  EXPECT_EQ(curve_csv(a), curve_csv(b));
  EXPECT_EQ(worlds_csv(a), worlds_csv(b));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].tables == b[i].tables);
  auto oa = gridworld_outputs(s, a), ob = gridworld_outputs(s, b);
  for (const auto& [name, bytes] : oa.files()) {
    if (name != "summary.json") {
      EXPECT_TRUE(bytes == ob.files().at(name)) << name;
    }
  }
}

GridCheckpoint read_back(const std::filesystem::path& dir, const config::GridScenario& s) {
  const CheckpointFile f = read_checkpoint_for(dir, "gridworld", scenario_hash(config::ScenarioSpec(s)));
  return decode_grid_checkpoint(f.payload, "state.ckpt", grid_checkpoint_shape(s));
}

TEST(GridCheckpoint, RoundTripsSlotsTracesTablesAndRngStates) {
  GridCheckpoint c;
  GridCheckpoint::Algorithm a;
  a.wall_seconds = 1.25;
  a.learners.resize(3);
  a.learners[0].status = LearnerSlot::Status::Finished;
  a.learners[0].progress.epochs_done = 200;
  a.learners[0].progress.trace = {{12, 10}, {1, 0}, {1, 1}, {2.5, 1.75}, 345, 2};
  a.learners[1].status = LearnerSlot::Status::InProgress;
  LearnerProgress& p = a.learners[1].progress;
  p.epochs_done = 150;
  Rng learn(3), test(4);
  learn.next_u64();
  p.learn_rng = learn.state();
  p.test_rng = test.state();
  p.set_sum = 77;
  p.set_steps = 31;
  p.trace = {{40}, {3}, {0}, {3.5}, 9000, 0};
  p.tables = learner::Tables(5, 4, learner::TableKind::GainLoss, 1.0);
  p.tables.g(2, 3) = 0.123456789;
  p.tables.l(4, 0) = 5e-300;
  c.algorithms.push_back(a);
  GridCheckpoint::Algorithm q;
  q.learners.resize(3);
  q.learners[2].status = LearnerSlot::Status::Finished;
  q.learners[2].progress.epochs_done = 200;
  q.learners[2].progress.trace = {{7, 7}, {0, 0}, {1, 1}, {1, 1}, 50, 0};
  q.learners[2].progress.tables = learner::Tables(5, 4, learner::TableKind::Q, -0.5);
  c.algorithms.push_back(q);

  // 200 epochs, a test point every 100, worlds of 5 cells; the second algorithm learns Q.
  const GridCheckpointShape shape{{learner::TableKind::GainLoss, learner::TableKind::Q}, 3, 5, 200, 100, 1000};
  const GridCheckpoint d = decode_grid_checkpoint(encode_grid_checkpoint(c), "x", shape);
  ASSERT_EQ(d.algorithms.size(), 2u);
  EXPECT_EQ(d.algorithms[0].wall_seconds, 1.25);
  EXPECT_EQ(d.algorithms[0].learners[0].status, LearnerSlot::Status::Finished);
  expect_same_trace(d.algorithms[0].learners[0].progress.trace, a.learners[0].progress.trace);
  EXPECT_EQ(d.algorithms[0].learners[0].progress.tables.num_states(), 0u);  // not kept
  const LearnerProgress& e = d.algorithms[0].learners[1].progress;
  EXPECT_EQ(d.algorithms[0].learners[1].status, LearnerSlot::Status::InProgress);
  EXPECT_EQ(e.epochs_done, 150);
  EXPECT_EQ(e.learn_rng, learn.state());
  EXPECT_EQ(e.test_rng, test.state());
  EXPECT_EQ(e.set_sum, 77u);
  EXPECT_EQ(e.set_steps, 31u);
  expect_same_trace(e.trace, p.trace);
  EXPECT_TRUE(e.tables == p.tables);
  EXPECT_EQ(d.algorithms[0].learners[2].status, LearnerSlot::Status::NotStarted);
  EXPECT_TRUE(d.algorithms[1].learners[2].progress.tables == q.learners[2].progress.tables);
  EXPECT_EQ(count_learners(d).finished, 2u);
  EXPECT_EQ(count_learners(d).in_progress, 1u);
  EXPECT_EQ(count_learners(d).env_steps, 345u + 9000u + 50u);  // the traces' steps, the one not started aside

  // A checkpoint of another shape than the scenario is refused, not misread.
  GridCheckpointShape one_algorithm = shape, four_learners = shape;
  one_algorithm.kinds.pop_back();
  four_learners.learners = 4;
  EXPECT_THROW(decode_grid_checkpoint(encode_grid_checkpoint(c), "x", one_algorithm), InputError);
  EXPECT_THROW(decode_grid_checkpoint(encode_grid_checkpoint(c), "x", four_learners), InputError);
}

std::string decode_error(const GridCheckpoint& c, const GridCheckpointShape& shape) {
  try {
    (void)decode_grid_checkpoint(encode_grid_checkpoint(c), "state.ckpt", shape);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(decoded)";
}

// Forged values: each decodes to a learner the scenario could not have, and is refused.
TEST(GridCheckpoint, RefusesEveryValueOutsideTheScenario) {
  const GridCheckpointShape shape{{learner::TableKind::GainLoss}, 1, 5, 200, 100, 1000};
  auto in_progress = [](int epochs_done, std::vector<double> points, std::uint32_t states) {
    GridCheckpoint c;
    c.algorithms.resize(1);
    c.algorithms[0].learners.resize(1);
    LearnerSlot& slot = c.algorithms[0].learners[0];
    slot.status = LearnerSlot::Status::InProgress;
    slot.progress.epochs_done = epochs_done;
    const std::vector<double> zeros(points.size(), 0.0);
    slot.progress.trace = {points, zeros, zeros, zeros, 0, 0};
    slot.progress.tables = learner::Tables(states, 4, learner::TableKind::GainLoss, 1.0);
    return c;
  };
  const std::string tail = " (rerun without --resume to start again)";
  EXPECT_EQ(decode_error(in_progress(150, {3}, 5), shape), "(decoded)");
  EXPECT_EQ(decode_error(in_progress(-1000, {}, 5), shape),
            "state.ckpt: checkpoint: has a learner at epoch -1000; the scenario's learners run 200" + tail);
  EXPECT_EQ(decode_error(in_progress(1000000000, {}, 5), shape),
            "state.ckpt: checkpoint: has a learner at epoch 1000000000; the scenario's learners run 200" + tail);
  EXPECT_EQ(decode_error(in_progress(150, {3, 3}, 5), shape),
            "state.ckpt: checkpoint: has a learner trace of 2 test points where its epochs give 1" + tail);
  EXPECT_EQ(decode_error(in_progress(150, {-1}, 5), shape),
            "state.ckpt: checkpoint: has a test point (0) outside what a test trial can give" + tail);
  EXPECT_EQ(decode_error(in_progress(150, {std::nan("")}, 5), shape),
            "state.ckpt: checkpoint: has a test point (0) outside what a test trial can give" + tail);
  EXPECT_EQ(decode_error(in_progress(150, {3}, 6), shape),
            "state.ckpt: checkpoint: has tables of 6 states and 4 actions; the scenario's worlds have 5 and 4" + tail);
  GridCheckpoint q = in_progress(150, {3}, 5);
  q.algorithms[0].learners[0].progress.tables = learner::Tables(5, 4, learner::TableKind::Q, 1.0);
  EXPECT_EQ(decode_error(q, shape), "state.ckpt: checkpoint: has tables of another kind than the algorithm's" + tail);
  GridCheckpoint finished_early = in_progress(100, {3}, 5);
  finished_early.algorithms[0].learners[0].status = LearnerSlot::Status::Finished;
  EXPECT_EQ(decode_error(finished_early, shape),
            "state.ckpt: checkpoint: has a learner at epoch 100; the scenario's learners run 200" + tail);
}

TEST(GridCheckpoint, AStoppedRunResumesToTheSameBytesOnAnotherThreadCount) {
  const config::GridScenario s = small();
  ExperimentOptions plain;
  plain.threads = 2;
  const auto reference = run_grid_experiment(s, plain);

  const auto dir = fresh_dir("stop");
  ExperimentOptions o;
  o.threads = 2;
  o.checkpoint_out = dir;
  // Stop once the first learner has finished: the softmax learners have not started then.
  o.progress = [](std::size_t done, std::size_t) {
    if (done >= 1) request_stop(SIGTERM);
  };
  try {
    run_grid_experiment(s, o);
    ADD_FAILURE() << "the run did not stop";
  } catch (const StopRequested& stop) {
    EXPECT_EQ(stop.signal, SIGTERM);
  }
  clear_stop_request();
  const GridCheckpoint saved = read_back(dir, s);
  ASSERT_EQ(saved.algorithms.size(), 1u);
  EXPECT_GE(count_learners(saved).finished, 1u);
  EXPECT_LT(count_learners(saved).finished, 8u);

  ExperimentOptions again;
  again.threads = 1;
  again.resume = &saved;
  expect_same_results(s, reference, run_grid_experiment(s, again));
}

TEST(GridCheckpoint, APeriodicCheckpointResumesToTheSameBytes) {
  const config::GridScenario s = small();
  const auto reference = run_grid_experiment(s, {});
  const auto dir = fresh_dir("periodic");
  ExperimentOptions o;
  o.threads = 2;
  o.checkpoint_out = dir;
  o.checkpoint_every_s = 1e-9;  // at every wake of the coordinating thread
  expect_same_results(s, reference, run_grid_experiment(s, o));  // checkpoints change nothing
  // The last periodic checkpoint stays (removing it is the command's job once the outputs are
  // written); continuing from it, as after a SIGKILL, gives the same bytes.
  const GridCheckpoint saved = read_back(dir, s);
  ExperimentOptions again;
  again.threads = 2;
  again.resume = &saved;
  expect_same_results(s, reference, run_grid_experiment(s, again));
  EXPECT_EQ(read_file(dir / "checkpoint/scenario.toml"), config::effective_scenario_toml(config::ScenarioSpec(s)));
}

// A checkpoint that cannot be written (the folder became a file, the disk is full) used to
// escape past the running workers: std::terminate, "terminate called without an active
// exception", exit 134. Now the workers stop at their next epoch and the error goes on.
TEST(GridCheckpoint, ACheckpointThatCannotBeWrittenStopsTheWorkersAndThrows) {
  config::GridScenario s = small();
  s.experiment.epochs = 100000000;  // would train for hours: the failure must stop it
  const auto dir = fresh_dir("unwritable");
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "file", "not a folder");
  ExperimentOptions o;
  o.threads = 2;
  o.checkpoint_out = dir / "file" / "out";
  o.checkpoint_every_s = 1e-9;
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)run_grid_experiment(s, o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot create " + (dir / "file/out/checkpoint").string() + ": Not a directory");
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace satsim::runner
