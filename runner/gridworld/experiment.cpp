#include "runner/gridworld/experiment.h"

#include <chrono>
#include <cmath>

#include "core/numerical_error.h"
#include "core/rng.h"
#include "core/stop_request.h"
#include "learner/finite_guard.h"
#include "learner/normalized_softmax_learner.h"
#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"
#include "runner/checkpoint/file.h"
#include "runner/gridworld/checkpoint.h"
#include "runner/gridworld/learner_board.h"
#include "runner/gridworld/test_trial.h"
#include "runner/pool/worker_pool.h"
#include "runner/stats/statistics.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/random_world.h"

namespace satsim::runner {
namespace {

constexpr std::uint64_t kSetSampleEvery = 16;  // a power of two

// Where a learner starts: epoch 0 and its own streams.
LearnerProgress fresh_progress(const config::GridExperimentParams& x, std::uint64_t seed) {
  LearnerProgress p;
  p.learn_rng = Rng(derive_named_seed(seed, "learn")).state();
  p.test_rng = Rng(derive_named_seed(seed, "test")).state();  // test trials never perturb the learning stream
  const std::size_t points = static_cast<std::size_t>(x.epochs / x.test_every);
  p.trace.path_length.reserve(points);
  p.trace.collisions.reserve(points);
  p.trace.reached.reserve(points);
  p.trace.exploration_set.reserve(points);
  return p;
}

// Learning and testing of one learner from `p` (fresh or resumed) to the end, or to the
// epoch boundary at which `gate` says the run stops (then false, with p posted);
// templated so the step has no virtual call.
template <class Learner>
bool train_and_test(Learner& agent, const grid::GridWorld& world, const config::GridExperimentParams& x,
                    LearnerProgress& p, EpochGate& gate) {
  Rng learn_rng, test_rng;
  learn_rng.set_state(p.learn_rng);
  test_rng.set_state(p.test_rng);
  if (p.epochs_done > 0) agent.tables() = p.tables;
  const auto open = world.open_cells();
  const auto num_open = static_cast<std::uint32_t>(open.size());
  LearnerTrace& t = p.trace;
  std::uint64_t set_sum = p.set_sum, set_steps = p.set_steps;

  for (int epoch = p.epochs_done; epoch < x.epochs; ++epoch) {
    const bool stop = gate.stop_here(t.env_steps, [&] {
      return LearnerProgress{epoch, learn_rng.state(), test_rng.state(), set_sum, set_steps, t, agent.tables()};
    });
    if (stop) return false;
    agent.begin_epoch(static_cast<std::uint64_t>(epoch));
    std::uint32_t s = open[learn_rng.below(num_open)];
    auto where = [&] { return "epoch " + std::to_string(epoch); };
    learner::DeferredFiniteCheck finite;  // the previous update's entries, after this explore
    for (int step = 0;; ++step) {
      if (step == x.learning_step_cap) {
        ++t.capped_epochs;
        break;
      }
      const auto a = agent.explore(s, learn_rng);
      finite.check(agent.tables(), where);
      // The exploration set is measured on every 16th learning step, a systematic
      // sample: computing it costs as much as a softmax step itself.
      if ((t.env_steps & (kSetSampleEvery - 1)) == 0) {
        set_sum += agent.exploration_set_size(s);
        ++set_steps;
      }
      const grid::GridStep r = world.step(s, a, learn_rng);
      agent.update(s, a, r.reward, r.next, r.terminal, learn_rng);
      if (r.next == s)  // the next explore reads this row: check it first
        learner::check_finite_update(agent.tables(), s, a, where);
      else
        finite.arm(s, a);
      ++t.env_steps;
      if (r.terminal) break;
      s = r.next;
    }
    finite.check(agent.tables(), where);
    if ((epoch + 1) % x.test_every != 0) continue;

    const TestTrial trial = run_test_trial(
        world, x.test_step_cap, test_rng, [&](std::uint32_t ts, Rng& rng) { return learner::test_action(agent, ts, rng, x.satisficing_test_rule); },
        [](std::uint32_t, auto, const Rng&) {}, [](std::uint32_t, const grid::GridStep&) {});
    t.env_steps += static_cast<std::uint64_t>(trial.steps);
    t.path_length.push_back(trial.steps);
    t.collisions.push_back(trial.collisions);
    t.reached.push_back(trial.reached ? 1.0 : 0.0);
    t.exploration_set.push_back(set_steps > 0 ? static_cast<double>(set_sum) / static_cast<double>(set_steps) : 0.0);
    set_sum = set_steps = 0;
  }
  p.epochs_done = x.epochs;
  return true;
}

template <class Learner>
bool run_with(Learner agent, const grid::GridWorld& world, const config::GridScenario& s, LearnerProgress& p,
              EpochGate& gate, bool keep_tables) {
  const bool finished = train_and_test(agent, world, s.experiment, p, gate);
  if (finished) p.tables = keep_tables ? agent.tables() : learner::Tables{};
  return finished;
}

// Runs (or continues) one learner; true when it finished, false when it stopped.
bool run_learner_from(learner::Algorithm algorithm, const grid::GridWorld& world, const config::GridScenario& s,
                      LearnerProgress& p, EpochGate& gate, bool keep_tables) {
  const std::uint32_t states = world.num_states(), actions = grid::kNumActions;
  using learner::Algorithm;
  switch (algorithm) {
    case Algorithm::Satisficing:
      return run_with(learner::SatisficingLearner(states, actions, s.learner), world, s, p, gate, keep_tables);
    case Algorithm::NormalizedSoftmax:
    case Algorithm::NormalizedBoltzmann:
      return run_with(learner::NormalizedSoftmaxLearner(states, actions, s.learner, algorithm), world, s, p, gate,
                      keep_tables);
    default:
      return run_with(learner::QLearner(states, actions, s.learner, algorithm), world, s, p, gate, keep_tables);
  }
}

std::vector<CurvePoint> make_curve(const std::vector<const LearnerTrace*>& traces, int test_every) {
  std::vector<CurvePoint> curve;
  if (traces.empty()) return curve;
  const std::size_t points = traces[0]->path_length.size();
  std::vector<double> path(traces.size()), coll(traces.size());
  for (std::size_t p = 0; p < points; ++p) {
    double reached = 0, set = 0;
    for (std::size_t k = 0; k < traces.size(); ++k) {
      path[k] = traces[k]->path_length[p];
      coll[k] = traces[k]->collisions[p];
      reached += traces[k]->reached[p];
      set += traces[k]->exploration_set[p];
    }
    const SampleSummary ps = summarize(path), cs = summarize(coll);
    const double n = static_cast<double>(traces.size());
    curve.push_back({static_cast<int>((p + 1) * static_cast<std::size_t>(test_every)), ps.mean, ps.sd, ps.ci95,
                     cs.mean, cs.sd, cs.ci95, reached / n, set / n});
  }
  return curve;
}

struct Steady {
  double path = 0, collisions = 0, reached = 0;
  int convergence_epoch = -1;
};

Steady analyse(const std::vector<CurvePoint>& curve, const config::GridScenario& s) {
  std::vector<double> path, coll, reached;
  for (const auto& c : curve) {
    path.push_back(c.path_length_mean);
    coll.push_back(c.collisions_mean);
    reached.push_back(c.reached_fraction);
  }
  const auto n = static_cast<std::size_t>(s.experiment.steady_points);
  Steady st{steady_state(path, n), steady_state(coll, n), steady_state(reached, n), -1};
  const double tol = s.experiment.convergence_tolerance > 0 ? s.experiment.convergence_tolerance
                                                            : config::paper_convergence_tolerance(s.rc);
  const std::span<const double> curves[2] = {path, coll};
  const double steady[2] = {st.path, st.collisions};
  if (auto i = convergence_index(curves, steady, static_cast<std::size_t>(s.experiment.running_mean_points), tol))
    st.convergence_epoch = curve[*i].epoch;
  return st;
}

// Trains the learners of one algorithm whose slots are not Finished on `threads` workers
// of the pool (runner/pool/worker_pool.h), while this thread reports progress and writes
// periodic checkpoints, so the learners never read a clock. Returns when all are
// finished, or when a stop was requested and every worker has posted where it stopped;
// rethrows the lowest-numbered failing learner's error. `job(i, gate, board)` runs learner i and
// puts it on the board as finished or left. When this thread fails (a checkpoint that
// cannot be written), the running learners are stopped at their next epoch boundary and
// the workers joined before the error goes on.
void train_learners(std::vector<LearnerSlot>& slots, int threads, const Borrowing& borrow,
                    const std::function<void(std::size_t, EpochGate&, LearnerBoard&)>& job,
                    const std::function<void(const LearnerBoard&)>& progress,
                    const std::function<void(LearnerBoard&)>& checkpoint, double checkpoint_every_s) {
  LearnerBoard board(slots);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i].status != LearnerSlot::Status::Finished) todo.push_back(i);
  PoolLoop loop;
  loop.stop = [] { return stop_requested(); };
  loop.borrow = borrow;
  auto last_checkpoint = std::chrono::steady_clock::now();
  loop.supervise = [&](std::size_t) {
    try {
      if (progress) progress(board);
      // Also once the last learner has finished, when due: the end of an algorithm is saved.
      const auto now = std::chrono::steady_clock::now();
      if (checkpoint && checkpoint_every_s > 0 && !stop_requested() &&
          std::chrono::duration<double>(now - last_checkpoint).count() >= checkpoint_every_s) {
        checkpoint(board);
        last_checkpoint = std::chrono::steady_clock::now();
      }
    } catch (...) {
      board.abandon();  // the running learners stop at their next epoch boundary
      throw;
    }
  };
  run_jobs(
      todo.size(), threads,
      [&](std::size_t k) {
        EpochGate gate(board, todo[k]);
        job(todo[k], gate, board);
      },
      loop);
}

}  // namespace

