#pragma once
// What a car-following checkpoint holds (runner/checkpoint/file.h is the file around it),
// and the object that writes it during a run.
//
// Boundaries only: after training, and after each finished test subject. The Bullet world,
// the drivers' delay queues and the pedal are not saved mid-segment, so a run stopped
// during training trains again from the start (900 simulated seconds take about a second)
// and a subject stopped mid-segment drives both its segments again. Subjects are
// independent (their own seeds), so any set of finished subjects is a valid place to
// continue, whatever the thread count.
//
// The logs of what is finished (logs/train.csv, logs/subject_NN_*.csv) are written beside
// the checkpoint (DIR/checkpoint/logs/: the output folder itself holds only whole runs,
// runner/output/run_folder.h), and the checkpoint keeps their FNV-1a hashes; a resumed run reads
// them back and refuses them if they changed.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "runner/following/experiment.h"

namespace satsim::runner {

struct FollowingCheckpoint {
  std::optional<TrainingResult> training;  // present once training finished (log_csv included once read back)
  double train_wall_seconds = 0;
  std::vector<std::optional<SubjectResult>> subjects;  // phases.subjects entries; profile and logs included
  double test_wall_seconds = 0;
};

// Payload of a checkpoint. Logs are not in it, only their hashes: they are files beside
// it (see above).
std::string encode_following_checkpoint(const FollowingCheckpoint& c);
// Reads a payload and the logs it names from `out_dir`/checkpoint; the population is drawn again
// from the scenario. Throws InputError naming `file` (or the changed log).
FollowingCheckpoint decode_following_checkpoint(const std::string& payload, const std::string& file,
                                                const config::FollowingScenario& s,
                                                const std::filesystem::path& out_dir);

// "training saved, 5 of 12 subjects finished (their logs written)".
std::string describe_following_checkpoint(const FollowingCheckpoint& c, const config::FollowingScenario& s);

// The names of a subject's logs in the output folder ("logs/subject_03_haptic.csv").
std::string subject_log_name(int subject_index, bool haptic);

// Keeps the state of a run and writes it: at a boundary when checkpoint_every_s has passed
// since the last write, and always on save(). Thread-safe (subjects finish on workers).
class FollowingCheckpointer {
 public:
  // Writes nothing when out_dir is empty.
  FollowingCheckpointer(const config::FollowingScenario& s, std::filesystem::path out_dir, double every_s,
                        FollowingCheckpoint start);
  const FollowingCheckpoint& state() const { return state_; }

  void trained(const TrainingResult& training, double wall_seconds);
  void subject_done(std::size_t i, const SubjectResult& result, double test_wall_seconds);
  void save();

 private:
  void save_locked();
  void maybe_save_locked();

  const config::FollowingScenario& s_;
  std::filesystem::path out_dir_;
  double every_s_;
  FollowingCheckpoint state_;
  std::vector<char> logs_written_;  // per subject; training log: train_log_written_
  bool train_log_written_ = false, scenario_written_ = false;
  std::uint64_t hash_ = 0;
  std::chrono::steady_clock::time_point last_save_;
  std::mutex mutex_;
};

}  // namespace satsim::runner
