// Progress of a long job on stderr (docs/hardening.md "Long jobs say how far they are"): a job
// that runs longer than 2 s says how far it is and about how long is left, on a terminal as one
// line rewritten in place (every quarter second), elsewhere (a log, a pipe, CI) as a new line every
// 5 s. Jobs done sooner print nothing. Ctrl-C stops the job as before; the line is only output.
//   cglab: particles run: 37% (370000 of 1000000 steps), 12 s, about 20 s left
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace cglab {

class Progress {
 public:
  using Clock = std::function<double()>;  // seconds, non-decreasing
  // `what` names the job ("particles run"), `unit` what is counted ("steps"), `total` how many.
  Progress(std::string what, std::string unit, std::uint64_t total);
  // With another clock and stream (tests); `terminal` chooses the rewritten line.
  Progress(std::string what, std::string unit, std::uint64_t total, Clock clock, std::FILE* out, bool terminal);
  ~Progress();  // ends a rewritten line with a newline
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` units of `total` are finished (looks at the clock; call it per step, frame or tile row).
  void update(std::uint64_t done);

  static constexpr double kQuietSeconds = 2, kLogInterval = 5, kTerminalInterval = 0.25;

 private:
  void print(std::uint64_t done, double elapsed);
  std::string what_, unit_;
  std::uint64_t total_;
  Clock clock_;
  std::FILE* out_;
  bool terminal_;
  double start_, next_report_;
  bool printed_ = false;
};

}  // namespace cglab
