#include "runner/first_failure.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace satsim::runner {
namespace {

// Runs jobs 0..n-1 on `threads` threads as the runners do (a shared counter); jobs in
// `failing` throw their own index.
std::string first_error(std::size_t n, int threads, const std::vector<std::size_t>& failing,
                        std::vector<int>* ran = nullptr) {
  FirstFailure failures;
  std::atomic<std::size_t> next{0};
  std::vector<std::atomic<int>> done(n);
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;)
      failures.run(i, [&] {
        done[i] = 1;
        for (std::size_t f : failing)
          if (f == i) throw std::runtime_error("job " + std::to_string(i));
      });
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (ran != nullptr)
    for (auto& d : done) ran->push_back(d);
  try {
    failures.rethrow();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FirstFailure, ReportsTheLowestFailingJobWhateverTheThreads) {
  for (int threads : {1, 2, 4}) {
    SCOPED_TRACE(threads);
    EXPECT_EQ(first_error(64, threads, {41, 7, 13}), "job 7");
    EXPECT_EQ(first_error(64, threads, {63}), "job 63");
    EXPECT_EQ(first_error(64, threads, {}), "");
  }
}

TEST(FirstFailure, EveryJobBelowTheFirstFailureRunsAndLaterOnesAreSkippedOnOneThread) {
  std::vector<int> ran;
  EXPECT_EQ(first_error(10, 1, {4, 2}, &ran), "job 2");
  EXPECT_EQ(ran, (std::vector<int>{1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace satsim::runner