std::uint64_t learner_seed(std::uint64_t root_seed, int world, int learner_index) {
  return derive_seed(derive_named_seed(root_seed, "world-learners", static_cast<std::uint64_t>(world)),
                     static_cast<std::uint64_t>(learner_index));
}

LearnerTrace run_learner(learner::Algorithm algorithm, const grid::GridWorld& world,
                         const config::GridScenario& s, std::uint64_t seed, learner::Tables* tables_out) {
  LearnerProgress p = fresh_progress(s.experiment, seed);
  EpochGate no_board;
  run_learner_from(algorithm, world, s, p, no_board, tables_out != nullptr);
  if (tables_out != nullptr) *tables_out = std::move(p.tables);
  return std::move(p.trace);
}

std::vector<grid::GridWorld> build_worlds(const config::GridScenario& s) {
  std::vector<grid::GridWorld> worlds;
  if (!s.random_world) {
    worlds.emplace_back(grid::parse_map(s.map_text, s.map_file.empty() ? "map_text" : s.map_file), s.rc, s.rewards);
    return worlds;
  }
  for (int w = 0; w < s.worlds; ++w) {
    Rng rng(derive_named_seed(s.seed, "world", static_cast<std::uint64_t>(w)));
    worlds.emplace_back(grid::generate_random_world(s.random, rng), s.rc, s.rewards);
  }
  return worlds;
}

