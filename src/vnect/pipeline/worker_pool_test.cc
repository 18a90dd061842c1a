#include "vnect/pipeline/worker_pool.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(WorkerPool, RunsEveryTaskOnceOnAValidWorkerAndReturnsWhenAllAreDone) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.workers(), 3);
  for (int round = 0; round < 20; ++round) {
    std::vector<std::atomic<int>> runs(17);
    std::vector<std::atomic<int>> busy(3);
    std::atomic<bool> shared_worker{false}, bad_worker{false};
    pool.Run(17, [&](int task, int worker) {
      if (worker < 0 || worker >= 3) {
        bad_worker = true;
        return;
      }
      if (busy[worker].fetch_add(1) != 0) shared_worker = true;  // Two tasks on one worker.
      ++runs[task];
      busy[worker].fetch_sub(1);
    });
    for (int i = 0; i < 17; ++i) EXPECT_EQ(runs[i].load(), 1) << "task " << i;
    EXPECT_FALSE(shared_worker.load());
    EXPECT_FALSE(bad_worker.load());
  }
}

TEST(WorkerPool, TwoWorkersRunTwoTasksAtOnce) {
  WorkerPool pool(2);
  std::atomic<int> arrived{0};
  std::atomic<bool> met{true};
  // Each task waits for the other: only side by side can both see two arrivals.
  pool.Run(2, [&](int, int) {
    ++arrived;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (arrived.load() < 2) {
      if (std::chrono::steady_clock::now() > deadline) {
        met = false;
        return;
      }
      std::this_thread::yield();
    }
  });
  EXPECT_TRUE(met.load());
}

TEST(WorkerPool, AThrowingTaskLetsTheOthersFinishThenRethrows) {
  WorkerPool pool(2);
  std::atomic<int> finished{0};
  EXPECT_THROW(pool.Run(6,
                        [&](int task, int) {
                          if (task == 1) throw std::runtime_error("task 1 failed");
                          ++finished;
                        }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 5);
  // The pool still works afterwards.
  pool.Run(3, [&](int, int) { ++finished; });
  EXPECT_EQ(finished.load(), 8);
}

TEST(WorkerPool, OneWorkerIsTheCallersThread) {
  WorkerPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  bool elsewhere = false;
  pool.Run(4, [&](int, int worker) { elsewhere |= worker != 0 || std::this_thread::get_id() != caller; });
  EXPECT_FALSE(elsewhere);
}

}  // namespace
}  // namespace vnect
