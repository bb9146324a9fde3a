#include "runner/following/checkpoint.h"

#include <cmath>
#include <cstdio>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/checkpoint/file.h"
#include "sim/car/sensors.h"

namespace satsim::runner {
namespace {

void put_metrics(ByteWriter& w, const SegmentMetrics& m) {
  w.u64(m.steps);
  w.f64(m.duration_s);
  w.f64(m.danger_fraction);
  w.u64(m.danger_steps);
  w.u64(m.collisions);
  w.f64(m.workload_effort_N);
  w.f64(m.reversal_rate_per_s);
  w.f64(m.workload_high_fraction);
  w.f64(m.impedance_N);
  w.f64(m.haptic_on_fraction);
  w.f64(m.reward_fraction);
  w.f64(m.mean_headway_s);
  w.f64(m.min_gap_m);
}

SegmentMetrics get_metrics(ByteReader& r) {
  SegmentMetrics m;
  m.steps = r.u64();
  m.duration_s = r.f64();
  m.danger_fraction = r.f64();
  m.danger_steps = r.u64();
  m.collisions = r.u64();
  m.workload_effort_N = r.f64();
  m.reversal_rate_per_s = r.f64();
  m.workload_high_fraction = r.f64();
  m.impedance_N = r.f64();
  m.haptic_on_fraction = r.f64();
  m.reward_fraction = r.f64();
  m.mean_headway_s = r.f64();
  m.min_gap_m = r.f64();
  // Counts within the segment, fractions within [0, 1], every other value finite.
  const auto fraction = [](double v) { return v >= 0.0 && v <= 1.0; };  // false for NaN
  if (m.danger_steps > m.steps || m.collisions > m.steps || !fraction(m.danger_fraction) ||
      !fraction(m.workload_high_fraction) || !fraction(m.haptic_on_fraction) || !fraction(m.reward_fraction))
    r.fail("has segment metrics no segment can have");
  for (double v : {m.duration_s, m.workload_effort_N, m.reversal_rate_per_s, m.impedance_N, m.mean_headway_s,
                   m.min_gap_m})
    if (!std::isfinite(v)) r.fail("has a segment metric that is not finite");
  return m;
}

// A log the checkpoint names, read back from the checkpoint folder and checked against its hash.
std::string read_log(const std::filesystem::path& out_dir, const std::string& name, std::uint64_t hash,
                     const ByteReader& r) {
  const std::filesystem::path path = checkpoint_dir(out_dir) / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) r.fail("names " + path.string() + ", which is missing");
  std::string text = read_file(path, kMaxStateBytes);
  if (fnv1a64(text) != hash) r.fail("names " + path.string() + ", which changed since the checkpoint");
  return text;
}

}  // namespace

std::string subject_log_name(int subject_index, bool haptic) {
  char name[64];
  std::snprintf(name, sizeof name, "logs/subject_%02d_%s.csv", subject_index, haptic ? "haptic" : "passive");
  return name;
}

std::string encode_following_checkpoint(const FollowingCheckpoint& c) {
  ByteWriter w;
  w.u8(c.training ? 1 : 0);
  if (c.training) {
    const TrainingResult& t = *c.training;
    w.u64(t.tables.num_states());
    w.u64(t.tables.num_actions());
    w.f64s(t.tables.g_values());
    w.f64s(t.tables.l_values());
    w.u64(t.decisions);
    w.u64s(t.visits);
    w.u64(t.rewarded_decisions);
    w.u64(t.penalised_decisions);
    put_metrics(w, t.metrics);
    w.u64(t.learner_seed);
    w.u64(t.states_visited);
    w.u64(t.states_one_action_tried);
    w.u64(fnv1a64(t.log_csv));
    w.f64(c.train_wall_seconds);
  }
  w.u64(c.subjects.size());
  for (const auto& sr : c.subjects) {
    w.u8(sr ? 1 : 0);
    if (!sr) continue;
    w.u8(sr->haptic_first ? 1 : 0);
    put_metrics(w, sr->haptic);
    put_metrics(w, sr->passive);
    w.u64(fnv1a64(sr->haptic_log));
    w.u64(fnv1a64(sr->passive_log));
  }
  w.f64(c.test_wall_seconds);
  return w.bytes();
}

