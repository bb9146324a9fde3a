#pragma once
// What the runner keeps of a car-following segment's physics steps: its metrics
// (runner/following/metrics.h) and, when asked, its step log (sim/car/step_log.h CSV,
// one row every log_every_steps steps of the segment, times in segment time so that the
// episodes after an EndEpisode collision continue the clock). A StepObserver of the
// segment's PedalEnv.

#include <cstdint>
#include <string>

#include "runner/following/metrics.h"
#include "sim/car/pedal_env.h"

namespace satsim::runner {

class SegmentRecorder final : public car::StepObserver {
 public:
  // Danger as the model's reward counts it; log_rate_hz as output.log_rate_hz.
  SegmentRecorder(const car::PedalEnvModel& model, double log_rate_hz, bool keep_log);

  void on_step(const car::PhysicsStep& step) override;

  SegmentMetrics metrics() const { return metrics_.finish(dt_s_); }
  std::string take_log() { return std::move(log_csv_); }  // empty unless keep_log

 private:
  double dt_s_;
  bool keep_log_;
  std::uint64_t every_;
  MetricsAccumulator metrics_;
  std::string log_csv_;
};

}  // namespace satsim::runner
