#include "runner/following/recorder.h"

#include <algorithm>
#include <cmath>

#include "sim/car/step_log.h"

namespace satsim::runner {

namespace {

// Steps between logged rows for a log rate (0 = every step).
std::uint64_t log_every_steps(double log_rate_hz, double dt_s) {
  if (log_rate_hz <= 0.0) return 1;
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (log_rate_hz * dt_s))));
}

}  // namespace

SegmentRecorder::SegmentRecorder(const car::PedalEnvModel& model, double log_rate_hz, bool keep_log)
    : dt_s_(model.scene.world.dt_s),
      keep_log_(keep_log),
      every_(log_every_steps(log_rate_hz, dt_s_)),
      metrics_(model.reward.danger_headway_s) {
  if (!keep_log_) return;
  const auto total_steps = static_cast<std::uint64_t>(std::llround(model.duration_s / dt_s_));
  log_csv_ = car::step_csv_header();
  log_csv_.reserve(static_cast<std::size_t>(total_steps / every_ + 2) * 200);
}

void SegmentRecorder::on_step(const car::PhysicsStep& step) {
  metrics_.add(step.record, step.comfort);
  if (keep_log_ && step.index % every_ == 0) {
    car::StepRecord row = step.record;
    row.time_s += step.episode_start_s;
    car::append_step_csv_row(row, log_csv_);
  }
}

}  // namespace satsim::runner