std::vector<AlgorithmResult> run_grid_experiment(const config::GridScenario& s, const ExperimentOptions& options) {
  const std::vector<grid::GridWorld> worlds = build_worlds(s);
  const auto per_world = static_cast<std::size_t>(s.experiment.learners);
  const std::size_t total = worlds.size() * per_world;
  GridCheckpoint state = options.resume != nullptr ? *options.resume : GridCheckpoint{};
  const bool checkpoints = !options.checkpoint_out.empty();
  const std::string effective = checkpoints ? config::effective_scenario_toml(config::ScenarioSpec(s)) : "";
  const std::uint64_t hash = checkpoints ? scenario_hash(config::ScenarioSpec(s)) : 0;
  bool scenario_written = false;
  auto save_payload = [&](std::string payload) {
    write_checkpoint(options.checkpoint_out, {"gridworld", hash, "", std::move(payload)},
                     scenario_written ? "" : effective);
    scenario_written = true;
  };
  auto save = [&] { save_payload(encode_grid_checkpoint(state)); };
  std::vector<AlgorithmResult> results;

  for (std::size_t ai = 0; ai < s.algorithms.size(); ++ai) {
    const auto start = std::chrono::steady_clock::now();
    AlgorithmResult res;
    res.algorithm = s.algorithms[ai];
    if (state.algorithms.size() <= ai) state.algorithms.push_back({0.0, std::vector<LearnerSlot>(total)});
    GridCheckpoint::Algorithm& current = state.algorithms[ai];
    const double wall_before = current.wall_seconds;
    auto elapsed = [&] {
      return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const bool keep_all = s.tables == config::TableOutput::All;
    const bool keep_first = s.tables == config::TableOutput::First;
    auto job = [&](std::size_t i, EpochGate& gate, LearnerBoard& board) {
      const int w = static_cast<int>(i / per_world), k = static_cast<int>(i % per_world);
      bool finished = false;
      LearnerProgress p;
      try {
        LearnerSlot& slot = current.learners[i];  // this worker's alone until it posts or finishes
        p = slot.status == LearnerSlot::Status::InProgress ? slot.progress
                                                           : fresh_progress(s.experiment, learner_seed(s.seed, w, k));
        finished = run_learner_from(res.algorithm, worlds[static_cast<std::size_t>(w)], s, p, gate,
                                    keep_all || (keep_first && i == 0));
      } catch (const NumericalError& e) {
        board.leave(i);  // a snapshot waits for running learners only
        throw e.within(std::string(learner::algorithm_name(res.algorithm)) + ", world " + std::to_string(w) +
                       ", learner " + std::to_string(k));
      } catch (...) {
        board.leave(i);
        throw;
      }
      if (finished)
        board.finish(i, std::move(p));
      else
        board.leave(i);
    };
    auto progress = [&](const LearnerBoard& board) {
      if (options.eta != nullptr) options.eta->report(options.eta_run, ai, board.counts(), LearnerEta::now_s());
      if (options.progress) options.progress(ai * total + board.finished(), s.algorithms.size() * total);
    };
    auto checkpoint = [&](LearnerBoard& board) {
      std::string payload;
      board.snapshot([&](const std::vector<LearnerSlot>&) {  // encoded under the board's lock,
        current.wall_seconds = elapsed();
        payload = encode_grid_checkpoint(state);
      });
      save_payload(std::move(payload));  // written outside it: workers never wait for the disk
    };
    train_learners(current.learners, options.threads, options.borrow, job, progress,
                   checkpoints ? std::function<void(LearnerBoard&)>(checkpoint) : nullptr, options.checkpoint_every_s);
    if (stop_requested()) {
      bool all_finished = true;
      for (const auto& slot : current.learners) all_finished &= slot.status == LearnerSlot::Status::Finished;
      if (!all_finished || ai + 1 < s.algorithms.size()) {
        current.wall_seconds = elapsed();
        if (checkpoints) save();
        throw StopRequested{stop_signal()};
      }
    }

    std::vector<LearnerTrace> traces(total);
    std::vector<learner::Tables> tables;
    for (std::size_t i = 0; i < total; ++i) {
      traces[i] = current.learners[i].progress.trace;
      if (keep_all || (keep_first && i == 0)) tables.push_back(current.learners[i].progress.tables);
    }
    std::vector<const LearnerTrace*> all;
    for (const auto& t : traces) {
      all.push_back(&t);
      res.env_steps += t.env_steps;
      res.capped_epochs += t.capped_epochs;
      res.test_trials += t.reached.size();
      for (double r : t.reached) res.capped_test_trials += r > 0 ? 0 : 1;  // a trial ends at the goal or the cap
    }
    res.curve = make_curve(all, s.experiment.test_every);
    {
      std::vector<double> path, coll;
      const auto n = static_cast<std::size_t>(s.experiment.steady_points);
      for (const auto* t : all) {
        path.push_back(steady_state(t->path_length, n));
        coll.push_back(steady_state(t->collisions, n));
      }
      res.steady_path_length_ci95 = summarize(path).ci95;
      res.steady_collisions_ci95 = summarize(coll).ci95;
    }
    const Steady pooled = analyse(res.curve, s);
    res.steady_path_length = pooled.path;
    res.steady_collisions = pooled.collisions;
    res.steady_reached_fraction = pooled.reached;

    double conv_sum = 0;
    for (std::size_t w = 0; w < worlds.size(); ++w) {
      WorldResult wr;
      wr.world = static_cast<int>(w);
      const grid::GridMap& map = worlds[w].map();
      for (auto c : map.cells) wr.obstacles += c == grid::Cell::Obstacle ? 1 : 0;
      wr.shortest_path = grid::shortest_path_length(map);
      std::vector<const LearnerTrace*> mine(all.begin() + static_cast<std::ptrdiff_t>(w * per_world),
                                            all.begin() + static_cast<std::ptrdiff_t>((w + 1) * per_world));
      wr.curve = make_curve(mine, s.experiment.test_every);
      const Steady st = analyse(wr.curve, s);
      wr.steady_path_length = st.path;
      wr.steady_collisions = st.collisions;
      wr.convergence_epoch = st.convergence_epoch;
      if (st.convergence_epoch >= 0) {
        conv_sum += st.convergence_epoch;
        ++res.worlds_converged;
      }
      res.worlds.push_back(std::move(wr));
    }
    res.convergence_epoch_mean = res.worlds_converged > 0 ? conv_sum / res.worlds_converged : -1.0;
    res.tables = std::move(tables);
    res.wall_seconds = elapsed();
    current.wall_seconds = res.wall_seconds;
    results.push_back(std::move(res));
  }
  return results;
}

}  // namespace satsim::runner
