// satsim bench paper as sweeps: the shipped files at a scale, the sections' algorithms,
// the scale file, and the results read back from a bench folder.

#include <gtest/gtest.h>

#include <unistd.h>

#include "core/atomic_file.h"
#include "runner/paper/sweeps.h"
#include "runner/sweep/gridworld_runs.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(SATSIM_SOURCE_DIR) / "scenarios" / "sweeps";

std::string setting(const SweepSpec& s, const std::string& key) {
  for (const auto& x : s.settings)
    if (x.key == key) return x.value.text;
  return "(none)";
}

std::vector<std::string> axis_values(const SweepSpec& s, const std::string& key) {
  std::vector<std::string> out;
  for (const auto& a : s.axes)
    if (a.key == key)
      for (const auto& v : a.values) out.push_back(v.text);
  return out;
}

TEST(SweepPaper, TheDefaultScaleIsTheShippedFilesAsTheyAre) {
  const auto sweeps = paper_sweeps(PaperScale{}, kDir);
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].folder, "sweep-4.2");
  EXPECT_EQ(sweeps[1].folder, "sweep-4.3");
  // Same runs, ids and seeds as `satsim sweep` on the files: the bench only sets the scale.
  const SweepPlan p42 = expand_sweep(sweeps[0].spec), p43 = expand_sweep(sweeps[1].spec);
  EXPECT_EQ(plan_toml(p42), plan_toml(expand_sweep(read_sweep_file(kDir / "bench_paper_4_2.toml"))));
  EXPECT_EQ(plan_toml(p43), plan_toml(expand_sweep(read_sweep_file(kDir / "bench_paper_4_3.toml"))));
  EXPECT_EQ(p42.runs.size() + p43.runs.size(), 40u);  // 3 rc x 4 algorithms + 2 rc x 7 densities x 2 algorithms
  EXPECT_EQ(p43.runs[27].seed, 4300u);
  const auto s43 = load_gridworld_sweep_scenarios(sweeps[1].spec, p43);
  EXPECT_EQ(s43[27].experiment.learners, 1);  // 10 a density over 10 worlds
  EXPECT_EQ(s43[27].worlds, 10);
  EXPECT_EQ(s43[27].random.obstacles, 65);
  EXPECT_EQ(s43[27].experiment.epochs, 20000);
}

TEST(SweepPaper, TheScaleReplacesLearnersAndEpochsAndTheSectionsPickTheAlgorithms) {
  PaperScale scale;
  scale.learners = 37;
  scale.epochs = 300;
  scale.sections = {"4.4"};
  auto sweeps = paper_sweeps(scale, kDir);
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(setting(sweeps[0].spec, "experiment.learners"), "37");
  EXPECT_EQ(setting(sweeps[0].spec, "experiment.epochs"), "300");
  EXPECT_EQ(axis_values(sweeps[0].spec, "learner.algorithms"),
            (std::vector<std::string>{"[\"satisficing\"]", "[\"normalized_softmax\"]"}));

  scale.sections = {"4.2", "4.3"};
  sweeps = paper_sweeps(scale, kDir);
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(axis_values(sweeps[0].spec, "learner.algorithms"),
            (std::vector<std::string>{"[\"satisficing\"]", "[\"softmax\"]", "[\"greedy\"]"}));
  EXPECT_EQ(setting(sweeps[1].spec, "experiment.learners"), "3");  // 37 / 10 worlds, rounded down
  scale.learners = 4;
  EXPECT_EQ(scale.learners_per_world(), 1);  // at least one a world
}

TEST(SweepPaper, TheScaleFileRoundTripsAndABadOneIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("satsim_sweep_paper_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PaperScale scale;
  scale.learners = 1000;
  scale.sections = {"4.3"};
  write_file_atomic(dir / "bench_paper.toml", paper_scale_toml(scale));
  const PaperScale back = read_paper_scale(dir / "bench_paper.toml");
  EXPECT_EQ(back.learners, 1000);
  EXPECT_EQ(back.epochs, kPaperDefaultEpochs);
  EXPECT_EQ(back.sections, std::vector<std::string>{"4.3"});
  write_file_atomic(dir / "bench_paper.toml", "learners = 3\nepochs = 100\nsections = [\"4.5\"]\n");
  try {
    read_paper_scale(dir / "bench_paper.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bench_paper.toml").string() + ": sections: expected 4.2, 4.3, 4.4 or maps");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace satsim::runner
