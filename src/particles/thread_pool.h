// A small persistent pool of worker threads for the particle update (issue: "the update loop
// vectorised and multithreaded"): run(tasks, f) calls f(0) … f(tasks-1) spread over the workers
// and the calling thread, and returns when all are done. Threads are kept between calls because a
// step of 100,000 particles takes well under a millisecond — spawning threads per step would cost
// as much as the work.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cglab::particles {

class ThreadPool {
 public:
  // `threads` counts the caller: 1 runs everything inline; 0 means all hardware threads.
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  void run(std::size_t tasks, const std::function<void(std::size_t)>& task);

  static int hardware_threads();

 private:
  void work_loop();
  void drain();
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t tasks_ = 0, next_ = 0, finished_ = 0;
  unsigned long long generation_ = 0;
  bool stopping_ = false;
};

}  // namespace cglab::particles
