#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "vnect/core/parallel_runner.h"

namespace vnect {

// A ParallelRunner on threads: the thread that calls Run() is worker 0 and takes tasks too,
// workers − 1 threads more wait for the next Run(). Tasks are handed out one at a time, so a slow
// one does not hold the others back. Run() is called from one thread at a time.
class WorkerPool final : public ParallelRunner {
 public:
  explicit WorkerPool(int workers);  // >= 1; 1 starts no thread.
  ~WorkerPool() override;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const override { return static_cast<int>(threads_.size()) + 1; }
  void Run(int n, const Task& task) override;

 private:
  // Runs tasks of the current batch as `worker` until none is left; `lock` is held on entry and
  // exit, released while a task runs.
  void TakeTasks(int worker, std::unique_lock<std::mutex>& lock);
  void WorkerLoop(int worker);

  std::mutex mutex_;
  std::condition_variable batch_started_, batch_done_;
  const Task* task_ = nullptr;  // The current batch, while one runs.
  int tasks_ = 0, next_task_ = 0, unfinished_ = 0;
  uint64_t batch_ = 0;
  bool stopping_ = false;
  std::exception_ptr first_exception_;
  std::vector<std::thread> threads_;
};

}  // namespace vnect
