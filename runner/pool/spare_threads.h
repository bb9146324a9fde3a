#pragma once
// Threads one parallel loop lends to the loops nested in it. A sweep runs its runs on
// workers of its own, and each run trains its learners on threads of its own; when a sweep
// worker finds no run left to take, its thread would idle until the last runs end. It
// gives the thread here instead, and the runs still going borrow it, one job (one learner)
// at a time. Which thread runs a job never changes its result, so lending changes when the
// jobs end and no output byte.

#include <condition_variable>
#include <functional>
#include <mutex>

namespace satsim::runner {

class SpareThreads {
 public:
  explicit SpareThreads(int spare = 0);
  SpareThreads(const SpareThreads&) = delete;
  SpareThreads& operator=(const SpareThreads&) = delete;

  // Adds n threads to the spare ones and wakes the borrowers waiting for one.
  void give(int n);

  // Takes one spare thread, waiting for one: true once taken, false (nothing taken) once
  // `give_up()` holds. give_up is read under the lock after every give() and wake(), and at
  // least every 200 ms for conditions no call announces (a stop request).
  bool take(const std::function<bool()>& give_up);

  // Makes the waiting borrowers read their give_up() again. Call it after making one true
  // (the lock it takes orders that change before their next read).
  void wake();

  int spare() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  int spare_;
};

// What a loop may borrow beyond its own threads: at most `at_most` threads at a time from
// `from` (none when from is null).
struct Borrowing {
  SpareThreads* from = nullptr;
  int at_most = 0;
};

}  // namespace satsim::runner
