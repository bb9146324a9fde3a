#include "runner/gridworld_experiment.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <condition_variable>
#include <thread>

#include "core/numerical_error.h"
#include "core/rng.h"
#include "learner/finite_guard.h"
#include "learner/normalized_softmax_learner.h"
#include "learner/q_learner.h"
#include "learner/satisficing_learner.h"
#include "runner/first_failure.h"
#include "runner/statistics.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/random_world.h"

namespace satsim::runner {
namespace {

constexpr std::uint64_t kSetSampleEvery = 16;  // a power of two

// Learning and testing of one learner; templated so the step has no virtual call.
template <class Learner>
LearnerTrace train_and_test(Learner& agent, const grid::GridWorld& world, const config::GridExperimentParams& x,
                            std::uint64_t seed) {
  Rng learn_rng(derive_named_seed(seed, "learn"));
  Rng test_rng(derive_named_seed(seed, "test"));  // test trials never perturb the learning stream
  const auto open = world.open_cells();
  const auto num_open = static_cast<std::uint32_t>(open.size());
  const std::size_t points = static_cast<std::size_t>(x.epochs / x.test_every);

  LearnerTrace t;
  t.path_length.reserve(points);
  t.collisions.reserve(points);
  t.reached.reserve(points);
  t.exploration_set.reserve(points);
  std::uint64_t set_sum = 0, set_steps = 0;

  for (int epoch = 0; epoch < x.epochs; ++epoch) {
    agent.begin_epoch(static_cast<std::uint64_t>(epoch));
    std::uint32_t s = open[learn_rng.below(num_open)];
    for (int step = 0;; ++step) {
      if (step == x.learning_step_cap) {
        ++t.capped_epochs;
        break;
      }
      const auto a = agent.explore(s, learn_rng);
      // The exploration set is measured on every 16th learning step, a systematic
      // sample: computing it costs as much as a softmax step itself.
      if ((t.env_steps & (kSetSampleEvery - 1)) == 0) {
        set_sum += agent.exploration_set_size(s);
        ++set_steps;
      }
      const grid::GridStep r = world.step(s, a, learn_rng);
      agent.update(s, a, r.reward, r.next, r.terminal, learn_rng);
      learner::check_finite_update(agent.tables(), s, a, [&] { return "epoch " + std::to_string(epoch); });
      ++t.env_steps;
      if (r.terminal) break;
      s = r.next;
    }
    if ((epoch + 1) % x.test_every != 0) continue;

    std::uint32_t ts = world.start_state();
    int steps = 0, collisions = 0;
    bool reached = false;
    while (steps < x.test_step_cap) {
      const grid::GridStep r = world.step(ts, agent.test_action(ts, test_rng), test_rng);
      ++steps;
      collisions += r.collided ? 1 : 0;
      if (r.terminal) {
        reached = true;
        break;
      }
      ts = r.next;
    }
    t.env_steps += static_cast<std::uint64_t>(steps);
    t.path_length.push_back(steps);
    t.collisions.push_back(collisions);
    t.reached.push_back(reached ? 1.0 : 0.0);
    t.exploration_set.push_back(set_steps > 0 ? static_cast<double>(set_sum) / static_cast<double>(set_steps) : 0.0);
    set_sum = set_steps = 0;
  }
  return t;
}

template <class Learner>
LearnerTrace run_with(Learner agent, const grid::GridWorld& world, const config::GridScenario& s,
                      std::uint64_t seed, learner::Tables* tables_out) {
  LearnerTrace t = train_and_test(agent, world, s.experiment, seed);
  if (tables_out != nullptr) *tables_out = agent.tables();
  return t;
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

// Runs job(i) for i in [0, n) on `threads` threads; calls progress from this thread.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex m;
  std::condition_variable cv;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      job(i);
      done.fetch_add(1);
      cv.notify_one();
    }
  };
  // One worker does the work on this thread; more get a pool while this thread only
  // reports progress (a condition variable wait costs nothing next to a learner).
  std::vector<std::thread> pool;
  const int workers = std::min(threads, static_cast<int>(n));
  if (workers <= 1) {
    worker();
  } else {
    for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
    std::unique_lock lock(m);
    while (done.load() < n) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      if (progress) progress(done.load(), n);
    }
  }
  for (auto& th : pool) th.join();
  if (progress) progress(n, n);
}

}  // namespace

std::uint64_t learner_seed(std::uint64_t root_seed, int world, int learner_index) {
  return derive_seed(derive_named_seed(root_seed, "world-learners", static_cast<std::uint64_t>(world)),
                     static_cast<std::uint64_t>(learner_index));
}

LearnerTrace run_learner(learner::Algorithm algorithm, const grid::GridWorld& world,
                         const config::GridScenario& s, std::uint64_t seed, learner::Tables* tables_out) {
  const std::uint32_t states = world.num_states(), actions = grid::kNumActions;
  using learner::Algorithm;
  switch (algorithm) {
    case Algorithm::Satisficing:
      return run_with(learner::SatisficingLearner(states, actions, s.learner), world, s, seed, tables_out);
    case Algorithm::NormalizedSoftmax:
      return run_with(learner::NormalizedSoftmaxLearner(states, actions, s.learner), world, s, seed, tables_out);
    default:
      return run_with(learner::QLearner(states, actions, s.learner, algorithm), world, s, seed, tables_out);
  }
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
  std::vector<AlgorithmResult> results;

  for (std::size_t ai = 0; ai < s.algorithms.size(); ++ai) {
    const auto start = std::chrono::steady_clock::now();
    AlgorithmResult res;
    res.algorithm = s.algorithms[ai];
    std::vector<LearnerTrace> traces(total);
    const bool keep_all = s.tables == config::TableOutput::All;
    std::vector<learner::Tables> tables(keep_all ? total : (s.tables == config::TableOutput::First ? 1 : 0));
    FirstFailure failures;  // the lowest-numbered learner's error, whatever the thread count
    auto job = [&](std::size_t i) {
      const int w = static_cast<int>(i / per_world), k = static_cast<int>(i % per_world);
      learner::Tables* out = keep_all ? &tables[i] : (i == 0 && !tables.empty() ? &tables[0] : nullptr);
      failures.run(i, [&] {
        try {
          traces[i] = run_learner(res.algorithm, worlds[static_cast<std::size_t>(w)], s, learner_seed(s.seed, w, k), out);
        } catch (const NumericalError& e) {
          throw e.within(std::string(learner::algorithm_name(res.algorithm)) + ", world " + std::to_string(w) +
                         ", learner " + std::to_string(k));
        }
      });
    };
    auto progress = [&](std::size_t done, std::size_t n) {
      if (options.progress) options.progress(ai * n + done, s.algorithms.size() * n);
    };
    parallel_for(total, options.threads, job, progress);
    failures.rethrow();

    std::vector<const LearnerTrace*> all;
    for (const auto& t : traces) {
      all.push_back(&t);
      res.env_steps += t.env_steps;
      res.capped_epochs += t.capped_epochs;
    }
    res.curve = make_curve(all, s.experiment.test_every);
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
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    results.push_back(std::move(res));
  }
  return results;
}

}  // namespace satsim::runner
