#include "vnect/pipeline/worker_pool.h"

#include <utility>

#include "vnect/core/status.h"

namespace vnect {

WorkerPool::WorkerPool(int workers) {
  CHECK(workers >= 1) << "a worker pool needs at least one worker";
  for (int worker = 1; worker < workers; ++worker) {
    threads_.emplace_back([this, worker] { WorkerLoop(worker); });
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  batch_started_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void WorkerPool::Run(int n, const Task& task) {
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  tasks_ = n;
  next_task_ = 0;
  unfinished_ = n;
  first_exception_ = nullptr;
  ++batch_;
  if (n > 1) batch_started_.notify_all();
  TakeTasks(/*worker=*/0, lock);
  batch_done_.wait(lock, [this] { return unfinished_ == 0; });
  task_ = nullptr;
  tasks_ = 0;
  if (first_exception_) std::rethrow_exception(std::exchange(first_exception_, nullptr));
}

void WorkerPool::TakeTasks(int worker, std::unique_lock<std::mutex>& lock) {
  while (next_task_ < tasks_) {
    const int i = next_task_++;
    const Task& task = *task_;
    lock.unlock();
    std::exception_ptr exception;
    try {
      task(i, worker);
    } catch (...) {
      exception = std::current_exception();
    }
    lock.lock();
    if (exception && !first_exception_) first_exception_ = exception;
    if (--unfinished_ == 0) batch_done_.notify_all();
  }
}

void WorkerPool::WorkerLoop(int worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  uint64_t seen = 0;
  while (true) {
    batch_started_.wait(lock, [&] { return stopping_ || batch_ != seen; });
    if (stopping_) return;
    seen = batch_;
    TakeTasks(worker, lock);
  }
}

}  // namespace vnect
