// See thread_pool.h.
#include "core/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace cglab {

namespace {
thread_local bool inside_job = false;
}  // namespace

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool& shared_thread_pool() {
  static ThreadPool pool(1);
  return pool;
}

// Marks the thread as running a task for as long as it lives.
struct ThreadPool::InsideJob {
  bool outer = inside_job;
  InsideJob() { inside_job = true; }
  ~InsideJob() { inside_job = outer; }
};

ThreadPool::ThreadPool(int threads) { grow(threads <= 0 ? hardware_threads() : threads); }

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::grow(int threads) {
  std::lock_guard lock(mutex_);
  while (static_cast<int>(workers_.size()) + 1 < threads) {
    const int id = static_cast<int>(workers_.size()) + 1;
    const std::uint64_t seen = generation_;  // a job already handed out is not this worker's
    workers_.emplace_back([this, id, seen] { work(id, seen); });
  }
  size_.store(static_cast<int>(workers_.size()) + 1, std::memory_order_relaxed);
}

void ThreadPool::run(std::size_t tasks, const std::function<void(std::size_t)>& task, int threads) {
  for_each(
      static_cast<int>(tasks), [&](int t, int) { task(static_cast<std::size_t>(t)); }, {}, threads);
}

void ThreadPool::for_each(int tasks, const Task& task, const Progress& progress, int threads) {
  if (tasks <= 0) return;
  const int used = threads <= 0 ? size() : std::min(threads, size());
  if (inside_job || used == 1 || (tasks == 1 && !progress)) return run_serially(tasks, task, progress);
  std::lock_guard job_lock(job_mutex_);
  const int helpers = used - 1;
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    task_count_ = tasks;
    next_.store(0);
    done_.store(0);
    helpers_ = helpers;
    running_ = helpers;
    ++generation_;
  }
  wake_.notify_all();
  if (!progress) {
    take_tasks(0);
  } else {
    std::unique_lock lock(mutex_);
    for (int done = 0; done < tasks;) {
      finished_.wait_for(lock, std::chrono::milliseconds(100), [&] { return done_.load() >= tasks; });
      done = done_.load();
      lock.unlock();
      try {
        progress(done, tasks);
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        break;
      }
      lock.lock();
    }
  }
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [&] { return running_ == 0; });  // every helper is back: task may go
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::run_serially(int tasks, const Task& task, const Progress& progress) {
  const InsideJob inside;
  for (int t = 0; t < tasks; ++t) {
    task(t, 0);
    if (progress) progress(t + 1, tasks);
  }
}

void ThreadPool::fail(std::exception_ptr error) {  // called with mutex_ held
  if (!error_) error_ = std::move(error);
  next_.store(task_count_);
  done_.store(task_count_);
  finished_.notify_all();
}

void ThreadPool::take_tasks(int worker) {
  const InsideJob inside;
  for (int t; (t = next_.fetch_add(1, std::memory_order_relaxed)) < task_count_;) {
    try {
      (*task_)(t, worker);
    } catch (...) {
      std::lock_guard lock(mutex_);
      fail(std::current_exception());
      break;
    }
    if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == task_count_) {
      std::lock_guard lock(mutex_);
      finished_.notify_all();
    }
  }
}

void ThreadPool::work(int id, std::uint64_t seen) {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (id > helpers_) continue;  // this job asked for fewer threads
    }
    take_tasks(id);
    std::lock_guard lock(mutex_);
    if (--running_ == 0) finished_.notify_all();
  }
}

}  // namespace cglab
