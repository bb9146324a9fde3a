// checkpoint_bench: size and write time of a gridworld checkpoint at its largest for a
// scenario — every algorithm but the last finished (full traces, tables as the scenario
// keeps them), half of the last finished and `threads` learners in progress with tables.
//
//   checkpoint_bench SCENARIO [LEARNERS] [THREADS]    (defaults: the scenario's, 2)
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "runner/checkpoint/file.h"
#include "runner/gridworld/checkpoint.h"

using namespace satsim;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: checkpoint_bench SCENARIO [LEARNERS] [THREADS]\n");
    return 2;
  }
  std::vector<config::Override> ov;
  if (argc > 2) ov.push_back({"experiment.learners", argv[2]});
  const int threads = argc > 3 ? std::stoi(argv[3]) : 2;
  const auto spec = config::load_scenario(argv[1], ov).spec;
  const auto& s = std::get<config::GridScenario>(spec);
  const auto worlds = runner::build_worlds(s);
  const std::size_t total = worlds.size() * static_cast<std::size_t>(s.experiment.learners);
  const std::size_t points = static_cast<std::size_t>(s.experiment.epochs / s.experiment.test_every);
  const learner::Tables gl(worlds[0].num_states(), grid::kNumActions, learner::TableKind::GainLoss, 0.5);

  runner::LearnerProgress finished;
  finished.trace.path_length.assign(points, 41.0);
  finished.trace.collisions.assign(points, 0.25);
  finished.trace.reached.assign(points, 1.0);
  finished.trace.exploration_set.assign(points, 2.5);
  runner::GridCheckpoint c;
  for (std::size_t a = 0; a < s.algorithms.size(); ++a) {
    const bool last = a + 1 == s.algorithms.size();
    runner::GridCheckpoint::Algorithm alg;
    alg.learners.resize(total);
    for (std::size_t i = 0; i < total; ++i) {
      runner::LearnerSlot& slot = alg.learners[i];
      if (last && i >= total / 2 + static_cast<std::size_t>(threads)) break;
      const bool in_progress = last && i >= total / 2;
      slot.status = in_progress ? runner::LearnerSlot::Status::InProgress : runner::LearnerSlot::Status::Finished;
      slot.progress = finished;
      const bool kept = s.tables == config::TableOutput::All || (s.tables == config::TableOutput::First && i == 0);
      if (in_progress || kept) slot.progress.tables = gl;
    }
    c.algorithms.push_back(std::move(alg));
  }

  const auto dir = std::filesystem::temp_directory_path() / "satsim_checkpoint_bench";
  const std::string effective = config::effective_scenario_toml(spec);
  // Encoding holds the workers' board lock; writing (hash, file, rename) does not.
  std::vector<double> encode_ms, write_ms;
  std::size_t bytes = 0;
  // CPU time of this process (the machine is shared; wall time would measure the others).
  auto cpu_ms = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  };
  for (int rep = 0; rep < 21; ++rep) {
    double t0 = cpu_ms();
    const runner::CheckpointFile f{"gridworld", runner::scenario_hash(spec), "", runner::encode_grid_checkpoint(c)};
    encode_ms.push_back(cpu_ms() - t0);
    t0 = cpu_ms();
    runner::write_checkpoint(dir, f, effective);
    write_ms.push_back(cpu_ms() - t0);
    bytes = f.payload.size();
  }
  std::sort(encode_ms.begin(), encode_ms.end());
  std::sort(write_ms.begin(), write_ms.end());
  std::printf("%s: %zu algorithms x %zu learners, %zu test points: checkpoint %.1f kB, encode %.2f ms, write %.2f ms "
              "of CPU time (medians of 21)\n",
              argv[1], s.algorithms.size(), total, points, static_cast<double>(bytes) / 1000.0, encode_ms[10],
              write_ms[10]);
  runner::remove_checkpoint(dir);
  return 0;
}
