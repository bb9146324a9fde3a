#include "runner/following/experiment.h"

#include <chrono>

#include "core/stop_request.h"
#include "runner/following/checkpoint.h"
#include "runner/following/env.h"
#include "runner/following/recorder.h"
#include "runner/pool/worker_pool.h"
#include "sim/car/sensors.h"

namespace satsim::runner {

SubjectResult run_subject(const config::FollowingScenario& s, const car::DriverProfile& subject,
                          const learner::StatePolicy& policy) {
  SubjectResult out;
  out.profile = subject;
  out.haptic_first = haptic_first(s, subject);
  for (int position = 0; position < 2; ++position) {
    const bool haptic = (position == 0) == out.haptic_first;
    const car::PedalEnvModel model = test_env_model(
        s, subject, "subject " + std::to_string(subject.index) + ", " + (haptic ? "haptic" : "passive") + " segment");
    SegmentRecorder recorder(model, s.output.log_rate_hz, s.output.segment_logs);
    car::PedalEnv env(model, &recorder);
    std::int32_t state = env.reset(test_seeds(s, subject, position)).state_bin;
    while (!env.truncated()) {
      throw_if_stop_requested();  // at every decision: a stopped subject drives again on resume
      const learner::ActionId a = haptic ? policy(static_cast<learner::StateId>(state)) : kNoForce;
      const car::PedalStep d = env.step(static_cast<std::int32_t>(a));
      if (d.truncated) break;
      state = d.terminated ? env.reset().state_bin : d.next.state_bin;
    }
    (haptic ? out.haptic : out.passive) = recorder.metrics();
    (haptic ? out.haptic_log : out.passive_log) = recorder.take_log();
  }
  return out;
}

std::vector<car::DriverProfile> following_population(const config::FollowingScenario& s) {
  car::PopulationParams p = s.drivers.population;
  p.count = s.phases.subjects + 1;
  std::vector<car::DriverProfile> drivers = car::draw_population(p, s.seed, s.drivers.synthetic, s.drivers.distraction);
  // The override replaces member 0's draw after all draws, so the subjects stay the same.
  if (s.phases.train.time_headway_s > 0.0) drivers[0].driver.idm.time_headway_s = s.phases.train.time_headway_s;
  return drivers;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

learner::TableFile load_policy(const config::FollowingScenario& s) {
  learner::TableFile f = learner::load_tables(s.phases.policy_file);
  const bool ok = f.tables.kind() == learner::TableKind::GainLoss && f.tables.num_states() == car::kStateCount &&
                  f.tables.num_actions() == s.pedal.haptic_forces_N.size();
  if (!ok)
    throw InputError({s.phases.policy_file, 0, 0}, "phases.policy",
                     "needs G/L tables of 81 states and 3 actions (a car-following table file)");
  return f;
}

// Runs the subjects the checkpointer does not hold yet; each finished one goes to it.
std::vector<SubjectResult> run_subjects(const config::FollowingScenario& s,
                                        const std::vector<car::DriverProfile>& population,
                                        const learner::StatePolicy& policy, const FollowingOptions& options,
                                        FollowingCheckpointer& checkpoints, double test_wall_before) {
  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t n = population.size() - 1;
  std::vector<SubjectResult> results(n);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto& saved = checkpoints.state().subjects[i])
      results[i] = *saved;
    else
      todo.push_back(i);
  }
  const std::size_t already = n - todo.size();
  PoolLoop loop;
  loop.stop = [] { return stop_requested(); };  // between subjects; a subject stops itself too
  loop.borrow = options.borrow;
  std::size_t shown = ~std::size_t{0};
  if (options.progress)
    loop.supervise = [&](std::size_t done) {
      if (stop_requested()) return;  // no progress once stopping: the run is not done
      if (already + done != shown) options.progress(shown = already + done, n);
    };
  // The lowest subject's error, whatever the thread count.
  run_jobs(
      todo.size(), options.threads,
      [&](std::size_t k) {
        const std::size_t i = todo[k];
        results[i] = run_subject(s, population[i + 1], policy);
        checkpoints.subject_done(i, results[i], test_wall_before + seconds_since(t1));
      },
      loop);
  throw_if_stop_requested();  // a stop between subjects: no subject threw, some never started
  return results;
}

FollowingResult run_phases(const config::FollowingScenario& s, const FollowingOptions& options,
                           FollowingCheckpointer& checkpoints, std::chrono::steady_clock::time_point t0) {
  FollowingResult out;
  out.population = following_population(s);
  if (!s.phases.policy_file.empty()) {
    learner::TableFile f = load_policy(s);
    out.table_header = f.header;
    out.tables = std::move(f.tables);
    out.train_wall_seconds = seconds_since(t0);
  } else if (checkpoints.state().training) {
    out.training = checkpoints.state().training;
    out.train_wall_seconds = checkpoints.state().train_wall_seconds;
  } else {
    out.training = train_pedal(s, out.population[0]);
    out.train_wall_seconds = seconds_since(t0);
    checkpoints.trained(*out.training, out.train_wall_seconds);
  }
  if (out.training) {
    out.tables = out.training->tables;
    out.table_header.algorithm = learner::Algorithm::Satisficing;
    out.table_header.params = s.learner.params;
    out.table_header.seed = out.training->learner_seed;
    out.table_header.epochs_trained = out.training->decisions;
  }
  out.policy = learner::preferred_or_most_acceptable_policy(out.tables, s.learner.params.caution_q, kNoForce);
  if (s.phases.run != config::PhaseSpec::Run::Train) {
    const auto t1 = std::chrono::steady_clock::now();
    const double before = checkpoints.state().test_wall_seconds;
    out.subjects = run_subjects(s, out.population, out.policy, options, checkpoints, before);
    std::vector<double> passive, haptic;
    for (const auto& r : out.subjects) {
      passive.push_back(r.passive.danger_fraction);
      haptic.push_back(r.haptic.danger_fraction);
    }
    out.wilcoxon = wilcoxon_signed_rank(passive, haptic);
    out.test_wall_seconds = before + seconds_since(t1);
  }
  out.wall_seconds = out.train_wall_seconds + out.test_wall_seconds;
  return out;
}

}  // namespace

FollowingResult run_following(const config::FollowingScenario& s, const FollowingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  FollowingCheckpointer checkpoints(s, options.checkpoint_out, options.checkpoint_every_s,
                                    options.resume != nullptr ? *options.resume : FollowingCheckpoint{});
  try {
    return run_phases(s, options, checkpoints, t0);
  } catch (const StopRequested&) {
    checkpoints.save();
    throw;
  }
}

}  // namespace satsim::runner
