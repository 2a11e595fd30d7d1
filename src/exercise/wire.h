// The messages between cglab and the child process that runs a student's library
// (student_library.h, runner_main.cpp): a frame is a kind, a text and a list of doubles — every
// argument and result of the exercise ABI (include/cglab/exercise.h) is packed as doubles, in the
// order the two sides agree on per function (exercise_calls.cpp and runner_main.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cglab::exercise {

// Response kinds (a request's kind is the function's index in its lab's table).
enum class Reply : std::uint32_t {
  done = 0,     // the function returned NULL; values are its results
  refused = 1,  // it returned a message of its own (text), e.g. "not implemented"
  missing = 2,  // the table has no such function
  threw = 3,    // a C++ exception left it (text: what())
  invalid = 4,  // the runner could not do what was asked (text says why)
};

struct Frame {
  std::uint32_t kind = 0;
  std::string text;
  std::vector<double> values;
};

// Packs values in order.
class WireWriter {
 public:
  WireWriter& put(double v) {
    values_.push_back(v);
    return *this;
  }
  WireWriter& put(const double* v, std::size_t n) {
    values_.insert(values_.end(), v, v + n);
    return *this;
  }
  std::vector<double>& values() { return values_; }

 private:
  std::vector<double> values_;
};

// Unpacks them in the same order; reading past the end throws cglab::Error.
class WireReader {
 public:
  explicit WireReader(const std::vector<double>& values) : values_(values) {}
  double get();
  int get_int();  // a double holding an integer within ±2^31
  void get(double* out, std::size_t n);
  std::size_t remaining() const { return values_.size() - next_; }

 private:
  const std::vector<double>& values_;
  std::size_t next_ = 0;
};

// Limits of one frame, so that a misbehaving child cannot make the parent allocate without end.
constexpr std::size_t kMaxFrameValues = std::size_t(1) << 26;
constexpr std::size_t kMaxFrameText = 4096;

// Writes a frame to fd; false if the pipe is closed.
bool write_frame(int fd, const Frame& frame);
// Reads a frame from fd, waiting until `deadline_ms` (CLOCK_MONOTONIC milliseconds; < 0: no
// limit). Returns false on end of file, a malformed frame or the deadline (timed_out says which).
bool read_frame(int fd, Frame& frame, long long deadline_ms, bool* timed_out = nullptr);

long long monotonic_ms();

}  // namespace cglab::exercise
