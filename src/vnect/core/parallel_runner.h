#pragma once

#include <functional>

namespace vnect {

// Runs independent tasks of one frame, possibly side by side: the stages say what is independent
// (each person's landmark pass, each person's back end), the pipeline decides how many threads
// run it (pipeline/worker_pool.h); the stages themselves stay thread-free.
class ParallelRunner {
 public:
  using Task = std::function<void(int task, int worker)>;

  virtual ~ParallelRunner() = default;

  // Tasks run on workers 0 … workers() − 1, one task at a time on each, so a task may use state of
  // its worker's own (a copy of a network) without locks.
  virtual int workers() const = 0;

  // Runs task(i, worker) for every i in [0, n) and returns when all have finished. A task that
  // throws: the others still finish, then the first exception is rethrown here.
  virtual void Run(int n, const Task& task) = 0;
};

// Every task on the caller's thread, in order: worker 0.
class SequentialRunner final : public ParallelRunner {
 public:
  int workers() const override { return 1; }
  void Run(int n, const Task& task) override {
    for (int i = 0; i < n; ++i) task(i, 0);
  }
};

}  // namespace vnect
