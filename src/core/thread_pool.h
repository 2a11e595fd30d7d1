// The program's one pool of worker threads (one, not one per lab or library), and its one
// hardware-concurrency rule. Workers are kept between jobs, because a job can be small: a particle
// step of 100,000 particles or a batch of the ray-tracing lab's tiles takes well under a
// millisecond, and starting threads per job would cost as much as the work. Tasks are handed out
// through an atomic counter (one atomic operation per task); which thread runs a task never
// changes a result as long as tasks write only their own outputs (callers keep per-worker partial
// sums indexed by `worker` and combine them in a fixed order).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cglab {

// The number of hardware threads (at least 1). The one place that asks the machine; everything
// else takes a thread count from its caller.
int hardware_threads();

class ThreadPool;
// The program's pool: the app hands it to every lab (LabContext::pool) and the renderer's tiles
// run on it. It starts with the calling thread alone; a job that wants more threads grows it.
ThreadPool& shared_thread_pool();

class ThreadPool {
 public:
  using Task = std::function<void(int task, int worker)>;
  using Progress = std::function<void(int done, int total)>;

  // `threads` counts the caller: 1 runs everything on the calling thread; 0 means
  // hardware_threads().
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Threads a job may use, the caller included.
  int size() const { return size_.load(std::memory_order_relaxed); }
  // Adds workers until size() >= threads.
  void grow(int threads);

  // Calls task(t, worker) for every t in [0, tasks) on min(threads, size()) threads (threads 0:
  // size()), the caller and workers 1, 2, …; worker is in [0, threads). With `progress`, the
  // calling thread reports progress(done, total) about 10 times a second (the last report is
  // (total, total)) instead of taking tasks, unless it is the only thread. A task that throws
  // ends the handing out of tasks and the exception is rethrown here once every worker is back.
  // Jobs are serialized; a job started from inside a task (of any pool) runs on its thread alone,
  // as worker 0.
  void for_each(int tasks, const Task& task, const Progress& progress = {}, int threads = 0);
  // task(0) … task(tasks − 1), on min(threads, size()) threads (threads 0: all of the pool's).
  void run(std::size_t tasks, const std::function<void(std::size_t)>& task, int threads = 0);

 private:
  struct InsideJob;
  void run_serially(int tasks, const Task& task, const Progress& progress);
  void fail(std::exception_ptr error);
  void take_tasks(int worker);
  void work(int id, std::uint64_t seen);

  std::mutex job_mutex_;  // one job at a time
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::vector<std::thread> workers_;
  std::atomic<int> size_{1};
  const Task* task_ = nullptr;
  int task_count_ = 0, helpers_ = 0, running_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  alignas(64) std::atomic<int> next_{0};
  alignas(64) std::atomic<int> done_{0};
};

}  // namespace cglab
