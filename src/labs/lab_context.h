// What the app hands every lab: where the shipped assets and the scene folders are,
// the one thread pool, the profiler and the clock. A lab takes these from here — never from
// getenv, /proc/self/exe or a pool of its own — so a test, the headless shot, the window and the
// browser build can each give a lab exactly the world they want. GL-free.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/data_paths.h"

namespace cglab {

class ThreadPool;  // core/thread_pool.h
class Profiler;    // core/profiler.h

struct LabContext {
  // Asset roots, scene folders in search order and the generated-scene cache (core/data_paths.h).
  DataPaths paths;
  // The app's one thread pool, shared_thread_pool(), on which all of a lab's parallel work runs
  // (null: the lab runs on the calling thread alone). Results never depend on its size.
  ThreadPool* pool = nullptr;
  // Section timings for the panel and `cglab bench` (null: not profiling).
  Profiler* profiler = nullptr;
  // Seconds on a monotonic clock. Work that a window spreads over frames by the clock (progressive
  // ray tracing) asks this, so a test can hand a lab a clock that never moves.
  std::function<double()> now;
  // A student's library of the lab's exercises (`--student LIB.so`, docs/exercises.md; empty:
  // none) and the program that runs it in a child process (cglab-exercise-runner). A lab that has
  // exercises uses the student's functions where the library has them, its own elsewhere.
  std::string student_library;
  std::string student_runner;

  // The first asset root holding `relative` (e.g. "curves/default.txt"), or nullopt.
  std::optional<std::filesystem::path> locate_asset(const std::string& relative) const;
  // Same, but throws cglab::Error naming every folder looked in when none holds it.
  std::filesystem::path find_asset(const std::string& relative) const;
  double seconds() const { return now ? now() : 0.0; }
};

}  // namespace cglab
