// run_options (runner/output/run_request.h): a mode's options take the request's threads,
// progress and output folder, the scenario's checkpoint interval, and nothing else.

#include "runner/output/run_request.h"

#include <gtest/gtest.h>

#include "runner/following/experiment.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {
namespace {

RunRequest request(std::vector<std::pair<std::size_t, std::size_t>>& calls) {
  RunRequest r;
  r.threads = 3;
  r.out_dir = "/tmp/some/run";
  r.origin = "/scenarios/x.toml";
  r.progress = [&calls](const RunProgress& p) {
    EXPECT_FALSE(p.eta_s.has_value());  // run_options gives no ETA: a mode that estimates one sets its own
    calls.emplace_back(p.done, p.total);
  };
  return r;
}

template <class Options>
void expect_copied(const Options& o, std::vector<std::pair<std::size_t, std::size_t>>& calls) {
  EXPECT_EQ(o.threads, 3);
  EXPECT_EQ(o.checkpoint_out, std::filesystem::path("/tmp/some/run"));  // checkpoints go into the output folder
  EXPECT_EQ(o.checkpoint_every_s, 7.5);
  ASSERT_TRUE(o.progress);
  o.progress(2, 9);
  EXPECT_EQ(calls, (std::vector<std::pair<std::size_t, std::size_t>>{{2, 9}}));  // the request's own callback
  EXPECT_EQ(o.resume, nullptr);  // the mode decodes the checkpoint itself and sets it
  EXPECT_EQ(o.borrow.from, nullptr);  // a single run borrows no threads
  EXPECT_EQ(o.borrow.at_most, 0);
}

TEST(RunOptions, GridworldOptionsTakeTheRequestsFieldsAndTheScenariosInterval) {
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const CheckpointFile file{"gridworld", 1, "", "payload"};
  RunRequest r = request(calls);
  r.resume = &file;
  expect_copied(run_options<ExperimentOptions>(r, 7.5), calls);
}

TEST(RunOptions, CarFollowingOptionsTakeTheRequestsFieldsAndTheScenariosInterval) {
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  expect_copied(run_options<FollowingOptions>(request(calls), 7.5), calls);
}

TEST(RunOptions, NoProgressAskedIsNoProgressGiven) {
  RunRequest r;
  const auto o = run_options<ExperimentOptions>(r, 0);
  EXPECT_FALSE(o.progress);
  EXPECT_EQ(o.threads, 1);
  EXPECT_EQ(o.checkpoint_every_s, 0);  // 0: checkpoints only on a stop
  EXPECT_TRUE(o.checkpoint_out.empty());
}

}  // namespace
}  // namespace satsim::runner
