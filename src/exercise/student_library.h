// A student's library, run in a child process (docs/exercises.md): cglab starts
// cglab-exercise-runner (runner_main.cpp), which loads the library and calls its functions when
// asked. A crash, a hang past the deadline, memory beyond the limit or an exception in the
// student's code ends only the child: the call reports it, and the next call starts a new child.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "exercise/exercise_catalog.h"

namespace cglab::exercise {

struct CallOutcome {
  enum class Kind { done, refused, missing, threw, crashed, timed_out, invalid };
  Kind kind = Kind::invalid;
  std::string message;         // refused: the student's text; crashed: which signal; …
  std::vector<double> values;  // done: the results
  bool done() const { return kind == Kind::done; }
  // One phrase for a report: "not implemented", "crashed (signal 11, Segmentation fault)",
  // "did not finish within 2 s", "threw std::runtime_error: …".
  std::string describe() const;
  // Whether the lab should use its reference for this function instead (anything but done).
  bool not_implemented() const { return kind == Kind::refused && message.find("not implemented") != std::string::npos; }
};

struct StudentOptions {
  Lab lab = Lab::raster;
  std::string library;          // the student's .so
  std::string runner;           // cglab-exercise-runner; empty: default_runner_path()
  long long memory_mib = 1024;  // address-space limit of the child
};

// cglab-exercise-runner beside the running executable.
std::string default_runner_path();

class StudentLibrary {
 public:
  explicit StudentLibrary(StudentOptions options);
  ~StudentLibrary();
  StudentLibrary(const StudentLibrary&) = delete;
  StudentLibrary& operator=(const StudentLibrary&) = delete;

  Lab lab() const { return options_.lab; }
  const std::string& path() const { return options_.library; }
  // Whether the library loads and exports the lab's table; else load_error() says why.
  bool loads();
  const std::string& load_error() const { return load_error_; }
  // Whether the table holds function `index` (exercise_functions(lab) order).
  bool has(int index);
  // Calls it with the packed arguments, waiting until deadline_ms (monotonic_ms() clock).
  CallOutcome call(int index, std::vector<double> arguments, long long deadline_ms);

 private:
  bool start(long long deadline_ms);
  // Ends the child (killing it if it still runs) and says how it ended.
  std::string stop();

  StudentOptions options_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  bool tried_ = false;  // a child was started at least once (load_error_ is then known)
  std::vector<bool> available_;
  std::string load_error_;
};

}  // namespace cglab::exercise