FollowingCheckpoint decode_following_checkpoint(const std::string& payload, const std::string& file,
                                                const config::FollowingScenario& s,
                                                const std::filesystem::path& out_dir) {
  ByteReader r(payload, file);
  FollowingCheckpoint c;
  if (r.u8() == 1) {
    TrainingResult t;
    const std::uint64_t states = r.u64(), actions = r.u64();
    const std::size_t want_actions = s.pedal.haptic_forces_N.size();
    if (states != static_cast<std::uint64_t>(car::kStateCount) || actions != want_actions)
      r.fail("has tables of " + std::to_string(states) + " states and " + std::to_string(actions) +
             " actions; the scenario's learner has " + std::to_string(car::kStateCount) + " and " +
             std::to_string(want_actions));
    t.tables = learner::Tables(static_cast<std::uint32_t>(states), static_cast<std::uint32_t>(actions),
                               learner::TableKind::GainLoss, 0.0);
    for (auto into : {t.tables.g_values(), t.tables.l_values()}) {
      const std::vector<double> v = r.f64s();
      if (v.size() != into.size()) r.fail("has tables of the wrong size");
      for (double x : v)
        if (!std::isfinite(x)) r.fail("has a table value that is not finite");
      std::copy(v.begin(), v.end(), into.begin());
    }
    t.decisions = r.u64();
    t.visits = r.u64s();
    if (t.visits.size() != static_cast<std::size_t>(car::kStateCount))
      r.fail("has visit counts of " + std::to_string(t.visits.size()) + " states, not " +
             std::to_string(car::kStateCount));
    t.rewarded_decisions = r.u64();
    t.penalised_decisions = r.u64();
    t.metrics = get_metrics(r);
    t.learner_seed = r.u64();
    t.states_visited = r.u64();
    t.states_one_action_tried = r.u64();
    if (t.states_visited > states || t.states_one_action_tried > t.states_visited) r.fail("impossible state counts");
    const std::uint64_t log_hash = r.u64();
    c.train_wall_seconds = r.f64();
    t.log_csv = read_log(out_dir, "logs/train.csv", log_hash, r);
    c.training = std::move(t);
  }
  const std::uint64_t n = r.u64();
  if (n != static_cast<std::uint64_t>(s.phases.subjects)) r.fail("has another number of subjects than the scenario");
  const std::vector<car::DriverProfile> population = following_population(s);
  c.subjects.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < c.subjects.size(); ++i) {
    if (r.u8() != 1) continue;
    SubjectResult sr;
    sr.profile = population[i + 1];
    sr.haptic_first = r.u8() == 1;
    sr.haptic = get_metrics(r);
    sr.passive = get_metrics(r);
    const std::uint64_t haptic_hash = r.u64(), passive_hash = r.u64();
    if (s.output.segment_logs) {
      sr.haptic_log = read_log(out_dir, subject_log_name(sr.profile.index, true), haptic_hash, r);
      sr.passive_log = read_log(out_dir, subject_log_name(sr.profile.index, false), passive_hash, r);
    }
    c.subjects[i] = std::move(sr);
  }
  c.test_wall_seconds = r.f64();
  if (!r.at_end()) r.fail("has trailing bytes");
  return c;
}

std::string describe_following_checkpoint(const FollowingCheckpoint& c, const config::FollowingScenario& s) {
  std::size_t done = 0;
  for (const auto& sr : c.subjects) done += sr ? 1 : 0;
  std::string text;
  if (s.phases.policy_file.empty()) text = c.training ? "training saved, " : "training not finished (it runs again), ";
  if (s.phases.run == config::PhaseSpec::Run::Train) return text + "no subjects to test";
  text += std::to_string(done) + " of " + std::to_string(s.phases.subjects) + " subjects finished";
  if (done > 0 && s.output.segment_logs) text += " (their logs written)";
  return text;
}

FollowingCheckpointer::FollowingCheckpointer(const config::FollowingScenario& s, std::filesystem::path out_dir,
                                             double every_s, FollowingCheckpoint start)
    : s_(s),
      out_dir_(std::move(out_dir)),
      every_s_(every_s),
      state_(std::move(start)),
      logs_written_(static_cast<std::size_t>(s.phases.subjects), 0),
      last_save_(std::chrono::steady_clock::now()) {
  state_.subjects.resize(static_cast<std::size_t>(s.phases.subjects));
  // Logs of what a resumed checkpoint holds are in the folder already.
  train_log_written_ = state_.training.has_value();
  for (std::size_t i = 0; i < state_.subjects.size(); ++i) logs_written_[i] = state_.subjects[i] ? 1 : 0;
  if (!out_dir_.empty()) hash_ = scenario_hash(config::ScenarioSpec(s));
}

void FollowingCheckpointer::trained(const TrainingResult& training, double wall_seconds) {
  if (out_dir_.empty()) return;  // nothing to write: no copy of the logs either
  std::lock_guard lock(mutex_);
  state_.training = training;
  state_.train_wall_seconds = wall_seconds;
  maybe_save_locked();
}

void FollowingCheckpointer::subject_done(std::size_t i, const SubjectResult& result, double test_wall_seconds) {
  if (out_dir_.empty()) return;
  std::lock_guard lock(mutex_);
  state_.subjects[i] = result;
  state_.test_wall_seconds = test_wall_seconds;
  maybe_save_locked();
}

void FollowingCheckpointer::save() {
  std::lock_guard lock(mutex_);
  save_locked();
}

void FollowingCheckpointer::maybe_save_locked() {
  if (every_s_ <= 0) return;
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_save_).count() >= every_s_) save_locked();
}

void FollowingCheckpointer::save_locked() {
  if (out_dir_.empty()) return;
  // Finished logs first, so the checkpoint never names a log that is not there. They go in
  // the checkpoint folder: the output folder holds only whole runs (runner/output/run_folder.h).
  const std::filesystem::path logs_dir = checkpoint_dir(out_dir_);
  if (state_.training && !train_log_written_) {
    std::filesystem::create_directories(logs_dir / "logs");
    write_file_atomic(logs_dir / "logs/train.csv", state_.training->log_csv);
    train_log_written_ = true;
  }
  for (std::size_t i = 0; i < state_.subjects.size(); ++i) {
    const auto& sr = state_.subjects[i];
    if (!sr || logs_written_[i] || !s_.output.segment_logs) continue;
    std::filesystem::create_directories(logs_dir / "logs");
    write_file_atomic(logs_dir / subject_log_name(sr->profile.index, true), sr->haptic_log);
    write_file_atomic(logs_dir / subject_log_name(sr->profile.index, false), sr->passive_log);
    logs_written_[i] = 1;
  }
  write_checkpoint(out_dir_, {"car_following", hash_, "", encode_following_checkpoint(state_)},
                   scenario_written_ ? "" : config::effective_scenario_toml(config::ScenarioSpec(s_)));
  scenario_written_ = true;
  last_save_ = std::chrono::steady_clock::now();
}

}  // namespace satsim::runner
