// The pool's error rule (runner/pool/first_failure.h) on its own, with the order in time of the
// jobs written out: one thread, no timing. The pool under threads: worker_pool_test.cpp.
#include "runner/pool/first_failure.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace satsim::runner {
namespace {

// Runs the jobs in `order` (the order in time); jobs in `failing` throw their own index.
std::string error_after(const std::vector<std::size_t>& order, const std::vector<std::size_t>& failing,
                        std::vector<std::size_t>* ran = nullptr) {
  FirstFailure failures;
  for (std::size_t i : order)
    failures.run(i, [&] {
      if (ran != nullptr) ran->push_back(i);
      for (std::size_t f : failing)
        if (f == i) throw std::runtime_error("job " + std::to_string(i));
    });
  try {
    failures.rethrow();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FirstFailure, ReportsTheLowestFailingJobWhicheverThrewFirst) {
  EXPECT_EQ(error_after({0, 1, 2, 3, 4, 5, 6, 7}, {7, 3}), "job 3");
  EXPECT_EQ(error_after({0, 1, 2, 4, 5, 6, 7, 3}, {7, 3}), "job 3");  // job 7 threw first
  EXPECT_EQ(error_after({0, 1, 2}, {2}), "job 2");
  EXPECT_EQ(error_after({0, 1, 2}, {}), "");
}

TEST(FirstFailure, SkipsJobsAboveAFailureAndRunsThoseBelowIt) {
  std::vector<std::size_t> ran;
  EXPECT_EQ(error_after({0, 1, 5, 6, 2, 3, 4}, {5, 2}, &ran), "job 2");
  // 6 comes after 5 failed: skipped; 2 is below it: runs and fails; 3 and 4 then skipped.
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 5, 2}));
}

}  // namespace
}  // namespace satsim::runner
